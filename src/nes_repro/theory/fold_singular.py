"""The left fold's passage: the folded singularity ``rho^F`` and the fold-passage parameter.

:func:`rho_fold_singular` is the closed form of ``rho^F``, :func:`rho_fold_singular_numeric`
its independent check (the rho where a fixed point of eq:eqPFSF reaches the left fold);
:func:`fold_slope` and :func:`fold_passage_kappa` measure how far the passage is from the
Airy law (conditions 2 and 3 of :mod:`nes_repro.theory.mechanism`).
"""

from __future__ import annotations

import math

from nes_repro.model.rootfind import refine_root
from nes_repro.theory.centre_manifold import centre_manifold_coefficients, left_fold_state
from nes_repro.theory.roots import rho_f_zero
from nes_repro.theory.zeroth_order import check_mu, fixed_points, fold_points, rho_S

__all__ = [
    "f_at_left_fold",
    "fold_passage_kappa",
    "fold_slope",
    "rho_fold_singular",
    "rho_fold_singular_numeric",
]


def f_at_left_fold(rho: float, a: complex, b: complex, mu: float, alpha: float) -> float:
    """``f^LF``: the slow flow's ``f`` (eq:slowReal) at the left fold, affine in rho."""
    r, s, d = left_fold_state(mu, alpha)
    return (rho - a.real) * r - (b.real * math.cos(d) - b.imag * math.sin(d)) * s


def rho_fold_singular(a: complex, b: complex, mu: float, alpha: float) -> float:
    """``rho^F``: the slow flow stops at the left fold, ``f(r^LF, s^LF, Delta^LF) = 0``.

    ``f^LF = (rho - a_R) r^LF - (b_R cos Delta^LF - b_I sin Delta^LF) s^LF`` (eq:slowReal)
    is affine in rho, so

        rho^F = a_R + (b_R cos Delta^LF - b_I sin Delta^LF) s^LF / r^LF,

    :func:`nes_repro.theory.roots.rho_f_zero` (``rho_f`` there and in docs/derivation.md
    section 8; one implementation).  At ``rho^F`` a fixed point of eq:eqPFSF sits on the
    fold: a folded singularity (section 3.3).  ``alpha`` cancels.
    """
    check_mu(mu)
    return rho_f_zero(a, b, mu, alpha)


def fold_slope(a: complex, b: complex, mu: float, alpha: float) -> float:
    """``f_q``: derivative of ``f`` along the fold direction ``r_a`` at the left fold.

    ``f_q = d_s f r_a[0] + d_Delta f r_a[1]`` at ``(r^LF, s^LF, Delta^LF)``, with
    ``d_s f = -(b_R cos Delta - b_I sin Delta)`` and
    ``d_Delta f = (b_R sin Delta + b_I cos Delta) s``; independent of rho.  It depends on the
    normalisation of ``r_a`` like ``a1`` does; :func:`fold_passage_kappa` does not.
    """
    check_mu(mu)
    _, s, d = left_fold_state(mu, alpha)
    _, _, r_a = centre_manifold_coefficients(mu, alpha)
    fs = -(b.real * math.cos(d) - b.imag * math.sin(d))
    fd = (b.real * math.sin(d) + b.imag * math.cos(d)) * s
    return float(fs * r_a[0] + fd * r_a[1])


def fold_passage_kappa(rho: float, a: complex, b: complex, mu: float, alpha: float, eps: float) -> float:
    """Fold-passage parameter ``kappa = |f_q| |eps a2 / a1^2|^(1/3) / (f^LF)^(2/3)``.

    Derivation (docs/mechanism.md): with ``eps q' = a1 q^2 + a2 (r - r^LF)`` and
    ``r' = f^LF + f_q q``, the scaling of eq:vepsh gives ``eps_hat Q' = Q^2 + V``,
    ``V' = 1 + (f_q / f^LF) Q``; in the Airy inner region ``Q ~ eps_hat^(1/3)`` the second
    term is ``kappa``.  Invariant under ``r_a -> c r_a`` (``a1 -> c a1``, ``a2 -> a2 / c``,
    ``f_q -> c f_q``).  ``inf`` where ``f^LF <= 0``.
    """
    check_mu(mu)
    fLF = f_at_left_fold(rho, a, b, mu, alpha)
    if not fLF > 0:
        return math.inf
    a1, a2, _ = centre_manifold_coefficients(mu, alpha)
    fq = fold_slope(a, b, mu, alpha)
    return abs(fq) * abs(eps * a2 / a1**2) ** (1.0 / 3.0) / fLF ** (2.0 / 3.0)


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
