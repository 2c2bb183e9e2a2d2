"""Which mitigation limit a design reports as *the* answer: the theory's, or the simulated one.

The paper's limit (eq:laidNES, eq:defNewrhoml) rests on a mechanism -- s^e_2 a threshold on
the right branch, an Airy-type passage of the left fold, separated time scales -- that
:func:`nes_repro.theory.mechanism.check_reduction` tests for each structure
(docs/mechanism.md).  Where it holds, the answer is the predicted limit; where it does not,
the answer is the simulated full-order limit if ``--validate`` ran, and none otherwise (with
the reason and the command that gives it).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from nes_repro.design.result import ANSWER_KEYS, Answer

__all__ = ["ANSWER_KEYS", "limit_answer"]


def _theory(out: Mapping[str, Any]) -> tuple[str, Any, Any, Any]:
    eps_law = out.get("rho_eps_U_max") is not None
    if eps_law:
        return "eq:defNewrhoml", out.get("rho_eps_U_max"), out.get("sigma_limit"), None
    return "eq:laidNES", out.get("rho0_U_max"), out.get("sigma0_limit"), None


def _range_note(out: Mapping[str, Any], sigma: float | None) -> str | None:
    """The note of a parameter limit beyond the file's ``parameter_range``, else ``None``."""
    rng = out.get("parameter_range")
    if sigma is None or not rng or rng[0] <= sigma <= rng[1]:
        return None
    return (
        f"beyond parameter.range [{rng[0]:g}, {rng[1]:g}]: extrapolated along the eigenvalue curve of "
        "the file's matrices"
    )


def _with_step_error(unc: float | None, conv: dict[str, Any] | None) -> float | None:
    """A simulated limit's uncertainty, at least the move of its rerun at half the step."""
    if not conv or conv.get("delta") is None:
        return unc
    return max(abs(float(conv["delta"])), unc or 0.0)


def limit_answer(out: Mapping[str, Any]) -> Answer:
    """The limit to report for a design (after any simulation).

    Parameters
    ----------
    out : mapping
        The JSON view of a design's theory and simulated parts
        (:func:`~nes_repro.design.result.design_view`): ``at_optimum`` (the
        :func:`~nes_repro.theory.predict.predict` output at the theory's optimum), the
        predicted ``rho_eps_U_max`` / ``rho0_U_max`` and ``sigma_limit``, ``design_source``
        and, when simulated, ``rho_limit_sim`` / ``sigma_limit_sim`` and ``validation``.

    Returns
    -------
    Answer
        Its fields are :data:`ANSWER_KEYS`.  ``limit_source`` names where ``rho_limit_answer`` (at
        ``mu_design``) and every value derived from it come from:
        ``"simulated full order, maximum over mu"`` (the optimum was simulated),
        ``"eq:defNewrhoml"`` / ``"eq:laidNES"`` (the mechanism holds or
        was not assessed), ``"simulated full order"`` (it does not hold, the theory's
        optimum was simulated) or ``None`` (it does not hold and nothing was simulated).
        The margin ``sigma_limit_answer - sigma_hopf`` is the answer's own; a
        ``sigma_limit_answer`` beyond the file's ``parameter_range`` keeps its value and
        ``sigma_limit_answer_note`` says so (``None`` inside the range).  The
        uncertainty of a simulated answer is its band's width and at least the move of
        its rerun at half the step (``convergence.delta``).
        ``theory_holds`` is the mechanism flag ``paper_mechanism`` (necessary conditions,
        assessed without simulation) and, where the theory's optimum was simulated, the
        simulation's confirmation within the validation tolerance: a refuted theory
        (``theory_validation`` set) does not hold whatever the flag says.
    """
    at = out.get("at_optimum") or {}
    applies = at.get("paper_mechanism")
    reason = at.get("paper_mechanism_reason") or (out.get("reasons") or {}).get("paper_mechanism")
    sim = out.get("rho_limit_sim")
    unc = None
    if out.get("design_source") == "simulation" and sim is not None:
        src, rho, sigma = "simulated full order, maximum over mu", sim, out.get("sigma_limit_sim")
        unc = (out.get("simulated_optimum") or {}).get("rho_uncertainty")
    elif applies is not False:
        src, rho, sigma, unc = _theory(out)
    elif out.get("validated") and sim is not None:
        src, rho, sigma = "simulated full order", sim, out.get("sigma_limit_sim")
        br = out.get("rho_limit_sim_bracket") or [None, None]
        unc = None if None in br else br[1] - br[0]
    else:
        src, rho, sigma = None, None, None
    unc = _with_step_error(unc, out.get("convergence") if src and src.startswith("simulated") else None)
    h = out.get("sigma_hopf")
    margin = None if sigma is None or h is None else sigma - h
    holds = None if applies is None else bool(applies) and out.get("theory_validation") is None
    return Answer(
        paper_mechanism=applies,
        paper_mechanism_reason=reason,
        theory_holds=holds,
        limit_source=src,
        rho_limit_answer=rho,
        rho_limit_answer_uncertainty=unc,
        sigma_limit_answer=sigma,
        sigma_margin_answer=margin,
        sigma_margin_percent_answer=None if margin is None or not h else 100.0 * margin / abs(h),
        sigma_limit_answer_note=_range_note(out, sigma),
    )
