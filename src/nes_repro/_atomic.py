"""Atomic file writing, shared by every writer of the package (netCDF, JSON, Markdown, PDF).

A reader never sees a half-written file and an interrupted write leaves no output: the
content goes to a temporary file in the target's directory, which is renamed over the
target (``os.replace``) only once it is complete.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path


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
        # mkstemp makes the file private (0600); give it the mode a plain open() would
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    return path


def atomic_write_text(path: str | os.PathLike, text: str, *, make_parents: bool = False) -> Path:
    """Write ``text`` to ``path`` atomically (UTF-8)."""

    def _write(tmp: str) -> None:
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(text)

    return atomic_write(path, _write, make_parents=make_parents)
