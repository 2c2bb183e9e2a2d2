"""Reading a file a user names: a regular UTF-8 text file of bounded size, or a one-line refusal.

A structure file, a claims file or a table may be given as a FIFO, a device (``/dev/zero``
reports a size of 0 and never ends), a directory, a file in another encoding, or a file far
too large; each is refused before it is read, or as soon as its bytes show it, by a
:class:`~nes_repro.model.errors.ParameterError` naming the file and the problem.
"""

from __future__ import annotations

import codecs
import os
import stat
from pathlib import Path

from nes_repro.model.errors import ParameterError

__all__ = ["read_user_text"]

#: Byte-order marks of the encodings a text editor may have saved a file in instead of UTF-8.
_BOMS = {
    codecs.BOM_UTF32_LE: "UTF-32",
    codecs.BOM_UTF32_BE: "UTF-32",
    codecs.BOM_UTF16_LE: "UTF-16",
    codecs.BOM_UTF16_BE: "UTF-16",
}


def read_user_text(path: str | os.PathLike, what: str, max_bytes: int) -> str:
    """The text of ``path``, checked to be a regular UTF-8 file of at most ``max_bytes`` bytes.

    Parameters
    ----------
    path : path-like
    what : str
        What the file is, for the message (``"structure file"``).
    max_bytes : int
        The largest size accepted; at most ``max_bytes + 1`` bytes are ever read, so a file
        that grows while it is read cannot exhaust memory.

    Raises
    ------
    ParameterError
        ``"<path>: <problem>"``: missing or unreadable, not a regular file, too large, or
        not UTF-8 text (with the offset of the first bad byte, or the encoding its
        byte-order mark names).
    """
    shown = os.fspath(path)
    try:
        st = os.stat(path)
    except OSError as err:
        raise ParameterError(f"cannot read {what} {shown!r}: {err.strerror or err}") from None
    if not stat.S_ISREG(st.st_mode):
        kind = "a directory" if stat.S_ISDIR(st.st_mode) else "not a regular file (a device, FIFO or socket)"
        raise ParameterError(f"{shown}: the {what} is {kind}")
    if st.st_size > max_bytes:
        raise ParameterError(f"{shown}: {st.st_size} bytes is over the {max_bytes} bytes a {what} may have")
    try:
        with Path(path).open("rb") as fh:
            raw = fh.read(max_bytes + 1)
    except OSError as err:
        raise ParameterError(f"cannot read {what} {shown!r}: {err.strerror or err}") from None
    if len(raw) > max_bytes:
        raise ParameterError(f"{shown}: over the {max_bytes} bytes a {what} may have")
    for bom, name in _BOMS.items():
        if raw.startswith(bom):
            raise ParameterError(f"{shown}: the {what} is {name} text, not UTF-8: save it as UTF-8")
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        raise ParameterError(
            f"{shown}: the {what} is not UTF-8 text (byte 0x{raw[err.start]:02x} at offset {err.start})"
        ) from None
