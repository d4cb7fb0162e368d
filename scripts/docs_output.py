"""Writing the generated documentation pages and their figures, for the scripts that
produce them (scripts/make_*.py): each file is written beside its final place and renamed
into it, so that an interrupted run leaves the previous version. The validation pages are
stored as blocks in stabkit/validation/results.json and written from it (store_page).
"""

from __future__ import annotations

from pathlib import Path

from stabkit import files, validation
from stabkit.files import write_text
from stabkit.validation import results
from stabkit.validation.render import markdown as md
from stabkit.validation.render import render_page

__all__ = ["DOCS", "md", "save_figure", "store_page", "write_page"]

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


def store_page(name: str, blocks: list[dict]) -> Path:
    """Store the blocks of the validation page ``docs/<name>`` in the results file, with
    the current values of the cases its tables show, and write the page rendered from the
    file; returns its path."""
    prefixes = tuple(b["cases"] for b in blocks if "cases" in b)
    data = results.load()
    data["cases"].update(results.compute_cases(
        [c for c in validation.cases() if c.id.startswith(prefixes)] if prefixes else []))
    data["pages"][name] = blocks
    results.save(data)
    return write_page(DOCS / name, render_page(blocks, data))
