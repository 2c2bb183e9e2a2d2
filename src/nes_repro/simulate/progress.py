"""A tqdm progress bar on stderr that is a no-op when disabled (one class for every long run)."""

from __future__ import annotations

import sys

__all__ = ["ProgressBar"]


class ProgressBar:
    """Progress of a long run on stderr; ``enabled=None`` means "only on a terminal".

    Parameters
    ----------
    enabled : bool or None
        Show the bar; ``None``: only when stderr is a terminal (never in logs or CI).
    desc, unit : str
        tqdm's description and unit.
    total : int, optional
        Number of units, if known.
    leave : bool
        Keep the finished bar on screen (an inner bar nested under another one does not).
    """

    def __init__(
        self, enabled: bool | None, desc: str, unit: str, total: int | None = None, leave: bool = True
    ) -> None:
        self.enabled = sys.stderr.isatty() if enabled is None else bool(enabled)
        self.bar = None
        if self.enabled:
            from tqdm import tqdm

            self.bar = tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=leave)

    def set_postfix_str(self, s: str) -> None:
        if self.bar is not None:
            self.bar.set_postfix_str(s)

    def update(self, n: int) -> None:
        if self.bar is not None:
            self.bar.update(n)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
