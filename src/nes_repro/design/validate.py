"""Full-order validation of a design: the simulated mitigation limit next to the predicted one.

The verdict (:func:`verdict`), the ``validation`` record (:func:`validation_record`) and the
fields (:func:`sim_keys`) of a validated design, its mu points (:func:`auto_validation_mu`), and two
conversions of a design result's values: :func:`json_float` (JSON-safe) and
:func:`limit_sigma` (a limit in rho units to the structure's parameter).  The searches
themselves are :mod:`nes_repro.design.simulated`'s.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from nes_repro.design.result import VALIDATION_KEYS
from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import PrimaryStructure
from nes_repro.theory.reduction import ModalReduction

__all__ = [
    "auto_validation_mu",
    "beyond_range_note",
    "json_float",
    "limit_sigma",
    "sim_keys",
    "validation_record",
    "verdict",
    "VALIDATION_KEYS",
    "VALIDATION_TOLERANCE",
]

# --------------------------------------------------------------------------------------
# Full-order validation
# --------------------------------------------------------------------------------------


#: Relative deviation ``|rho_sim - rho_pred| / rho_pred`` below which the simulation
#: confirms the predicted limit.
VALIDATION_TOLERANCE = 0.05


def json_float(x: Any) -> float | None:
    """A value of a design result as JSON holds it: a float, ``None`` for nan, inf or ``None``.

    Parameters
    ----------
    x : float-like or None

    Returns
    -------
    float or None
    """
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def limit_sigma(red: ModalReduction, rho: float | None, warnings: list[str]) -> float | None:
    """The parameter at ``rho`` (eq:rhodef inverted along the eigenvalue curve), else ``None``.

    A limit beyond the file's range keeps its value (the file's matrices extrapolated along
    the eigenvalue curve) and adds, once, a plain warning saying so
    (:func:`beyond_range_note`); ``None`` only where the curve does not reach ``rho``.

    Parameters
    ----------
    red : ModalReduction
        The reduction whose eigenvalue curve is inverted (``red.sigma``).
    rho : float or None
        A mitigation limit in rho units; ``None`` or non-finite gives ``None``.
    warnings : list of str
        The result's warnings, appended to (each message once).

    Returns
    -------
    float or None
        The value of the structure's parameter (``red.primary.parameter_name``) at ``rho``.
    """
    if rho is None or not math.isfinite(rho):
        return None
    p = red.primary.parameter_name
    try:
        s = red.sigma(rho)
    except ParameterError:
        msg = (
            f"{p}: a limit lies where the critical eigenvalue's growth rate never reaches it "
            "(no parameter value on the eigenvalue curve); it is given in rho only"
        )
        if msg not in warnings:
            warnings.append(msg)
        return None
    note = beyond_range_note(red.primary, s)
    if note:
        msg = (
            f"{p}: some limits lie beyond the parameter range of the structure file; they are "
            f"reported with their value ({note}); widen parameter.range if the model holds there"
        )
        if msg not in warnings:
            warnings.append(msg)
    return s


def beyond_range_note(primary: PrimaryStructure, sigma: float | None) -> str | None:
    """``"beyond parameter.range [lo, hi]: ..."`` for a ``sigma`` outside the file's range, else ``None``."""
    if sigma is None:
        return None
    lo, hi = primary.sigma_range
    if lo <= sigma <= hi:
        return None
    return (
        f"beyond parameter.range [{lo:g}, {hi:g}]: extrapolated along the eigenvalue curve of the "
        "file's matrices"
    )


def auto_validation_mu(lo: float, hi: float, mu_design: float, n: int = 4) -> list[float]:
    """``n`` values of mu spread over ``[lo, hi]`` for the simulated points of the plot.

    Interior points of ``linspace(lo, hi, n + 2)``, dropping any within ``(hi - lo)/20``
    of ``mu_design`` (which is always simulated).
    """
    pts = np.linspace(lo, hi, n + 2)[1:-1]
    return [float(m) for m in pts if abs(m - mu_design) > (hi - lo) / 20.0]


