"""Reproduction check, git access: the committed side is the blobs of ``HEAD``.

A user's ``snakemake --cores 2`` rebuilds the published files in place, so the working tree
of a checkout no longer holds what is committed; the check reads the committed files from
``HEAD`` (``git ls-tree``, ``git cat-file``) into a scratch directory instead.
"""

from __future__ import annotations

import subprocess
from collections.abc import Sequence
from pathlib import Path

__all__ = ["NotACheckout", "export_head", "head_commit"]


class NotACheckout(ValueError):
    """The committed tree is not the top of a git checkout with a commit (one-line message)."""


def _git(repo: Path, *args: str, data: bytes | None = None) -> bytes:
    res = subprocess.run(["git", "-C", str(repo), *args], input=data, capture_output=True, check=False)
    if res.returncode:
        msg = res.stderr.decode(errors="replace").strip().splitlines()
        raise NotACheckout(f"{repo}: git {args[0]}: {msg[-1] if msg else 'failed'}")
    return res.stdout


def head_commit(repo: Path) -> str:
    """The commit of ``HEAD`` of the checkout whose top is ``repo``.

    Raises
    ------
    NotACheckout
        If ``repo`` is not a git checkout, not its top (a plain directory inside another
        checkout), or has no commit yet.
    """
    try:
        prefix = _git(repo, "rev-parse", "--show-prefix").decode().strip()
    except (OSError, NotACheckout):
        raise NotACheckout(
            f"{repo} is not a git checkout: pass --committed-worktree to compare its files as they are"
        ) from None
    if prefix:
        raise NotACheckout(
            f"{repo} is a directory inside a git checkout, not its top: pass the top, "
            "or --committed-worktree to compare its files as they are"
        )
    try:
        return _git(repo, "rev-parse", "--verify", "HEAD^{commit}").decode().strip()
    except NotACheckout:
        raise NotACheckout(f"{repo}: the checkout has no commit (HEAD) to compare with") from None


def _head_blobs(repo: Path, prefixes: Sequence[str]) -> list[tuple[str, str]]:
    """``(path, blob id)`` of every file of ``HEAD`` under ``prefixes``."""
    out = []
    for entry in _git(repo, "ls-tree", "-r", "-z", "HEAD", "--", *prefixes).split(b"\0"):
        if not entry:
            continue
        meta, path = entry.split(b"\t", 1)
        _mode, kind, sha = meta.decode().split()
        if kind == "blob":  # a submodule (commit) has no content here
            out.append((path.decode(), sha))
    return out


def _cat_blobs(repo: Path, shas: list[str]) -> list[bytes | None]:
    """The contents of the blobs, ``None`` for one missing from the object store."""
    raw = _git(repo, "cat-file", "--batch", data="".join(f"{s}\n" for s in shas).encode())
    out: list[bytes | None] = []
    pos = 0
    for _ in shas:
        end = raw.index(b"\n", pos)
        head = raw[pos:end].split()
        pos = end + 1
        if len(head) < 3 or head[1] == b"missing":
            out.append(None)
            continue
        size = int(head[2])
        out.append(raw[pos : pos + size])
        pos += size + 1  # the content is followed by a newline
    return out


def export_head(repo: Path, dest: Path, prefixes: Sequence[str]) -> list[str]:
    """Write the files of ``HEAD`` under ``prefixes`` (paths or directories) into ``dest``.

    Returns
    -------
    list of str
        One line per file of ``HEAD`` whose content is not in the repository (a partial or
        shallow clone), which therefore cannot be compared.
    """
    head_commit(repo)
    entries = _head_blobs(repo, prefixes)
    lines = []
    for (path, _sha), data in zip(entries, _cat_blobs(repo, [s for _p, s in entries]), strict=True):
        if data is None:
            lines.append(f"{path}: in HEAD but its content is missing from the repository (not compared)")
            continue
        target = dest / path
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)
    return lines
