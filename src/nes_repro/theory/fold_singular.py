"""An independent numerical ``rho^F`` (folded singularity), the check of the closed form.

:func:`nes_repro.theory.mechanism.rho_fold_singular` is the closed form; this module finds
the same point as the rho where a fixed point of eq:eqPFSF reaches the left fold.
"""

from __future__ import annotations

import math

from nes_repro.model.rootfind import refine_root
from nes_repro.theory.zeroth_order import check_mu, fixed_points, fold_points, rho_S

__all__ = ["rho_fold_singular_numeric"]


def rho_fold_singular_numeric(a: complex, b: complex, mu: float, alpha: float) -> float:
    """``rho^F`` as the rho where a fixed point of eq:eqPFSF equals ``s^LF`` (Brent).

    Independent of the closed form: ``s^e_1(rho) - s^LF`` (and ``s^e_2``) are scanned over
    ``(rho^S - 40 (1 + |rho^S|), rho^S)``, each sign change refined and kept only if the
    residual vanishes there.  ``nan`` if neither fixed point crosses the fold.
    """
    check_mu(mu)
    sLF = fold_points(mu, alpha)["s_LF"]
    rS = rho_S(a, b, mu)
    span = 40.0 * (1.0 + abs(rS))
    n = 4001
    grid = [rS - span + span * k / (n - 1) for k in range(n - 1)]
    for idx in (0, 1):

        def g(rho: float, idx: int = idx) -> float:
            return fixed_points(rho, a, b, mu, alpha)[idx] - sLF

        vals = [g(x) for x in grid]
        for i in range(len(grid) - 1):
            v0, v1 = vals[i], vals[i + 1]
            if math.isfinite(v0) and math.isfinite(v1) and v0 * v1 <= 0:
                root = refine_root(g, grid[i], grid[i + 1], xtol=1e-13, sign_hint=(v0, v1))
                # a sign change across the point where s^e_1 appears (s^2 = 0) is a jump
                # of the sorted pair, not a crossing: keep only true roots
                if abs(g(root)) < 1e-9 * max(1.0, sLF):
                    return root
    return math.nan
