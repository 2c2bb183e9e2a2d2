"""The result of a design, typed: its parts and the :class:`Design` built from them.

Each stage of :func:`nes_repro.design.optimise.design` returns its part, and later stages
take earlier parts as inputs; the :class:`Design` is built once, at the end, from

* :class:`TheoryPart` -- the reduction's coefficients, the zeroth-order (eq:laidNES) and
  eps-corrected (eq:defNewrhoml) limits, their optima over ``mu`` and their curves
  (:mod:`nes_repro.design.theory_path`);
* :class:`SimulatedPart` -- where the optimum comes from (``mu_design``), and the full-order
  simulations: validation, simulated optimum, step, convergence
  (:mod:`nes_repro.design.simulated`);
* :class:`NESValues` -- the physical NES at ``mu_design``;
* :class:`Answer` -- the limit reported as *the* answer (:mod:`nes_repro.design.answer`).

:meth:`Design.to_json` is the JSON-ready dict the command line writes (docs/design.md
documents its keys, :data:`DESIGN_KEYS`); the nested records (``at_optimum``, ``curve``,
``validation``, ``simulated_optimum``, ``step``, ``convergence``) are JSON-ready dicts.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, fields
from typing import Any

__all__ = [
    "ANSWER_KEYS",
    "Answer",
    "DESIGN_KEYS",
    "Design",
    "NESValues",
    "Origin",
    "SIM_KEYS",
    "SimulatedPart",
    "TheoryPart",
    "VALIDATION_KEYS",
    "design_view",
]


def _json(part: Any, names: tuple[str, ...] | None = None) -> dict[str, Any]:
    """The fields of a frozen part, in their order (or in the order of ``names``)."""
    return {k: getattr(part, k) for k in (names or [f.name for f in fields(part)])}


@dataclass(frozen=True)
class TheoryPart:
    """The theory's design: Hopf point, slow-flow coefficients, limits and optima over ``mu``.

    Limits are in units of ``rho`` (eq:rhodef) and, as ``sigma*``, of the structure's
    parameter (eq:rhodef inverted along the eigenvalue curve); a value that does not exist
    for the structure is ``None`` (``Design.reasons`` says why).

    Attributes
    ----------
    system, parameter_name : str
        The structure's name and the name of its parameter ``sigma``.
    parameter_range : list of float
        The parameter range of the structure file.
    n_dof : int
        Degrees of freedom of the primary structure.
    eps, m_h, xi_h : float
        Mass ratio ``eps``, rescaled NES mass ``m_h`` and cubic stiffness ``k_h``.
    alpha : float
        ``alpha = k_h / omega^2`` of the reduction.
    coupling : {"lagrangian", "non-lagrangian"}
        Whether ``B~ = A^T``.
    sigma_hopf, omega, growth_slope : float
        Hopf point ``sigma_Hopf``, frequency ``omega`` and ``d Re lambda_1 / d sigma`` there.
    a_re, a_im, b_re, b_im : float
        The slow-flow coefficients ``a`` and ``b`` (eq:systprotec4 reduced).
    mu_range : list of float
        The search interval of ``mu = eta_h / omega``.
    mu_star : float or None
        ``mu*`` where ``rho^U_0 = rho^S`` (eq:laidNES).
    mu0_opt, mu0_opt_closed_form : float or None
        ``mu^opt_0``, numeric and by eq:muopt0.
    rho0_U_max, sigma0_limit : float or None
        The best zeroth-order limit and its parameter value.
    mu_eps_opt, mu_eps_opt_asym : float or None
        ``mu^opt_eps``, numeric (interior only) and by eq:muoptEpsAs.
    optimum : {"interior", "boundary", "zeroth_order"}
        Kind of the theory's optimum.
    mu_theory : float
        The theory's design point (``mu^opt_eps``, else the boundary-adjacent or zeroth-order mu).
    rho_eps_U_max, sigma_limit, sigma_margin, sigma_margin_percent : float or None
        The eps-corrected limit ``rho^U_eps`` at ``mu_theory``, its parameter value and its
        margin over ``sigma_Hopf`` (absolute and in percent).
    at_optimum : dict
        The :func:`~nes_repro.theory.predict.predict` quantities at ``mu_theory``
        (JSON-ready, with the mechanism flag ``paper_mechanism``).
    curve : dict
        The limits over the ``mu`` grid (JSON-ready lists).
    """

    system: str
    parameter_name: str
    parameter_range: list[float]
    n_dof: int
    eps: float
    m_h: float
    xi_h: float
    alpha: float
    coupling: str
    sigma_hopf: float
    omega: float
    growth_slope: float
    a_re: float
    a_im: float
    b_re: float
    b_im: float
    mu_range: list[float]
    mu_star: float | None
    mu0_opt: float | None
    mu0_opt_closed_form: float | None
    rho0_U_max: float | None
    sigma0_limit: float | None
    mu_eps_opt: float | None
    mu_eps_opt_asym: float | None
    optimum: str
    mu_theory: float
    rho_eps_U_max: float | None
    sigma_limit: float | None
    sigma_margin: float | None
    sigma_margin_percent: float | None
    at_optimum: dict[str, Any]
    curve: dict[str, Any]

    def to_json(self) -> dict[str, Any]:
        """The fields, in order (JSON-ready)."""
        return _json(self)


#: Keys a simulated limit adds to a design result (:class:`SimulatedPart`).
VALIDATION_KEYS = (
    "rho_limit_sim",
    "sigma_limit_sim",
    "rho_limit_sim_bracket",
    "sigma_limit_sim_bracket",
    "validation",
)

#: Keys of :class:`SimulatedPart` always present in a design result.
SIM_KEYS = ("design_source", "simulated_optimum", "theory_validation", "step", "convergence")


@dataclass(frozen=True)
class SimulatedPart:
    """Where a design's optimum comes from, and its full-order simulations.

    Attributes
    ----------
    mu_design : float
        The recommended ``mu = eta_h / omega``: the theory's ``mu_theory``, or the
        simulated optimum.
    design_source : {"theory", "simulation"}
        Where ``mu_design`` comes from.
    validated : bool
        Whether a full-order limit at ``mu_design`` was simulated (and found).
    simulated_optimum : dict or None
        Summary of the maximisation of the simulated limit over ``mu``
        (:func:`~nes_repro.design.sim_search.simulated_optimum`).
    theory_validation : dict or None
        The validation at the theory's optimum that refuted the theory.
    step : dict or None
        The RK4 step of the full-order runs and its source.
    convergence : dict or None
        The rerun of the reported simulated limit at half the step
        (:func:`~nes_repro.design.convergence.converge`).
    rho_limit_sim, sigma_limit_sim : float or None
        The simulated limit at ``mu_design`` (``None`` where it did not converge).
    rho_limit_sim_bracket, sigma_limit_sim_bracket : list or None
        Its last-harmless / first-harmful bracket.
    validation : dict or None
        The simulated limit against the predicted one
        (:func:`~nes_repro.design.validate.validation_record`); ``None`` where nothing was
        simulated, and then the :data:`VALIDATION_KEYS` are not in the JSON.
    """

    mu_design: float
    design_source: str = "theory"
    validated: bool = False
    simulated_optimum: dict[str, Any] | None = None
    theory_validation: dict[str, Any] | None = None
    step: dict[str, Any] | None = None
    convergence: dict[str, Any] | None = None
    rho_limit_sim: float | None = None
    sigma_limit_sim: float | None = None
    rho_limit_sim_bracket: list[float | None] | None = None
    sigma_limit_sim_bracket: list[float | None] | None = None
    validation: dict[str, Any] | None = None

    def sim_json(self) -> dict[str, Any]:
        """:data:`VALIDATION_KEYS` where a limit was simulated, else an empty dict."""
        return {} if self.validation is None else _json(self, VALIDATION_KEYS)


@dataclass(frozen=True)
class NESValues:
    """The physical NES at ``mu_design``.

    Attributes
    ----------
    zeta_h : float
        Rescaled NES damping ``eta_h = mu omega``.
    c_h_tilde : float
        Physical damping ``c~_h = eps m_h mu omega``.
    m_h_tilde : float
        Physical mass ``m~_h = eps m_h``.
    k_h_tilde : float
        Physical cubic stiffness ``k~_h = m_h xi_h``.
    """

    zeta_h: float
    c_h_tilde: float
    m_h_tilde: float
    k_h_tilde: float

    @classmethod
    def at(cls, mu: float, omega: float, eps: float, m_h: float, xi_h: float) -> NESValues:
        """The values at ``mu`` for a structure of frequency ``omega`` and the NES ``eps, m_h, xi_h``."""
        return cls(mu * omega, eps * m_h * mu * omega, eps * m_h, m_h * xi_h)


@dataclass(frozen=True)
class Answer:
    """The mitigation limit a design reports as *the* answer (:func:`~nes_repro.design.answer.limit_answer`).

    Attributes
    ----------
    paper_mechanism : bool or None
        The mechanism flag at the theory's optimum (necessary conditions).
    paper_mechanism_reason : str or None
        Why it fails.
    theory_holds : bool or None
        The flag, and no simulation refuted the theory.
    limit_source : str or None
        Where ``rho_limit_answer`` comes from: ``"eq:defNewrhoml"``, ``"eq:laidNES"``,
        ``"simulated full order"``, ``"simulated full order, maximum over mu"`` or ``None``.
    rho_limit_answer, rho_limit_answer_uncertainty : float or None
        The answer in rho units at ``mu_design`` and its uncertainty (simulated answers).
    sigma_limit_answer, sigma_margin_answer, sigma_margin_percent_answer : float or None
        The answer as a parameter value, its margin over ``sigma_Hopf`` (and in percent).
    sigma_limit_answer_note : str or None
        Set where ``sigma_limit_answer`` lies beyond the file's parameter range.
    """

    paper_mechanism: bool | None
    paper_mechanism_reason: str | None
    theory_holds: bool | None
    limit_source: str | None
    rho_limit_answer: float | None
    rho_limit_answer_uncertainty: float | None
    sigma_limit_answer: float | None
    sigma_margin_answer: float | None
    sigma_margin_percent_answer: float | None
    sigma_limit_answer_note: str | None

    def to_json(self) -> dict[str, Any]:
        """The fields, in order (:data:`ANSWER_KEYS`)."""
        return _json(self)


#: Keys of :class:`Answer`.
ANSWER_KEYS = tuple(f.name for f in fields(Answer))


@dataclass(frozen=True)
class Origin:
    """The structure file a design was made for.

    Attributes
    ----------
    source : str or None
        The file's path.
    placement : dict
        The values of the file's placement parameters.
    """

    source: str | None
    placement: dict[str, Any]


#: Keys always present in :meth:`Design.to_json` (values may be ``None``).
DESIGN_KEYS = (
    "system",
    "parameter_name",
    "parameter_range",
    "n_dof",
    "eps",
    "m_h",
    "xi_h",
    "alpha",
    "coupling",
    "sigma_hopf",
    "omega",
    "growth_slope",
    "a_re",
    "a_im",
    "b_re",
    "b_im",
    "mu_range",
    "mu_star",
    "mu0_opt",
    "mu0_opt_closed_form",
    "rho0_U_max",
    "sigma0_limit",
    "mu_eps_opt",
    "mu_eps_opt_asym",
    "optimum",
    "mu_theory",
    "design_source",
    "mu_design",
    "rho_eps_U_max",
    "sigma_limit",
    "sigma_margin",
    "sigma_margin_percent",
    "zeta_h",
    "c_h_tilde",
    "m_h_tilde",
    "k_h_tilde",
    "at_optimum",
    "curve",
    "simulated_optimum",
    "step",
    "convergence",
    "validated",
    "theory_validation",
    "warnings",
    *ANSWER_KEYS,
)


@dataclass(frozen=True)
class Design:
    """The optimal NES of a structure and its predicted or simulated limit.

    Built once by :func:`nes_repro.design.optimise.design` from its parts; a part's field
    reads as an attribute of the design (``d.mu_design``, ``d.rho_limit_answer``,
    ``d.sigma_limit``).  :meth:`to_json` is the result the command line writes.

    Attributes
    ----------
    theory : TheoryPart
    simulated : SimulatedPart
    nes : NESValues
    answer : Answer
    warnings : tuple of str
        Every warning of the design, in order.
    reasons : dict of str to str
        The reason of every null top-level value of :meth:`to_json`.
    origin : Origin or None
        The structure file (:func:`~nes_repro.design.optimise.design_structure`).
    """

    theory: TheoryPart
    simulated: SimulatedPart
    nes: NESValues
    answer: Answer
    warnings: tuple[str, ...]
    reasons: dict[str, str]
    origin: Origin | None = None

    def __getattr__(self, name: str) -> Any:
        # a part's field as the design's own attribute (called only for names it has not)
        if name.startswith("__"):
            raise AttributeError(name)
        for part in ("theory", "simulated", "nes", "answer", "origin"):
            obj = self.__dict__.get(part)
            if obj is not None and name in obj.__dataclass_fields__:
                return getattr(obj, name)
        raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")

    def __dir__(self) -> list[str]:
        parts = (self.theory, self.simulated, self.nes, self.answer, self.origin)
        names = {n for p in parts if p is not None for n in p.__dataclass_fields__}
        return sorted(set(super().__dir__()) | names)

    def to_json(self) -> dict[str, Any]:
        """The JSON-ready dict of the design (keys :data:`DESIGN_KEYS`, :data:`VALIDATION_KEYS`
        where simulated, ``reasons``, and ``source``, ``placement`` for a structure file).

        A new dict each call, nested records copied: changing it leaves the design as it is.
        """
        out = design_view(self.theory, self.simulated, self.warnings, self.nes, self.answer)
        out["reasons"] = dict(self.reasons)
        if self.origin is not None:
            out.update(source=self.origin.source, placement=dict(self.origin.placement))
        return copy.deepcopy(out)


def design_view(
    theory: TheoryPart,
    simulated: SimulatedPart,
    warnings: tuple[str, ...] | list[str],
    nes: NESValues | None = None,
    answer: Answer | None = None,
) -> dict[str, Any]:
    """The JSON-ready view of a design's parts, in the order of the command line's JSON.

    The view of the parts built so far is what the later stages read (the answer, the
    reasons of the null values).
    """
    th = theory.to_json()
    head = {}
    for k, v in th.items():
        if k in ("at_optimum", "curve"):
            continue
        head[k] = v
        if k == "mu_theory":
            head["mu_design"] = simulated.mu_design
    out = {
        **head,
        "at_optimum": th["at_optimum"],
        "curve": th["curve"],
        "validated": simulated.validated,
        "warnings": list(warnings),
        **{k: getattr(simulated, k) for k in SIM_KEYS},
        **simulated.sim_json(),
    }
    if nes is not None:
        out.update(_json(nes))
    if answer is not None:
        out.update(answer.to_json())
    return out
