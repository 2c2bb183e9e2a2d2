"""Root finding for the zeroth-order and eps-corrected limits, from the structure of the problem.

Every solver returns a :class:`Root`: the value (``nan`` when the quantity does not exist
for this structure), the residual of its defining equation at that value (the root is put
back into the equation it solves) and, when it is ``nan``, the condition that makes it not
exist.  Brackets come from the special points of the slow flow, not from guessed steps:

* ``rho_f``: the ``f^LF = 0`` point, closed form because ``f^LF`` is linear in rho;
* ``a_R``: below it ``f < 0`` at large ``s``, so no trajectory can grow without bound;
* ``rho^S`` (eq:exPF): the fixed points ``s^e_{1,2}`` merge and vanish;
* ``rho^U_0`` (eq:rho10): the landing point ``s^U`` is a fixed point;
* ``1/sqrt(3)`` (eq:rocond): the folds merge.

Where the geometry is not known a dense sign scan is used; a ``nan`` of a residual is a
region to step around, never an answer.  docs/derivation.md (section 8) derives the
reductions used here: with ``Y = 1 - 3 alpha s^2/4`` and ``c = a_R - rho`` the slow field on
the manifold is ``r f = s^2 P(Y)``, ``P(Y) = -c (Y^2 + mu^2) + b_I Y + mu b_R``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from nes_repro.model.rootfind import refine_root
from nes_repro.model.structure import MU_MAX
from nes_repro.theory.centre_manifold import airy_zeros, centre_manifold_coefficients
from nes_repro.theory.zeroth_order import (
    critical_manifold,
    f_on_manifold,
    fixed_points,
    fold_points,
    mu0_opt,
    mu_star_closed_form,
    rho0_U,
    rho_S,
    s_up,
)

__all__ = [
    "Root",
    "rho_f_zero",
    "largest_fixed_point",
    "solve_rho0_U",
    "solve_mu_star",
    "solve_mu0_opt",
    "solve_rho_eps_U",
    "solve_rho0_limit",
    "stationary_rho0_U",
]


@dataclass(frozen=True)
class Root:
    """A solution of a defining equation, or the reason why there is none.

    Attributes
    ----------
    value : float
        ``nan`` when the quantity does not exist.
    residual : float
        The defining equation evaluated at ``value`` (``nan`` with ``value``).
    reason : str or None
        Why ``value`` is ``nan``; or a note on which branch / end point ``value`` is.
    kind : str
        ``"root"`` (solves the equation), ``"end"`` (the limit is an end point of the
        domain, e.g. ``rho^S``) or ``"none"``.
    """

    value: float
    residual: float = math.nan
    reason: str | None = None
    kind: str = "root"

    @property
    def ok(self) -> bool:
        return math.isfinite(self.value)


def _none(reason: str) -> Root:
    return Root(math.nan, math.nan, reason, "none")


def _folds_exist(mu: float) -> str | None:
    if not (math.isfinite(mu) and 0.0 < mu < MU_MAX):
        return f"mu={mu:.6g} is not in (0, 1/sqrt(3)={MU_MAX:.6f}): no fold points (eq:rocond)"
    return None


def rho_f_zero(a: complex, b: complex, mu: float, alpha: float) -> float:
    """``rho_f``: the value of rho at which ``f^LF = f(r^LF, s^LF, Delta^LF)`` vanishes.

    ``f^LF = (rho - a_R) r^LF - (b_R cos Delta^LF - b_I sin Delta^LF) s^LF`` is linear in rho
    with slope ``r^LF > 0``: ``f^LF > 0`` (the slow flow climbs to the left fold) iff
    ``rho > rho_f``.  Independent of alpha (``s^LF / r^LF`` is).
    """
    fp = fold_points(mu, alpha)
    d = fp["Delta_LF"]
    return a.real + (b.real * math.cos(d) - b.imag * math.sin(d)) * fp["s_LF"] / fp["r_LF"]


def largest_fixed_point(rho, a: complex, b: complex, mu: float, alpha: float):
    """Largest nontrivial fixed point ``s > 0`` of the slow subsystem (``nan`` if none).

    The roots ``Y`` of ``c Y^2 - b_I Y + c mu^2 - mu b_R = 0`` (``c = a_R - rho``), mapped to
    ``s = sqrt(4 (1 - Y) / (3 alpha))`` where ``Y < 1``.  Where both roots exist this is
    ``s^e_2`` of eq:eqPFSF; where only one has ``s^2 > 0`` it is that one.  Vectorised.
    """
    rho = np.asarray(rho, dtype=float)
    c = a.real - rho
    disc = b.imag**2 - 4.0 * mu * c * (mu * c - b.real)
    sq = np.sqrt(np.where(disc >= 0, disc, np.nan))
    with np.errstate(divide="ignore", invalid="ignore"):
        y1 = (b.imag + sq) / (2.0 * c)
        y2 = (b.imag - sq) / (2.0 * c)
        # c = 0: the quadratic is linear, one root
        y_lin = np.where(b.imag != 0, -mu * b.real / np.where(b.imag != 0, b.imag, 1.0), np.nan)
        y1 = np.where(c == 0, y_lin, y1)
        y2 = np.where(c == 0, np.nan, y2)
        ymin = np.fmin(np.where(y1 < 1, y1, np.nan), np.where(y2 < 1, y2, np.nan))
        s = np.sqrt(4.0 * (1.0 - ymin) / (3.0 * alpha))
    return s if s.ndim else float(s)


def solve_rho0_U(a: complex, b: complex, mu: float, alpha: float = 1.0) -> Root:
    """``rho^U_0``: the landing point ``s^U`` is a fixed point (eq:rho10).

    ``P(Y_U) = 0`` is linear in rho, so the closed form is the only root; it is checked by
    substitution (``f(s^U) = 0``).  ``reason`` says on which branch it lies: ``s^e_2`` (the
    largest fixed point, the paper's case, ``mu < mu*``) or ``s^e_1`` (``mu > mu*``: then
    ``s^e_2 > s^U`` and the zeroth-order limit is ``rho^S``).
    """
    why = _folds_exist(mu)
    if why:
        return _none(why)
    r = rho0_U(a, b, mu)
    sU = s_up(mu, alpha)
    S = math.sqrt(1.0 - 3.0 * mu**2)
    Y = (1.0 - 2.0 * S) / 3.0
    scale = abs(b) + abs(a.real - r) + 1e-300
    res = (-(a.real - r) * (Y**2 + mu**2) + b.imag * Y + mu * b.real) / scale
    smax = largest_fixed_point(r, a, b, mu, alpha)
    branch = "s_e2" if math.isfinite(smax) and abs(smax - sU) <= 1e-7 * sU else "s_e1"
    note = None
    if branch == "s_e1":
        note = (
            f"at rho^U_0 the landing point s^U is s^e_1 (s^e_2={smax:.6g} > s^U={sU:.6g}, "
            "mu > mu*): the zeroth-order limit is rho^S (eq:laidNES)"
        )
    return Root(r, res, note, branch)


def _touch_D(mu, b: complex):
    # Y_U(mu) - Y_d(mu): rho^U_0 = rho^S  <=>  s^U is the double root at rho^S
    S = np.sqrt(1.0 - 3.0 * np.asarray(mu) ** 2)
    return (1.0 - 2.0 * S) / 3.0 + b.imag * np.asarray(mu) / (abs(b) - b.real)


def solve_mu_star(a: complex, b: complex) -> Root:
    """``mu*``: ``rho^U_0(mu) = rho^S(mu)`` (section 3.5), closed form
    (:func:`nes_repro.theory.zeroth_order.mu_star_closed_form`, derivation there).

    Residual: ``(rho^U_0 - rho^S) / (1 + |rho^S|)`` at ``mu*``.
    """
    m, why = mu_star_closed_form(b)
    if why:
        return _none(why)
    rs = rho_S(a, b, m)
    return Root(m, (rho0_U(a, b, m) - rs) / (1.0 + abs(rs)))


def stationary_rho0_U(mu, b: complex):
    """``Phi(mu) = 2 b_I mu (1 + S) - b_R (2 - 2 S - S^2)``: ``d rho^U_0 / d mu = 0`` iff ``Phi = 0``.

    From ``rho^U_0 = a_R - 3 (b_I (1 - 2S) + 3 b_R mu) / (2 - S)^2`` (eq:rho10 rewritten with
    ``S = sqrt(1 - 3 mu^2)``); docs/derivation.md section 8.
    """
    mu = np.asarray(mu, dtype=float)
    S = np.sqrt(1.0 - 3.0 * mu**2)
    return 2.0 * b.imag * mu * (1.0 + S) - b.real * (2.0 - 2.0 * S - S**2)


def solve_mu0_opt(a: complex, b: complex, n_scan: int = 800) -> Root:
    """``mu^opt_0``: interior maximiser of ``rho^U_0(mu)`` on ``(0, 1/sqrt 3)``.

    The stationary points are the roots of :func:`stationary_rho0_U` (a dense sign scan
    on ``(0, 1/sqrt 3)``, refined by Brent's method); the ones that are local maxima are
    kept and the highest is returned.  eq:muopt0 is one branch of this equation, real
    only for ``b_I > 0`` (docs/errata.md E14).  Residual: the centred-difference slope
    ``d rho^U_0 / d mu`` at the root (step 1e-6).  Where eq:muopt0 is real and within 1e-6 of
    the root it is the value returned (the paper's closed form, to full precision).
    """
    grid = np.linspace(1e-9, MU_MAX * (1.0 - 1e-12), n_scan)
    phi = stationary_rho0_U(grid, b)
    best: tuple[float, float] | None = None
    h = 1e-6
    for i in np.flatnonzero(np.sign(phi[:-1]) * np.sign(phi[1:]) < 0):
        m = refine_root(
            lambda x: float(stationary_rho0_U(x, b)),
            grid[i],
            grid[i + 1],
            xtol=1e-14,
            sign_hint=(phi[i], phi[i + 1]),
        )
        lo, hi = max(m - h, 1e-12), min(m + h, MU_MAX * (1 - 1e-14))
        r0, rl, rh = rho0_U(a, b, m), rho0_U(a, b, lo), rho0_U(a, b, hi)
        if r0 >= max(rl, rh) and (best is None or r0 > best[1]):
            best = (m, r0)
    if best is None:
        ends = (rho0_U(a, b, 1e-6), rho0_U(a, b, MU_MAX * (1 - 1e-6)))
        where = "as mu -> 0" if ends[0] > ends[1] else "as mu -> 1/sqrt(3)"
        return _none(
            f"rho^U_0(mu) has no interior maximum in (0, 1/sqrt(3)): its supremum is {where} "
            f"(b={b.real:.4g}{b.imag:+.4g}j)"
        )
    m = best[0]
    m_cf = mu0_opt(a, b)
    if math.isfinite(m_cf) and abs(m_cf - m) < 1e-6:
        m = m_cf  # eq:muopt0 is this branch (b_I > 0): report the paper's closed form
    lo, hi = max(m - h, 1e-12), min(m + h, MU_MAX * (1 - 1e-14))
    slope = (rho0_U(a, b, hi) - rho0_U(a, b, lo)) / (hi - lo)
    return Root(m, slope)


class _EpsResidual:
    """``F(rho) = H(s^e_2(rho)) - r^LF - K^inf(rho) eps^(2/3)`` (eq:defNewrhoml), vectorised.

    ``s^e_2`` is the largest fixed point; where none exists ``H(s^e_2) = 0`` (the limit of
    ``H`` as the fixed point reaches ``s = 0``), which keeps ``F`` continuous.  Only defined
    for ``rho > rho_f`` (``K^inf`` needs ``f^LF > 0``).
    """

    def __init__(self, a: complex, b: complex, mu: float, alpha: float, eps: float):
        self.a, self.b, self.mu, self.alpha = a, b, mu, alpha
        fp = fold_points(mu, alpha)
        self.r_LF, self.s_LF = fp["r_LF"], fp["s_LF"]
        d = fp["Delta_LF"]
        self.f_off = (b.real * math.cos(d) - b.imag * math.sin(d)) * self.s_LF
        a1, a2, _ = centre_manifold_coefficients(mu, alpha)
        self.a1, self.a2 = a1, a2
        self.nu = eps ** (2.0 / 3.0) if eps > 0 else 0.0
        self.z_ai = airy_zeros()[1]

    def f_LF(self, rho):
        return (np.asarray(rho, dtype=float) - self.a.real) * self.r_LF - self.f_off

    def __call__(self, rho):
        rho = np.asarray(rho, dtype=float)
        f = self.f_LF(rho)
        with np.errstate(invalid="ignore"):
            kinf = np.where(
                f > 0,
                self.z_ai * (self.a1 / self.a2) * np.abs(f * self.a2 / self.a1**2) ** (2.0 / 3.0),
                np.nan,
            )
        s = largest_fixed_point(rho, self.a, self.b, self.mu, self.alpha)
        h = np.where(np.isfinite(s), critical_manifold(np.nan_to_num(s), self.mu, self.alpha), 0.0)
        out = h - self.r_LF - (kinf * self.nu if self.nu > 0 else 0.0)
        return out if out.ndim else float(out)


def _check_substitution(root: float, a, b, mu, alpha, eps) -> float:
    """Residual of eq:defNewrhoml through the scalar path (eq:eqPFSF, f on the manifold, eq:aa)."""
    s1, s2 = fixed_points(root, a, b, mu, alpha)
    s = np.nanmax([s1, s2]) if (math.isfinite(s1) or math.isfinite(s2)) else math.nan
    fp = fold_points(mu, alpha)
    f_lf = float(f_on_manifold(fp["s_LF"], root, a, b, mu, alpha))
    a1, a2, _ = centre_manifold_coefficients(mu, alpha)
    if eps == 0:
        return float(critical_manifold(s, mu, alpha)) - fp["r_LF"]
    kinf = airy_zeros()[1] * (a1 / a2) * (f_lf * a2 / a1**2) ** (2.0 / 3.0) if f_lf > 0 else math.nan
    return float(critical_manifold(s, mu, alpha)) - fp["r_LF"] - kinf * eps ** (2.0 / 3.0)


def solve_rho_eps_U(
    a: complex, b: complex, mu: float, alpha: float, eps: float, xtol: float = 1e-12, n_scan: int = 400
) -> Root:
    """``rho^U_eps``: root of eq:defNewrhoml that continues the zeroth-order limit.

    Domain: ``rho in (max(rho_f, a_R), rho^S)``: below ``rho_f`` the flow does not reach
    the fold (a stable fixed point on the left branch), below ``a_R`` no trajectory grows
    without bound (``f < 0`` at large ``s``), above ``rho^S`` no fixed point bars the right
    branch.  ``F > 0`` (``s^e_2`` above the landing point) is harmless.  The root is the
    first ``+ -> -`` crossing of ``F`` scanning up from the lower end, with ``rho^U_0``
    (where ``F < 0`` whenever ``s^U`` is ``s^e_2`` and ``f^LF(rho^U_0) > 0``) among the scan
    points and the scan densified towards it; refined by Brent's method and checked by
    substitution.

    Returns ``kind="end"`` with ``value`` just below ``rho^S`` when ``F > 0`` up to ``rho^S``
    (the limit is the disappearance of the fixed points, eq:exPF), and ``nan`` with the
    reason when ``F <= 0`` already at the lower end (``f^LF`` changes sign above the
    landing-point condition: the limit is then ``rho_f``, outside the Airy law).
    """
    why = _folds_exist(mu)
    if why:
        return _none(why)
    if not (math.isfinite(eps) and eps > 0):
        return _none(f"eps={eps!r} is not > 0")
    return _first_crossing(a, b, mu, alpha, eps, xtol, n_scan)


def solve_rho0_limit(a: complex, b: complex, mu: float, alpha: float, n_scan: int = 400) -> Root:
    """Zeroth-order mitigation limit on the critical manifold, for any structure.

    The first rho above ``max(rho_f, a_R)`` at which the landing point ``s^U`` is above the
    largest fixed point (``H(s^e_2) <= r^LF``), else ``rho^S``: eq:laidNES where its
    assumptions hold (``rho^U_0 > max(rho_f, a_R)``), and otherwise ``rho_f`` (the
    left-branch fixed point reaches the fold: ``kind="end"``), ``a_R`` or ``rho^S``.
    """
    why = _folds_exist(mu)
    if why:
        return _none(why)
    return _first_crossing(a, b, mu, alpha, 0.0, 1e-13, n_scan)


def _first_crossing(a, b, mu, alpha, eps, xtol, n_scan) -> Root:
    F = _EpsResidual(a, b, mu, alpha, eps)
    rS = rho_S(a, b, mu)
    rf = rho_f_zero(a, b, mu, alpha)
    r0 = rho0_U(a, b, mu)
    lo = max(rf, a.real)
    hi = rS - 1e-10 * max(1.0, abs(rS))
    name = "eq:defNewrhoml" if eps > 0 else "H(s^e_2) = r^LF"
    if not lo < hi:
        return _none(
            f"f^LF <= 0 up to rho^S={rS:.6g} (f^LF = 0 at rho_f={rf:.6g}): the slow flow never "
            f"reaches the left fold where s^e_2 exists; {name} has no root"
        )
    span = hi - lo
    lo_in = lo + 1e-12 * max(1.0, abs(lo)) + 1e-9 * span
    pts = [np.linspace(lo_in, hi, n_scan)]
    if lo_in < r0 < hi:
        # the root lies O(eps^(2/3)) below rho^U_0: cluster points there
        d = np.geomspace(1e-9, 1.0, 120) * (r0 - lo_in)
        pts += [r0 - d, np.array([r0]), np.minimum(r0 + np.geomspace(1e-9, 1.0, 40) * (hi - r0), hi)]
    pts += [hi - np.geomspace(1e-9, 1.0, 40) * span, lo_in + np.geomspace(1e-9, 1.0, 40) * span]
    grid = np.unique(np.clip(np.concatenate(pts), lo_in, hi))
    vals = F(grid)
    fin = np.isfinite(vals)
    if not fin.any():
        return _none(f"{name} is undefined on the whole domain (numerical)")
    i0 = int(np.flatnonzero(fin)[0])
    if vals[i0] <= 0:
        where = "rho_f, where f^LF = 0" if rf >= a.real else "a_R, below which nothing grows"
        if eps == 0:
            return Root(float(lo), float(vals[i0]), f"the limit is {where} (rho={lo:.6g})", "end")
        return _none(
            f"the landing point is already above s^e_2 where the slow flow starts to reach "
            f"the fold or to grow (rho={lo:.6g}, {where}; rho^U_0={r0:.6g}): {name} has no "
            "root; the limit is set by f^LF changing sign (a folded singularity), outside the "
            "Airy scaling law"
        )
    # first + -> - crossing between consecutive finite samples (NaN samples are stepped over)
    idx = np.flatnonzero(fin)
    v = vals[idx]
    cross = np.flatnonzero((v[:-1] > 0) & (v[1:] <= 0))
    if cross.size == 0:
        if not (vals[-1] > 0):
            return _none(f"{name}: no sign change found on the domain (numerical)")
        return Root(float(hi), float(vals[-1]), "F > 0 up to rho^S: the limit is rho^S (eq:exPF)", "end")
    j = cross[0]
    x0, x1 = float(grid[idx[j]]), float(grid[idx[j + 1]])
    hint = (float(v[j]), float(v[j + 1]))
    if not np.all(fin[idx[j] : idx[j + 1] + 1]):
        # a NaN gap inside the bracket: bisect around it on finite values
        x0, x1, hint = _shrink_gap(F, x0, x1, hint)
    # the scan's own zero is a root; otherwise refine with the vectorised F on one point,
    # the function that bracketed it (the scalar path may round the ends differently)
    if hint[1] == 0.0:
        root = x1
    else:
        root = refine_root(lambda x: float(F(np.array([x]))[0]), x0, x1, xtol=xtol, sign_hint=hint)
    if eps == 0 and abs(root - r0) <= 1e-9 * (1 + abs(r0)):
        root = r0  # the crossing is the closed form eq:rho10
    res = _check_substitution(root, a, b, mu, alpha, eps)
    scale = 1e-7 * max(1.0, F.r_LF)
    if not abs(res) <= scale:
        return _none(f"{name}: bracket [{x0:.6g}, {x1:.6g}] gave rho={root:.6g} with residual {res:.3g}")
    note = None
    if cross.size > 1:
        other = float(grid[idx[cross[1]]])
        note = f"{name} has several roots; the first is used (another near rho={other:.6g})"
    return Root(root, res, note, "root")


def _shrink_gap(F, x0: float, x1: float, hint: tuple[float, float], n: int = 60):
    """A bracket inside ``[x0, x1]`` with finite values between its ends, with its values."""
    xs = np.linspace(x0, x1, n)
    v = F(xs)
    ok = np.flatnonzero(np.isfinite(v))
    for k in range(ok.size - 1):
        if v[ok[k]] > 0 >= v[ok[k + 1]] and ok[k + 1] == ok[k] + 1:
            return float(xs[ok[k]]), float(xs[ok[k + 1]]), (float(v[ok[k]]), float(v[ok[k + 1]]))
    return x0, x1, hint
