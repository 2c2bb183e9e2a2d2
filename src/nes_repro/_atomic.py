"""Atomic file writing, shared by every writer of the package (netCDF, JSON, Markdown, PDF).

A reader never sees a half-written file and an interrupted write leaves no output: the
content goes to a temporary file in the target's directory, which is renamed over the
target (``os.replace``) only once it is complete.
"""

from __future__ import annotations

import contextlib
import errno
import os
import tempfile
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path

from nes_repro._interrupt import raise_if_stopped

__all__ = ["atomic_files", "atomic_write", "atomic_write_text", "check_writable_dir"]


def _plain_mode(tmp: str) -> None:
    # mkstemp makes the file private (0600); give it the mode a plain open() would
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)


def atomic_write(
    path: str | os.PathLike, write: Callable[[str], None], *, make_parents: bool = False
) -> Path:
    """Call ``write(tmp)`` on a temporary path, then move it onto ``path``.

    Parameters
    ----------
    path : path-like
        Target file; its directory must exist.
    write : callable
        Writes the whole content to the path it is given.
    make_parents : bool
        Create the target's directory if it does not exist.

    Returns
    -------
    Path
        The written path.
    """
    path = Path(path)
    parent = path.parent if str(path.parent) else Path(".")
    if make_parents:
        parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=path.suffix or ".tmp", dir=parent)
    os.close(fd)
    try:
        write(tmp)
        _plain_mode(tmp)
        raise_if_stopped()  # a stop requested (SIGTERM, Ctrl-C) leaves no output
        os.replace(tmp, path)
    except BaseException as err:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(err, OSError) and err.filename is None and err.errno is not None:
            # a write that fails (a full disk) names the target, not nothing
            raise OSError(err.errno, err.strerror, str(path)) from err
        raise
    return path


def atomic_write_text(path: str | os.PathLike, text: str, *, make_parents: bool = False) -> Path:
    """Write ``text`` to ``path`` atomically (UTF-8)."""

    def _write(tmp: str) -> None:
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(text)

    return atomic_write(path, _write, make_parents=make_parents)


@contextlib.contextmanager
def atomic_files(paths: Iterable[str | os.PathLike]) -> Iterator[dict[str, str]]:
    """Write several files as one: each to a temporary path, all renamed only once every one is complete.

    Yields ``{path: temporary path}`` (the temporary files sit in the targets' directories,
    which are created). When the block ends normally the temporary files are renamed onto
    their targets, one after the other with nothing in between; when it ends otherwise (an
    error, Ctrl-C, a handled SIGTERM, a full disk) or a stop was requested
    (:mod:`nes_repro._interrupt`), they are removed and no target changes.
    """
    staged: dict[str, str] = {}
    try:
        for p in map(Path, paths):
            p.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=p.suffix or ".tmp", dir=p.parent)
            os.close(fd)
            staged[str(p)] = tmp
        try:
            yield dict(staged)
        except OSError as err:
            # a temporary file's name means nothing to the user: name its target
            target = next((t for t, tmp in staged.items() if err.filename == tmp), None)
            if target is None or err.errno is None:
                raise
            raise OSError(err.errno, err.strerror, target) from err
        for tmp in staged.values():
            _plain_mode(tmp)
        raise_if_stopped()
        for target, tmp in staged.items():
            os.replace(tmp, target)
    finally:
        for tmp in staged.values():
            with contextlib.suppress(OSError):
                os.unlink(tmp)  # only the ones not renamed remain


def check_writable_dir(path: str | os.PathLike, option: str) -> Path:
    """Create directory ``path`` if needed and prove a file can be written in it, before any work.

    Raises
    ------
    OSError
        With the directory as its filename, when it cannot be created or written.
    ValueError
        When ``path`` is empty.
    """
    if not str(path).strip():
        raise ValueError(f"{option} must name a directory, got {str(path)!r}")
    d = Path(path)
    if d.is_symlink() and not d.exists():
        # a dangling link or a loop of links: mkdir would say "File exists"
        why = "a symbolic link that resolves to no directory (dangling, or a loop)"
        raise OSError(errno.ENOENT, why, str(d))
    d.mkdir(parents=True, exist_ok=True)
    fd, probe = tempfile.mkstemp(prefix=".write-test.", dir=d)
    os.close(fd)
    os.unlink(probe)
    return d
