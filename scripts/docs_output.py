"""Writing the generated documentation pages and their figures, for the scripts that
produce them (scripts/make_*.py): each file is written beside its final place and renamed
into it, so that an interrupted run leaves the previous version.
"""

from __future__ import annotations

from pathlib import Path

from stabkit import files
from stabkit.files import write_text

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def _shown(path: Path) -> str:
    """The path from the repository root, or as given outside it."""
    path = Path(path).resolve()
    return str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path)


def write_page(path: Path, text: str) -> Path:
    """Write ``text`` to ``path`` atomically and say so; returns the path."""
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text(path, text)
    print(f"wrote {_shown(path)}")
    return path


def save_figure(fig, path: Path) -> str:
    """Save a matplotlib figure as ``path`` (110 dpi, no software stamp, so that an
    unchanged figure gives the same file), close it and say so; returns its link from a
    page in docs/."""
    import matplotlib.pyplot as plt

    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        files.save_figure(fig, path, dpi=110, metadata={"Software": None})
    finally:
        plt.close(fig)
    print(f"wrote {_shown(path)}")
    return path.resolve().relative_to(DOCS).as_posix()
