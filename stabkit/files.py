"""Files written atomically: each is written to a temporary file beside its final place and
renamed onto it only when complete, so an interrupted or failed run leaves the previous
version (or nothing), never a half-written file (DESIGN.md section 7)."""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

__all__ = ["replacing", "write_text", "save_figure"]


@contextlib.contextmanager
def replacing(*paths: str | os.PathLike) -> Iterator[list[str]]:
    """Temporary files beside ``paths``, renamed onto them together when the block ends.

    The files get the permissions of a new file (``0o666`` less the umask). When the block
    raises, the temporary files are removed and no path is touched; the renames of several
    paths happen only after every file is complete.

    Parameters
    ----------
    *paths : str or os.PathLike
        The final paths; their folders must exist.

    Yields
    ------
    list of str
        One temporary path per final path, in the same order.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> target = pathlib.Path(tempfile.mkdtemp()) / "note.txt"
    >>> with replacing(target) as (tmp,):
    ...     _ = pathlib.Path(tmp).write_text("done")
    >>> target.read_text()
    'done'
    """
    finals = [Path(p) for p in paths]
    umask = os.umask(0)
    os.umask(umask)
    temps: list[str] = []
    try:
        for path in finals:
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.",
                                       suffix=path.suffix)
            os.close(fd)
            temps.append(tmp)
        yield temps
        for tmp, path in zip(temps, finals):
            os.chmod(tmp, 0o666 & ~umask)
            os.replace(tmp, path)
    finally:
        for tmp in temps:
            if os.path.exists(tmp):
                os.remove(tmp)


def write_text(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically; returns the path."""
    with replacing(path) as (tmp,), open(tmp, "w", encoding="utf-8") as fh:
        fh.write(text)
    return Path(path)


def save_figure(fig, path: str | os.PathLike, **savefig) -> Path:
    """Save a matplotlib figure as ``path`` atomically (keyword arguments go to
    :meth:`matplotlib.figure.Figure.savefig`); returns the path."""
    with replacing(path) as (tmp,):
        fig.savefig(tmp, **savefig)
    return Path(path)
