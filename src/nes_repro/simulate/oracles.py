"""Harmful/harmless oracles of the mitigation-limit search: rho values -> harmful flags.

One batch of rho values is one call of the compiled engine
(:func:`nes_repro.simulate.integrate.escape`: four full-order runs at a time in lockstep
lanes); harmful = early stop on the amplitude bound (``status == BLOWUP``). The protocol
(horizon, bound, step, initial condition) is that of
:class:`nes_repro.simulate.limit_search.LimitSettings`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from nes_repro.model.errors import IntegrationError, ParameterError
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.simulate.full_order import FullOrderSystem
from nes_repro.simulate.integrate import escape
from nes_repro.simulate.rk4 import BLOWUP, NONFINITE
from nes_repro.simulate.slow_flow import SlowFlowSystem, rk4_step_limit
from nes_repro.theory.reduction import ModalReduction
from nes_repro.theory.zeroth_order import check_mu, fold_points

__all__ = ["FullOrderOracle", "Oracle", "SlowFlowOracle"]


class Oracle:
    """Common state of the harmful/harmless oracles: the base class of every oracle.

    A mitigation-limit search takes any ``Oracle`` (the engine's :class:`SlowFlowOracle`,
    :class:`FullOrderOracle`, or the benchmark's scipy oracle): ``oracle(rhos)`` gives one
    harmful flag per rho, judged by crossing the amplitude bound ``bound_factor * max(r^LF, r0)``.

    ``settings`` is a :class:`nes_repro.simulate.limit_search.LimitSettings` (not imported
    here: limit_search imports this module).
    """

    system = "?"

    def __init__(self, red: ModalReduction, settings) -> None:
        check_mu(red.mu)
        self.red = red
        self.settings = settings
        self.r_LF = fold_points(red.mu, red.alpha)["r_LF"]
        self.bound = settings.bound_factor * max(self.r_LF, settings.r0)
        self.n_simulations = 0
        self.n_nonfinite = 0

    def theta(self, rho: float) -> float:
        """Physical parameter at ``rho``."""
        return self.red.sigma(rho)

    def _harmful(self, systems, y0, rhos: Sequence[float], what: str) -> np.ndarray:
        """Integrate one batch to the horizon; harmful = crossed the amplitude bound."""
        st = self.settings
        # in increasing rho, so that lanes of four hold alike runs (the harmless ones run to
        # the horizon together, the harmful ones stop early together); runs are independent
        order = np.argsort(np.asarray(rhos, dtype=float), kind="stable")
        y0 = np.broadcast_to(np.asarray(y0, dtype=float), (len(systems), systems[0].n_state))[order]
        in_order, _ = escape([systems[i] for i in order], y0, t_end=st.t_end, dt=st.dt, bound=self.bound)
        status = np.empty_like(in_order)
        status[order] = in_order
        self.n_simulations += len(systems)
        self.n_nonfinite += int(np.sum(status == NONFINITE))
        if np.any(status == NONFINITE):
            raise IntegrationError(
                f"{what} became non-finite below the amplitude bound for rho={list(rhos)} "
                f"(RK4 step {st.dt:g}): reduce dt"
            )
        return status == BLOWUP


class SlowFlowOracle(Oracle):
    """Harmful flags of the slow flow (batch engine).

    The slow flow uses the coefficients ``a, b`` of the reduction and the settings'
    ``variant``; the horizon is ``t_end`` slow-time units.
    """

    system = "slow"

    def __init__(self, red: ModalReduction, settings) -> None:
        super().__init__(red, settings)
        # the fast variable phi2 sets the admissible step, not eps (docs/engine.md)
        self.dt_max = rk4_step_limit(red.mu, red.alpha, self.bound)
        if settings.dt > self.dt_max:
            raise ParameterError(
                f"slow-flow dt={settings.dt:g} exceeds the RK4 stability limit "
                f"{self.dt_max:.3g} (fast time T) of the NES variable at mu={red.mu:.4g}"
            )

    def __call__(self, rhos: Sequence[float]) -> np.ndarray:
        st = self.settings
        systems = [SlowFlowSystem.from_reduction(self.red, float(r), st.variant) for r in rhos]
        return self._harmful(systems, systems[0].initial_state(st.r0, st.s0), rhos, "slow flow")


class FullOrderOracle(Oracle):
    """Harmful flags of the full-order linear-primary system (batch engine).

    Each rho is mapped to the physical parameter by ``red.sigma``; the primary's cubic
    terms are not included (harmful = unbounded growth).
    """

    system = "full"

    def __init__(self, primary: PrimaryStructure, nes: NES, red: ModalReduction, settings) -> None:
        super().__init__(red, settings)
        self.primary = primary
        self.nes = nes

    def systems(self, rhos: Sequence[float]) -> list[FullOrderSystem]:
        return [
            FullOrderSystem.from_model(
                self.primary, self.nes, self.theta(float(r)), self.red, with_nes=True, nonlinear=False
            )
            for r in rhos
        ]

    def __call__(self, rhos: Sequence[float]) -> np.ndarray:
        systems = self.systems(rhos)
        y0 = np.array([s.initial_state(self.settings.r0) for s in systems])
        return self._harmful(systems, y0, rhos, "full-order system")
