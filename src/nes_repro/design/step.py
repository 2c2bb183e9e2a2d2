"""The RK4 step of a full-order run from the structure's own time scales.

The full-order system (eq:systprotec4) runs in the time of the structure file, whatever its
unit.  A fixed step is accurate only as a fraction of the shortest period the run meets
(docs/engine.md), so :func:`full_order_step` takes the largest step of the ladder

``dt = DT_REF * 2**k``  (``k`` an integer, ``DT_REF = DEFAULT_DT["full"] / 2 = 0.05``)

that does not exceed ``STEP_FRACTION * 2 pi / omega_fastest``, ``omega_fastest`` the larger of

* the structure's fastest mode over the parameter range a limit search visits: the largest
  ``|Im lambda|`` of the state matrix ``D(sigma)`` (eq:matA) on ``[sigma_Hopf, sigma_max]``,
  and its largest decay rate ``|Re lambda|`` counted so that ``|Re lambda| dt <= 0.5``
  (:func:`mode_frequency`),
  ``sigma_max`` where ``rho(sigma)`` (eq:rhodef) peaks
  (:func:`~nes_repro.simulate.limits.reachable_rho_max`): a search never maps rho beyond it;
* the NES's own frequency at the largest amplitude a run reaches: its tangent frequency
  ``sqrt(3 k_h) s_max``, ``s_max`` where the right branch of the critical manifold
  eq:RealCMa reaches the amplitude bound ``bound_factor * r^LF`` (a run stops there).  In
  units of ``omega`` it depends on mu only (about 3.0-3.2 for the default bound).

The step is therefore between ``STEP_FRACTION / 2`` and ``STEP_FRACTION`` of the fastest
period, in any time unit: a structure written in seconds with ``omega = 25`` gets a step
32 times smaller than the wing, one with ``omega = 0.04`` a step 16 times larger, and a
copy of a structure with its time scaled by a power of two gets exactly the scaled step.
The ladder keeps the paper's wing on 0.05, half the step of the pipeline's searches: its fastest time
scale is the NES at ``mu -> 1/sqrt 3`` (``omega_fastest = 2.67`` in wing time), for which
``STEP_FRACTION * 2 pi / omega_fastest = 0.059``, in ``[0.05, 0.1)``: ``k = 0``, the step is
0.05 exactly at every mu, eps and NES placement (so are the shipped ``chain3``, ``chain4``
and ``ziegler``; ``hoffmann`` gets 0.025 and ``van_der_pol`` 0.0125).  Halving the step, as
the convergence check of a simulated limit does, is the next rung down.

The initial amplitude follows the same rule in the structure's amplitude scale: the slow
flow is invariant under ``phi -> phi / sqrt(alpha)`` (``alpha = k_h / omega**2``), so its
amplitudes scale as ``1 / sqrt(alpha)``, whatever the file's length unit.
:func:`initial_amplitude` takes the largest ``R0_REF * 2**k`` with
``r0 sqrt(alpha) <= R0_FRACTION``: the wing's ``r0 = 1e-3`` (``sqrt(alpha) = 2.70``) is its
``k = 0``; a copy in millimetres starts 1024 times higher in its own unit, the same
fraction of its amplitudes.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np

from nes_repro.model.errors import ParameterError
from nes_repro.model.rootfind import refine_root
from nes_repro.model.structure import state_matrix
from nes_repro.simulate.limit_search import DEFAULT_DT
from nes_repro.simulate.limits import reachable_rho_max
from nes_repro.theory.reduction import ModalReduction
from nes_repro.theory.zeroth_order import critical_manifold, fold_points, right_fold

__all__ = [
    "DECAY_STEP",
    "DT_REF",
    "R0_FRACTION",
    "R0_REF",
    "initial_amplitude",
    "STEP_FRACTION",
    "StepChoice",
    "full_order_step",
    "ladder_step",
    "mode_frequency",
    "nes_frequency",
]

#: Largest step as a fraction of the fastest period: the wing's design step 0.05 is
#: 1/47 of its fastest period; 1/40 keeps every wing design on it (module docstring) while
#: giving any other structure at least 1/80 of its own fastest period.
STEP_FRACTION = 1.0 / 40.0

#: Reference rung of the step ladder ``DT_REF * 2**k``: the wing's step under
#: :data:`STEP_FRACTION` (half the pipeline's Fig. 6 step ``DEFAULT_DT["full"]``, which is
#: shown converged on the wing alone; a structure the tool has not seen gets 1/40-1/80 of
#: its fastest period, and its answer is rerun at half the step).
DT_REF = DEFAULT_DT["full"] / 2

#: Largest ``|Re lambda| dt`` of any mode: RK4 multiplies a decaying mode by its
#: exponential within 4e-4 per step there, far inside its stability limit 2.78.
DECAY_STEP = 0.5

#: Reference rung of the initial amplitude ``R0_REF * 2**k``: the published ``r0`` of the wing.
R0_REF = 1e-3

#: Largest initial amplitude in the structure's amplitude scale ``1 / sqrt(alpha)``: the
#: wing's ``r0 sqrt(alpha) = 2.70e-3`` is in ``(R0_FRACTION / 2, R0_FRACTION]``.
R0_FRACTION = 3.5e-3


@dataclass(frozen=True)
class StepChoice:
    """The RK4 step of a full-order run and the time scale it resolves.

    Attributes
    ----------
    dt : float
        RK4 step in the structure's time.
    omega_fastest, omega_modes, omega_nes : float
        Fastest angular frequency (the larger of the two below), the structure's fastest
        mode over the searched range, the NES's tangent frequency at the amplitude bound.
    fraction : float
        ``dt`` as a fraction of the fastest period ``2 pi / omega_fastest`` (between
        ``STEP_FRACTION / 2`` and ``STEP_FRACTION``).
    rung : int
        ``k`` of ``dt = DT_REF * 2**k`` (0: the wing's step).
    """

    dt: float
    omega_fastest: float
    omega_modes: float
    omega_nes: float
    fraction: float
    rung: int

    def to_dict(self) -> dict[str, float | bool]:
        return asdict(self)


def mode_frequency(red: ModalReduction, n_grid: int = 101, fraction: float = STEP_FRACTION) -> float:
    """Fastest time scale of the modes of ``D(sigma)`` (eq:matA) on ``[sigma_Hopf, sigma_max]``.

    As an angular frequency: the largest ``max(|Im lambda|, |Re lambda| * 2 pi fraction /
    DECAY_STEP)`` -- each oscillation resolved by ``1 / fraction`` steps per period, each decay
    by ``|Re lambda| dt <= DECAY_STEP`` (a strongly damped mode needs stability and a decent
    decay, not 40 steps per e-folding).  ``sigma_max`` is where the searched rho peaks
    (:func:`reachable_rho_max`); where the critical pair stops oscillating just past the Hopf
    point, the file's range end is used.
    """
    p = red.primary
    try:
        s_max = reachable_rho_max(red)[1]
    except ParameterError:  # no search possible there; still bound the modes of the file
        s_max = max(p.sigma_range[1], red.sigma_hopf)
    weight = 2.0 * math.pi * fraction / DECAY_STEP
    worst = 0.0
    for s in np.linspace(red.sigma_hopf, s_max, n_grid):
        ev = np.linalg.eigvals(state_matrix(p, s))
        worst = max(worst, float(np.max(np.maximum(np.abs(ev.imag), weight * np.abs(ev.real)))))
    return worst


def nes_frequency(red: ModalReduction, mu: float, bound_factor: float, r0: float) -> float:
    """Tangent frequency ``sqrt(3 k_h) s_max`` of the NES at the amplitude bound.

    ``s_max``: the right branch of ``r = H(s)`` (eq:RealCMa) at the search's bound
    ``bound_factor * max(r^LF, r0)`` (:class:`~nes_repro.simulate.oracles.Oracle`);
    beyond it a run has stopped.
    """
    alpha = red.alpha
    bound = bound_factor * max(fold_points(mu, alpha)["r_LF"], r0)
    s_rf = right_fold(mu, alpha)
    hi = 2.0 * s_rf
    while critical_manifold(hi, mu, alpha) < bound:  # H grows like s^3 on the right branch
        hi *= 2.0
    s_max = refine_root(lambda s: float(critical_manifold(s, mu, alpha)) - bound, s_rf, hi)
    return math.sqrt(3.0 * red.nes.stiffness) * s_max


def ladder_step(dt_needed: float, dt_ref: float = DT_REF) -> tuple[float, int]:
    """Largest ``dt_ref * 2**k`` (``k`` integer) not above ``dt_needed``: ``(dt, k)``.

    ``dt_needed`` exactly on a rung gives that rung (``ldexp`` is exact in binary).
    """
    if not (math.isfinite(dt_needed) and dt_needed > 0):
        raise ParameterError(f"the RK4 step must be finite and > 0, got {dt_needed!r}")
    k = math.floor(math.log2(dt_needed / dt_ref))
    while math.ldexp(dt_ref, k) > dt_needed:  # log2 rounding at a rung
        k -= 1
    while math.ldexp(dt_ref, k + 1) <= dt_needed:
        k += 1
    return math.ldexp(dt_ref, k), k


def initial_amplitude(red: ModalReduction, fraction: float = R0_FRACTION) -> tuple[float, int]:
    """``(r0, k)``: the largest ``R0_REF * 2**k`` with ``r0 sqrt(alpha) <= fraction``."""
    return ladder_step(fraction / math.sqrt(red.alpha), R0_REF)


def full_order_step(
    red: ModalReduction,
    mu_values: Sequence[float],
    bound_factor: float = 5.0,
    r0: float = 1e-3,
    fraction: float = STEP_FRACTION,
) -> StepChoice:
    """RK4 step of full-order runs on ``red``'s structure at the NES dampings ``mu_values``.

    Parameters
    ----------
    red : ModalReduction
        The structure and its NES (``k_h``; the damping is set by ``mu_values``).
    mu_values : sequence of float
        Values of ``mu = eta_h / omega`` the runs use (the NES frequency grows with mu; the
        ends of a range and its middle are enough).
    bound_factor, r0 : float
        The search's amplitude bound and initial amplitude
        (:class:`~nes_repro.simulate.limit_search.LimitSettings`).
    fraction : float
        The largest step as a fraction of the fastest period.

    Returns
    -------
    StepChoice
    """
    w_modes = mode_frequency(red, fraction=fraction)
    w_nes = max(nes_frequency(red, float(m), bound_factor, r0) for m in mu_values)
    w = max(w_modes, w_nes)
    period = 2.0 * math.pi / w
    dt, k = ladder_step(fraction * period)
    return StepChoice(
        dt=dt, omega_fastest=w, omega_modes=w_modes, omega_nes=w_nes, fraction=dt / period, rung=k
    )
