"""Writing the generated documentation pages and their figures, for the scripts that
produce them (scripts/make_*.py): each file is written beside its final place and renamed
into it, so that an interrupted run leaves the previous version.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def _shown(path: Path) -> str:
    """The path from the repository root, or as given outside it."""
    path = Path(path).resolve()
    return str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path)


@contextlib.contextmanager
def _replacing(path: Path) -> Iterator[str]:
    """A temporary file beside ``path`` to write; renamed onto it (mode 644) when the block
    ends without error, removed otherwise."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=path.suffix)
    os.close(fd)
    try:
        yield tmp
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    print(f"wrote {_shown(path)}")


def write_page(path: Path, text: str) -> Path:
    """Write ``text`` to ``path`` atomically and say so; returns the path."""
    with _replacing(path) as tmp, open(tmp, "w", encoding="utf-8") as fh:
        fh.write(text)
    return path


def save_figure(fig, path: Path) -> str:
    """Save a matplotlib figure as ``path`` (110 dpi, no software stamp, so that an
    unchanged figure gives the same file), close it and say so; returns its link from a
    page in docs/."""
    import matplotlib.pyplot as plt

    try:
        with _replacing(path) as tmp:
            fig.savefig(tmp, dpi=110, metadata={"Software": None})
    finally:
        plt.close(fig)
    return path.resolve().relative_to(DOCS).as_posix()
