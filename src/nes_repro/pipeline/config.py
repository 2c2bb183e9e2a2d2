"""Glue between a pipeline configuration (config/config.yaml) and the library.

The library never imports Snakemake; ``workflow/scripts/*.py`` parse the snakemake object
and call these helpers.  Everything here is a plain function of the config dict.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any

import xarray as xr

from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.model.wing import WingParameters, wing_nes, wing_primary
from nes_repro.theory.reduction import ModalReduction, critical_eigenpair, hopf_point, reduce_system

__all__ = [
    "pick",
    "wing_from_config",
    "nes_from_config",
    "reduction_from_config",
    "nes_family_from_config",
    "model_coefficients",
]


def pick(config: dict[str, Any], *keys: str) -> str:
    """The part of ``config`` a rule reads, as canonical JSON (a rule's ``params``).

    Parameters
    ----------
    config : dict
        The whole pipeline config.
    *keys : str
        Dotted paths (``"fig06.eps"``) or whole sections (``"wing"``). A missing key is
        left out (the rule's script then fails on it by name), so an optional section
        costs nothing.

    Returns
    -------
    str
        ``json.dumps`` of the nested sub-config with sorted keys: Snakemake reruns a rule
        exactly when one of the values it reads changes.
    """
    out: dict[str, Any] = {}
    for key in keys:
        *parents, leaf = key.split(".")
        src, dst = config, out
        for k in parents:
            src = src.get(k, {}) if isinstance(src, dict) else {}
            dst = dst.setdefault(k, {})
        if isinstance(src, dict) and leaf in src:
            dst[leaf] = src[leaf]
    return json.dumps(out, sort_keys=True)


def wing_from_config(cfg: dict[str, Any], xi_x: float = 0.0, xi_phi: float = 0.0) -> PrimaryStructure:
    """The wing of ``cfg["wing"]`` (eq:airfoilpar), optionally with primary cubic terms."""
    return wing_primary(WingParameters(**cfg["wing"], xi_x=xi_x, xi_phi=xi_phi))


def nes_from_config(cfg: dict[str, Any], eps: float, zeta_h: float, xi_h: float | None = None) -> NES:
    """The NES of ``cfg["nes"]`` (eq:NESpar) with the given eps and zeta_h."""
    n = cfg["nes"]
    return wing_nes(
        eps,
        zeta_h,
        xi_h=n["xi_h"] if xi_h is None else xi_h,
        m_h=n["m_h"],
        delta=n["delta"],
        coupling=n["coupling"],
    )


def reduction_from_config(
    cfg: dict[str, Any],
    eps: float,
    zeta_h: float,
    xi_h: float | None = None,
    xi_x: float = 0.0,
    xi_phi: float = 0.0,
) -> ModalReduction:
    """Wing + NES of the config reduced at its Hopf point."""
    primary = wing_from_config(cfg, xi_x, xi_phi)
    return reduce_system(primary, nes_from_config(cfg, eps, zeta_h, xi_h), hopf_point(primary))


def nes_family_from_config(
    cfg: dict[str, Any], eps: float
) -> tuple[PrimaryStructure, Callable[[float], tuple[NES, ModalReduction]]]:
    """The wing of the config and its NES of mass ratio ``eps`` as a family in mu.

    Returns
    -------
    primary : PrimaryStructure
    nes_for_mu : callable
        ``mu -> (NES, ModalReduction)``: the NES of damping ``zeta_h = mu omega``
        (eq:parammualp, ``omega`` the flutter frequency at the Hopf point) and the wing with it
        reduced at the Hopf point, what a sweep over mu (Fig. 6, the atlas) searches.
    """
    primary = wing_from_config(cfg)
    th = hopf_point(primary)
    omega = critical_eigenpair(primary, th)[0].imag

    def nes_for_mu(mu: float) -> tuple[NES, ModalReduction]:
        nes = nes_from_config(cfg, eps, mu * omega)
        return nes, reduce_system(primary, nes, th)

    return primary, nes_for_mu


def model_coefficients(model: xr.Dataset, cfg: dict[str, Any]) -> tuple[complex, complex, float, float]:
    """``(a, b, omega, alpha)`` from the model intermediate (alpha = xi_h/omega^2, eq:parammualp)."""
    omega = float(model.omega)
    a = complex(float(model.a_re), float(model.a_im))
    b = complex(float(model.b_re), float(model.b_im))
    return a, b, omega, cfg["nes"]["xi_h"] / omega**2
