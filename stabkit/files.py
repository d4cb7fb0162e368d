"""Files written atomically, alone or as a set (DESIGN.md section 7).

Every file is written into a temporary folder beside its final place and renamed onto it
only when every file of the set is complete, so an interrupted or failed run leaves the
previous version (or nothing), never a half-written file, and the other content of the
target folder is left alone.

How it is atomic, and where
---------------------------
One file is replaced by one :func:`os.replace` in its own folder: a single ``rename(2)``,
atomic on POSIX local filesystems (ext4, XFS, Btrfs, APFS, tmpfs and the like), on NTFS
within one volume, and on NFS as seen by one client; readers see the old file or the new
one, never a mixture. SMB shares and FAT give no such guarantee.

A set of files (``report.html`` with ``report.json``) is replaced by one rename per file,
as a transaction: the old files are first kept as hard links (copies where the filesystem
has no hard links) in the temporary folder, and when a rename fails every file already
replaced is put back, so the set is all new or all old. SIGINT and SIGTERM arriving during
the renames are held back until they are done (in the main thread, where Python runs its
signal handlers). Only a crash of the machine or SIGKILL in the microseconds between two
renames can leave a mixed set.

While a set is written, SIGTERM raises :class:`SystemExit` (status 143, when the process
has the default action for it) and SIGINT :class:`KeyboardInterrupt`, so the temporary
folder is removed on the way out: no temporary files are left behind.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import tempfile
import threading
from collections.abc import Iterable, Iterator
from pathlib import Path

__all__ = ["replacing", "write_text", "save_figure"]

_SIGNALS = (signal.SIGINT, signal.SIGTERM)


def _terminate(signum: int, frame) -> None:
    """SIGTERM as an exception, so ``finally`` clauses run before the process ends."""
    raise SystemExit(128 + signum)


@contextlib.contextmanager
def _terminate_raises() -> Iterator[None]:
    """SIGTERM raises SystemExit within the block (main thread, default action only)."""
    if (threading.current_thread() is not threading.main_thread()
            or signal.getsignal(signal.SIGTERM) is not signal.SIG_DFL):
        yield
        return
    signal.signal(signal.SIGTERM, _terminate)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, signal.SIG_DFL)


@contextlib.contextmanager
def _signals_held() -> Iterator[None]:
    """SIGINT and SIGTERM held back until the block ends, then delivered (main thread)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    previous = {s: signal.signal(s, lambda signum, frame: caught.append(signum))
                for s in _SIGNALS}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, signal.SIG_DFL if handler is None else handler)
        for s in dict.fromkeys(caught):
            signal.raise_signal(s)


def _keep(path: Path, backup: Path) -> bool:
    """Keep the old ``path`` as ``backup`` (a hard link, or a copy); False when there is
    no old file."""
    if not path.exists():
        return False
    try:
        os.link(path, backup)
    except OSError:
        shutil.copy2(path, backup)
    return True


def _commit(temps: list[Path], finals: list[Path], backups: list[Path]) -> None:
    """Rename ``temps`` onto ``finals``; when one rename fails, put back the old files."""
    if len(finals) == 1:
        os.replace(temps[0], finals[0])
        return
    kept = [_keep(path, backup) for path, backup in zip(finals, backups, strict=True)]
    done = 0
    try:
        for tmp, path in zip(temps, finals, strict=True):
            os.replace(tmp, path)
            done += 1
    except BaseException:
        for path, backup, old in zip(finals[:done], backups, kept):
            if old:
                os.replace(backup, path)
            else:
                os.remove(path)
        raise


def _remove(folders: Iterable[Path]) -> None:
    """Remove the temporary ``folders`` and what is in them, where they still exist."""
    for folder in folders:
        shutil.rmtree(folder, ignore_errors=True)


def _as_final(err: OSError, work: dict[Path, Path], finals: list[Path]) -> OSError:
    """``err`` with the final path in place of a temporary one in its file name."""
    if err.filename is None:
        return err
    name = Path(err.filename)
    for final in finals:
        temporary = work[final.parent]
        if name == temporary or temporary in name.parents:
            return type(err)(err.errno, err.strerror, str(final))
    return err


@contextlib.contextmanager
def replacing(*paths: str | os.PathLike) -> Iterator[list[str]]:
    """Temporary files for ``paths``, renamed onto them together when the block ends.

    The temporary files (empty, with the permissions of a new file) lie in a temporary
    folder beside each path and keep the path's name, so its suffix names the format.
    When the block raises, or SIGINT or SIGTERM arrive, the temporary folders are removed
    and no path is touched; the renames happen only after every file is complete, and
    several paths are replaced all or none (see the module's notes).

    Parameters
    ----------
    *paths : str or os.PathLike
        The final paths, of different names; their folders must exist.

    Yields
    ------
    list of str
        One temporary path per final path, in the same order.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> with replacing(folder / "a.txt", folder / "b.txt") as (a, b):
    ...     _ = pathlib.Path(a).write_text("one")
    ...     _ = pathlib.Path(b).write_text("two")
    >>> sorted(p.name for p in folder.iterdir()), (folder / "b.txt").read_text()
    (['a.txt', 'b.txt'], 'two')
    """
    finals = [Path(p) for p in paths]
    work: dict[Path, Path] = {}
    with _terminate_raises():
        try:
            for path in finals:
                if path.parent not in work:
                    work[path.parent] = Path(tempfile.mkdtemp(dir=path.parent,
                                                              prefix=f".{path.stem}."))
            temps = [work[path.parent] / path.name for path in finals]
            for folder in work.values():
                (folder / "old").mkdir()
            backups = [work[path.parent] / "old" / path.name for path in finals]
            for tmp in temps:
                open(tmp, "x").close()
            try:
                yield [str(tmp) for tmp in temps]
                with _signals_held():    # a signal held comes after the cleaning up
                    _commit(temps, finals, backups)
                    _remove(work.values())
            except OSError as err:       # named by the user's path, not a temporary one
                raise _as_final(err, work, finals) from None
        finally:
            _remove(work.values())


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
