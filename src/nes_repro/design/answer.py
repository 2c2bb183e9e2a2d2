"""Which mitigation limit a design reports as *the* answer: the theory's, or the simulated one.

The paper's limit (eq:laidNES, eq:defNewrhoml) rests on a mechanism -- s^e_2 a threshold on
the right branch, an Airy-type passage of the left fold, separated time scales -- that
:func:`nes_repro.theory.mechanism.check_reduction` tests for each structure
(docs/mechanism.md).  Where it holds, the answer is the predicted limit; where it does not,
the answer is the simulated full-order limit if ``--validate`` ran, and none otherwise (with
the reason and the command that gives it).
"""

from __future__ import annotations

from typing import Any

#: keys :func:`limit_answer` adds to a design result
ANSWER_KEYS = (
    "paper_mechanism",
    "paper_mechanism_reason",
    "limit_source",
    "rho_limit_answer",
    "sigma_limit_answer",
)


def limit_answer(out: dict[str, Any]) -> dict[str, Any]:
    """The limit to report for a design result ``out`` (after validation, if any).

    Parameters
    ----------
    out : dict
        A :func:`nes_repro.design.optimise.design` result: ``at_optimum`` (the
        :func:`~nes_repro.theory.predict.predict` output at the design point), the predicted
        ``rho_eps_U_max`` / ``rho0_U_max`` and ``sigma_limit``, and when validated
        ``rho_limit_sim`` / ``sigma_limit_sim``.

    Returns
    -------
    dict
        :data:`ANSWER_KEYS`.  ``limit_source`` is ``"eq:defNewrhoml"`` or ``"eq:laidNES"``
        (theory, the mechanism holds or was not assessed), ``"simulated full order"`` (the
        mechanism does not hold and the full-order search ran), or ``None`` (it does not
        hold and nothing was simulated: ``rho_limit_answer`` is then null).
    """
    at = out.get("at_optimum") or {}
    applies = at.get("paper_mechanism")
    reason = at.get("paper_mechanism_reason") or (out.get("reasons") or {}).get("paper_mechanism")
    eps_law = out.get("rho_eps_U_max") is not None
    theory_src = "eq:defNewrhoml" if eps_law else "eq:laidNES"
    rho_theory = out.get("rho_eps_U_max") if eps_law else out.get("rho0_U_max")
    sigma_theory = out.get("sigma_limit") if eps_law else out.get("sigma0_limit")
    if applies is not False:
        src, rho, sigma = theory_src, rho_theory, sigma_theory
    elif out.get("validated") and out.get("rho_limit_sim") is not None:
        src, rho, sigma = "simulated full order", out["rho_limit_sim"], out.get("sigma_limit_sim")
    else:
        src, rho, sigma = None, None, None
    return {
        "paper_mechanism": applies,
        "paper_mechanism_reason": reason,
        "limit_source": src,
        "rho_limit_answer": rho,
        "sigma_limit_answer": sigma,
    }
