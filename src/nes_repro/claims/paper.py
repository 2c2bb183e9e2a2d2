"""Where the paper's LaTeX source is: the registries cite it by line.

The source is not part of the repository (it is the paper's, not ours).  It is looked up
through the environment variable :data:`ENV_VAR`, else at :data:`RELATIVE_PATH` next to the
repository (``../shared/paper/`` seen from the repository root).
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["ENV_VAR", "RELATIVE_PATH", "find_paper"]

ENV_VAR = "NES_REPRO_PAPER"
RELATIVE_PATH = Path("..") / "shared" / "paper" / "bergeot-2021-nes-scaling-law.tex"


def find_paper(repo_root: str | Path) -> tuple[Path | None, str]:
    """``(path, "")`` of the paper's LaTeX, or ``(None, reason)`` when it cannot be found.

    Parameters
    ----------
    repo_root : path
        The repository's root; :data:`RELATIVE_PATH` is resolved against it.

    Returns
    -------
    path : Path or None
        The LaTeX file, when it exists.
    reason : str
        Why it was not found (empty when found), naming where it was looked for.
    """
    env = os.environ.get(ENV_VAR)
    if env:
        p = Path(env)
        if p.is_file():
            return p, ""
        return None, f"{ENV_VAR} = {env!r} is not a file"
    p = (Path(repo_root) / RELATIVE_PATH).resolve()
    if p.is_file():
        return p, ""
    return None, (
        f"the paper's LaTeX is not at {RELATIVE_PATH.as_posix()} (relative to the repository) "
        f"and {ENV_VAR} is not set"
    )
