"""Stand-ins shared by the tests: a simulated limit's record without its simulation."""

from __future__ import annotations

from typing import Any


def limit_point(
    mu: float,
    rho: float,
    *,
    rho_predicted: float | None = None,
    uncertainty: float | None = None,
    n_simulations: int = 0,
    wall_s: float = 0.0,
) -> dict[str, Any]:
    """A record of :func:`nes_repro.design.simulated.simulated_limit` for a limit ``rho`` at ``mu``.

    The bracket is ``[rho, 1.001 rho]``, the transition monotone, no sigma.
    """
    return {
        "mu": mu,
        "rho": rho,
        "rho_bracket": [rho, rho * 1.001],
        "sigma": None,
        "sigma_bracket": [None, None],
        "rho_predicted": rho_predicted,
        "non_monotone": False,
        "roundoff_sensitive": False,
        "band": [None, None],
        "uncertainty": uncertainty,
        "n_simulations": n_simulations,
        "wall_s": wall_s,
        "message": "",
        "settings": {},
    }
