"""The options of a design's full-order simulations: :class:`DesignOptions`.

A design simulates the full-order system (eq:systprotec4) to validate the theory's optimum
and to find the simulated optimum over mu (:mod:`nes_repro.design.simulated`).  Its options
are the limit search's own (overrides of
:class:`~nes_repro.simulate.limit_search.LimitSettings`) and the design's: the tolerance of
the verdict, the cost guard's ``force``, the progress bars and the budget of the simulated
optimum.  Each is checked where the options are made, so that a bad value is refused before
any work with a message naming it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

from nes_repro.design.sim_search import MU_TOLERANCE, N_LIMITS_MAX
from nes_repro.design.validate import VALIDATION_TOLERANCE
from nes_repro.model.errors import ParameterError
from nes_repro.simulate.limit_search import LimitSettings

__all__ = ["DESIGN_OPTION_NAMES", "DesignOptions"]

#: The options of :class:`DesignOptions` that are not fields of ``LimitSettings``.
DESIGN_OPTION_NAMES = ("tolerance", "force", "progress", "n_limits_max", "mu_tolerance")


@dataclass(frozen=True)
class DesignOptions:
    """Options of the full-order simulations of :func:`nes_repro.design.optimise.design`.

    Attributes
    ----------
    limit : mapping of str to value
        Overrides of :class:`~nes_repro.simulate.limit_search.LimitSettings` fields (``dt``,
        ``t_end``, ``r0``, ``rtol``, ...) for every limit search of the design; the others
        keep the class defaults.  A design sets ``dt`` and ``r0`` from the structure's
        time scales unless given (:func:`nes_repro.design.convergence.structure_step`).
    tolerance : float
        Relative deviation ``|rho_sim - rho_pred| / rho_pred`` below which a simulation
        confirms the predicted limit (:data:`~nes_repro.design.validate.VALIDATION_TOLERANCE`).
    force : bool
        Run even where the work estimate of :mod:`nes_repro.simulate.cost` exceeds its limit.
    progress : bool or None
        Progress bars on stderr; ``None``: only on a terminal.
    n_limits_max : int
        Largest number of limit searches of the simulated optimum over mu
        (:data:`~nes_repro.design.sim_search.N_LIMITS_MAX`).
    mu_tolerance : float
        Width of the final mu bracket of the simulated optimum
        (:data:`~nes_repro.design.sim_search.MU_TOLERANCE`).

    Raises
    ------
    ParameterError
        An unknown or invalid limit-search field, or an invalid option (named).
    """

    limit: Mapping[str, Any] = field(default_factory=dict)
    tolerance: float = VALIDATION_TOLERANCE
    force: bool = False
    progress: bool | None = None
    n_limits_max: int = N_LIMITS_MAX
    mu_tolerance: float = MU_TOLERANCE

    def __post_init__(self) -> None:
        # a copy: the caller's mapping may change after the options are made
        object.__setattr__(self, "limit", dict(self.limit))
        self.settings()  # refuses an unknown or invalid limit-search field by name
        tol = self.tolerance
        if isinstance(tol, bool) or not isinstance(tol, (int, float)) or not (math.isfinite(tol) and tol > 0):
            raise ParameterError(f"tolerance must be a finite number > 0, got {tol!r}")
        if not isinstance(self.force, bool):
            raise ParameterError(f"force must be True or False, got {self.force!r}")
        if self.progress not in (True, False, None):
            raise ParameterError(f"progress must be True, False or None, got {self.progress!r}")
        n = self.n_limits_max
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise ParameterError(f"n_limits_max must be an integer >= 1, got {n!r}")
        mt = self.mu_tolerance
        if isinstance(mt, bool) or not isinstance(mt, (int, float)) or not (math.isfinite(mt) and mt > 0):
            raise ParameterError(f"mu_tolerance must be a finite number > 0, got {mt!r}")
        object.__setattr__(self, "tolerance", float(tol))
        object.__setattr__(self, "mu_tolerance", float(mt))

    @classmethod
    def from_mapping(cls, options: Mapping[str, Any] | None) -> DesignOptions:
        """The options of a flat mapping: :data:`DESIGN_OPTION_NAMES` and ``LimitSettings`` fields.

        The form of a configuration file's search options (the design map's) and of
        :data:`~nes_repro.design.placement.MAP_OPTIONS`.
        """
        opts = dict(options or {})
        own = {k: opts.pop(k) for k in DESIGN_OPTION_NAMES if k in opts}
        return cls(limit=opts, **own)

    def to_mapping(self) -> dict[str, Any]:
        """The flat mapping :meth:`from_mapping` reads (the limit overrides, then the options)."""
        return {**self.limit, **{k: getattr(self, k) for k in DESIGN_OPTION_NAMES}}

    def settings(self) -> LimitSettings:
        """The :class:`~nes_repro.simulate.limit_search.LimitSettings` of every limit search."""
        unknown = sorted(set(self.limit) - set(LimitSettings.__dataclass_fields__))
        if unknown:
            raise ParameterError(
                f"unknown design option(s) {', '.join(unknown)}: neither a limit-search setting "
                f"(LimitSettings) nor one of {', '.join(DESIGN_OPTION_NAMES)}"
            )
        return LimitSettings(**self.limit)

    def with_limit(self, **overrides: Any) -> DesignOptions:
        """These options with the limit-search fields ``overrides`` set."""
        return replace(self, limit={**self.limit, **overrides})

    def with_options(self, **changes: Any) -> DesignOptions:
        """These options with some of :data:`DESIGN_OPTION_NAMES` changed."""
        return replace(self, **changes)
