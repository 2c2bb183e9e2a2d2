"""The scipy baseline of the engine benchmark: the same harmful/harmless oracle with ``solve_ivp``.

Not part of the library: :mod:`benchmarks.bench_sweep` measures the engine against it, and
``tests/test_limits.py`` checks that both give the same verdicts.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from nes_repro.model.errors import ParameterError
from nes_repro.simulate.full_order import FullOrderSystem
from nes_repro.simulate.limit_search import FullOrderOracle

__all__ = [
    "ScipyFullOrderOracle",
    "numpy_full_order_rhs",
]


def numpy_full_order_rhs(sys_: FullOrderSystem) -> Callable[[float, np.ndarray], np.ndarray]:
    """Plain numpy right-hand side of a linear-primary :class:`FullOrderSystem`.

    The straightforward implementation a user would write for ``solve_ivp``
    (matrix-vector products on the model matrices; eq:systprotec4), independent of the
    compiled kernel.
    """
    if sys_.nonlinear or not sys_.with_nes:
        raise ParameterError("numpy_full_order_rhs covers the linear primary with its NES")
    n = sys_.n_dof
    C, K, B, A = sys_.C, sys_.K, sys_.B, sys_.A
    eps, eta, k = sys_.eps, sys_.eta, sys_.k

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        x, xd, h, hd = y[:n], y[n : 2 * n], y[2 * n], y[2 * n + 1]
        w = h - A @ x
        wd = hd - A @ xd
        hdd = -eta * wd - k * w**3
        xdd = -C @ xd - K @ x - eps * B * hdd
        return np.concatenate((xd, xdd, (hd, hdd)))

    return rhs


class ScipyFullOrderOracle(FullOrderOracle):
    """Reference oracle: a plain loop of scipy ``solve_ivp`` runs (benchmark only).

    Same systems, initial conditions, horizon and bound as :class:`FullOrderOracle`;
    ``method`` (default RK45) with ``rtol`` and ``atol``, and a terminal event on
    ``|r| = bound``.  ``rhs="numpy"`` (default) integrates
    :func:`numpy_full_order_rhs`; ``rhs="compiled"`` the compiled vector field of the
    engine (isolates the integrator from the cost of the right-hand side).
    """

    system = "scipy"

    def __init__(
        self,
        primary,
        nes,
        red,
        settings,
        method: str = "RK45",
        rtol: float = 1e-8,
        atol: float = 1e-10,
        rhs: str = "numpy",
    ) -> None:
        super().__init__(primary, nes, red, settings)
        if rhs not in ("numpy", "compiled"):
            raise ParameterError(f"rhs must be 'numpy' or 'compiled', got {rhs!r}")
        self.method, self.rtol, self.atol, self.rhs = method, rtol, atol, rhs

    def __call__(self, rhos: Sequence[float]) -> np.ndarray:
        from scipy.integrate import solve_ivp

        st = self.settings
        out = []
        for sys_ in self.systems(rhos):
            P = sys_.projections()
            bound = self.bound
            fun = numpy_full_order_rhs(sys_) if self.rhs == "numpy" else sys_.rhs

            def event(t, y, P=P, bound=bound):
                z = P[:2] @ y
                return math.hypot(z[0], z[1]) - bound

            event.terminal = True
            event.direction = 1
            t_end = st.t_end / sys_.slow_time_factor
            sol = solve_ivp(
                fun,
                (0.0, t_end),
                sys_.initial_state(st.r0),
                method=self.method,
                rtol=self.rtol,
                atol=self.atol,
                events=event,
            )
            self.n_simulations += 1
            if sol.status < 0:
                raise ParameterError(f"solve_ivp failed: {sol.message}")
            out.append(sol.status == 1)
        return np.array(out, dtype=bool)
