"""Why a value of a design result is null: one reason per null key."""

from __future__ import annotations

from typing import Any

from nes_repro.design.report import _complex_str
from nes_repro.theory.roots import solve_mu0_opt, solve_mu_star


def _null_reasons(out: dict[str, Any], warnings: list[str], a: complex, b: complex) -> dict[str, str]:
    """The reason of every null top-level value of a design result."""
    fixed = {
        "mu_star": solve_mu_star(a, b).reason,
        "mu0_opt_closed_form": f"eq:muopt0 is not real for b={_complex_str(b.real, b.imag)} "
        "(it needs b_I > 0, docs/errata.md E14)",
        "mu0_opt": solve_mu0_opt(a, b).reason or "no interior optimum in the mu range",
        "mu_eps_opt": "no interior optimum of rho^U_eps in the mu range",
        "mu_eps_opt_asym": "eq:muoptEpsAs needs an interior mu^opt_0 and f^LF > 0 at rho^U_0",
    }
    reasons = {}
    for k, v in out.items():
        if v is not None or k in ("reasons", "warnings"):
            continue
        hit = next((w for w in warnings if k in _keys_named(w)), None)
        reasons[k] = hit or fixed.get(k) or "the limit it derives from is null (see warnings)"
    return reasons


def _keys_named(warning: str) -> set[str]:
    # warnings about nulls start with the keys they null: "k1, k2: reason"
    head, sep, _ = warning.partition(": ")
    return {x.strip() for x in head.split(",")} if sep else set()