def verdict(rho_p: float | None, rho_s: float | None, tol: float) -> tuple[str, float | None]:
    """Verdict of a simulated limit against a predicted one, and the relative deviation."""
    if rho_s is None:
        return "inconclusive", None
    if rho_p is None:
        return "no prediction to compare", None
    dev = (rho_s - rho_p) / rho_p
    side = (
        "conservative: the NES does better than predicted"
        if dev >= 0
        else "non-conservative: the NES does worse than predicted"
    )
    if abs(dev) <= tol:
        return f"confirmed (|deviation| = {abs(dev):.1%} <= {tol:.0%})", dev
    return f"refuted (deviation {dev:+.1%}, {side})", dev


def _notes(out: Mapping[str, Any], main: dict[str, Any], best: dict[str, Any] | None) -> list[str]:
    mu_d, rho_s = out["mu_design"], main["rho"]
    notes = []
    if out["optimum"] != "interior" and out.get("design_source") != "simulation":
        notes.append(f"no interior optimum: validated at the boundary-adjacent mu={mu_d:.6g}")
    if main["non_monotone"]:
        notes.append(
            "harmless and harmful values of rho interleave (band "
            f"{main['band']}): the limit is the first transition"
        )
    if rho_s is None:
        notes.append("the full-order search found no harmless -> harmful transition: " + main["message"])
    if best is not None and best["mu"] != mu_d and rho_s is not None and best["rho"] > rho_s:
        notes.append(
            f"among the simulated points the best is mu={best['mu']:.4g} "
            f"(rho={best['rho']:.4g} > {rho_s:.4g} at mu_design)"
        )
    return notes


def validation_record(
    out: Mapping[str, Any], main: dict[str, Any], points: list[dict[str, Any]], tol: float
) -> dict[str, Any]:
    """The ``validation`` entry: the simulated point ``main`` at ``mu_design`` against the theory.

    ``out`` is the view of the design (:func:`~nes_repro.design.result.design_view`) at
    ``mu_design``, with the prediction to compare (``rho_eps_U_max``, ``sigma_limit``).
    """
    rho_p = out["rho_eps_U_max"] if out["mu_design"] == out.get("mu_theory") else main.get("rho_predicted")
    sig_p = out["sigma_limit"] if out["mu_design"] == out.get("mu_theory") else None
    rho_s = main["rho"]
    text, dev = verdict(rho_p, rho_s, tol)
    mdev = None
    if dev is not None and main["sigma"] is not None and out["sigma_margin"] and sig_p is not None:
        mdev = (main["sigma"] - out["sigma_hopf"]) / out["sigma_margin"] - 1.0
    sim_pts = [p for p in points if p["rho"] is not None]
    best = max(sim_pts, key=lambda p: p["rho"]) if sim_pts else None
    return {
        "mu": out["mu_design"],
        "rho_predicted": rho_p,
        "rho_simulated": rho_s,
        "relative_deviation": json_float(dev),
        "sigma_predicted": sig_p,
        "sigma_simulated": main["sigma"],
        "sigma_margin_predicted": out["sigma_margin"] if sig_p is not None else None,
        "sigma_margin_simulated": (None if main["sigma"] is None else main["sigma"] - out["sigma_hopf"]),
        "margin_relative_deviation": json_float(mdev),
        "tolerance": tol,
        "verdict": text,
        "conservative": None if dev is None else bool(dev >= 0),
        "non_monotone": main["non_monotone"],
        "notes": _notes(out, main, best),
        "best_simulated": None
        if best is None
        else {"mu": best["mu"], "rho": best["rho"], "sigma": best["sigma"]},
        "points": sorted(points, key=lambda p: p["mu"]),
        "system": "full-order (linear primary + NES, eq:systprotec4), nes_repro.simulate.limits",
    }


def sim_keys(main: dict[str, Any], val: dict[str, Any]) -> dict[str, Any]:
    """The :data:`VALIDATION_KEYS` fields of a simulated design's
    :class:`~nes_repro.design.result.SimulatedPart`."""
    return {
        "rho_limit_sim": main["rho"],
        "sigma_limit_sim": main["sigma"],
        "rho_limit_sim_bracket": main["rho_bracket"],
        "sigma_limit_sim_bracket": main["sigma_bracket"],
        "validation": val,
    }
