"""BLAS threads: small dense and banded problems run fastest on one thread, and a solver
nested in another must not fight it for the cores."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

from threadpoolctl import ThreadpoolController

__all__ = ["one_blas_thread"]

_CONTROLLER: ThreadpoolController | None = None
_DEPTH = [0]


@contextlib.contextmanager
def one_blas_thread() -> Iterator[None]:
    """Context in which BLAS runs on one thread (entered once however deeply nested; the
    controller is made once)."""
    global _CONTROLLER
    if _DEPTH[0]:
        _DEPTH[0] += 1
        try:
            yield
        finally:
            _DEPTH[0] -= 1
        return
    if _CONTROLLER is None:
        _CONTROLLER = ThreadpoolController()
    with _CONTROLLER.limit(limits=1, user_api="blas"):
        _DEPTH[0] += 1
        try:
            yield
        finally:
            _DEPTH[0] -= 1
