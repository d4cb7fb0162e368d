"""Public names of a package imported from their modules on first use (PEP 562), so that
importing the package does not load what a caller does not use."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

__all__ = ["lazy_names"]


def lazy_names(package: str, module_of: dict[str, str], namespace: dict[str, Any]
               ) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """The module ``__getattr__`` and ``__dir__`` of ``package``.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    module_of : dict
        Public name -> the package's module (relative, e.g. ``"film.geometry"``) that
        defines it.
    namespace : dict
        The package's ``globals()``: a name, once imported, is kept there.

    Examples
    --------
    >>> import stabkit
    >>> "Study" in dir(stabkit), stabkit.Study.__module__
    (True, 'stabkit.study')
    """
    def __getattr__(name: str) -> Any:
        module = module_of.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(f".{module}", package), name)
        namespace[name] = value
        return value

    def __dir__() -> list[str]:
        return sorted(set(namespace) | set(module_of))

    return __getattr__, __dir__
