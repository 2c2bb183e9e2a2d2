"""Glue between a pipeline configuration (config/config.yaml) and the library.

The library never imports Snakemake; ``workflow/scripts/*.py`` parse the snakemake object
and call these helpers.  Everything here is a plain function of the config dict.
"""

from __future__ import annotations

import contextlib
import json
import logging
import sys
from collections.abc import Iterator
from typing import Any

import xarray as xr

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.model.wing import WingParameters, wing_nes, wing_primary
from nes_repro.theory.reduction import ModalReduction, hopf_point, reduce_system

__all__ = [
    "wing_from_config",
    "nes_from_config",
    "reduction_from_config",
    "write_with_provenance",
    "logged",
    "model_coefficients",
]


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


def model_coefficients(model: xr.Dataset, cfg: dict[str, Any]) -> tuple[complex, complex, float, float]:
    """``(a, b, omega, alpha)`` from the model intermediate (alpha = xi_h/omega^2, eq:parammualp)."""
    omega = float(model.omega)
    a = complex(float(model.a_re), float(model.a_im))
    b = complex(float(model.b_re), float(model.b_im))
    return a, b, omega, cfg["nes"]["xi_h"] / omega**2


def write_with_provenance(
    ds: xr.Dataset, path: str, cfg: dict[str, Any], section: str | None = None, equation: str | None = None
) -> None:
    """Attach the config (as JSON) and write ``ds`` atomically to netCDF.

    Parameters
    ----------
    ds : xarray.Dataset
    path : str
    cfg : dict
        The whole pipeline config; stored as ``attrs["config"]``.
    section : str, optional
        The config section the dataset was made from; stored as ``attrs["parameters"]``.
    equation : str, optional
        Paper equation label(s) the dataset implements.
    """
    from nes_repro.pipeline.io import write_dataset

    ds = ds.copy()
    ds.attrs["config"] = json.dumps(cfg, sort_keys=True)
    if section is not None:
        ds.attrs["parameters"] = json.dumps(cfg.get(section, {}), sort_keys=True)
        ds.attrs["config_section"] = section
    write_dataset(ds, path, equation=equation)


@contextlib.contextmanager
def logged(log_path: str | None) -> Iterator[logging.Logger]:
    """Send the library's log records and warnings to ``log_path`` for one job."""
    logger = logging.getLogger("nes_repro")
    handler: logging.Handler
    if log_path:
        handler = logging.FileHandler(log_path, mode="w")
    else:
        handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    logging.captureWarnings(True)
    try:
        yield logger
    except Exception:
        logger.exception("job failed")
        raise
    finally:
        logger.removeHandler(handler)
        handler.close()


def search_settings(search: dict, system: str):
    """:class:`~nes_repro.simulate.limit_search.LimitSettings` of a config ``search`` block."""
    from nes_repro.simulate.limit_search import LimitSettings

    if system not in ("slow", "full"):
        raise ParameterError(f"system must be 'slow' or 'full', got {system!r}")
    return LimitSettings(
        t_end=search["t_end"],
        r0=search["r0"],
        bound_factor=search["bound_factor"],
        dt=search["dt_slow"] if system == "slow" else search["dt_full"],
        rtol=search["rtol"],
        n_scan=search["n_scan"],
        n_verify=search["n_verify"],
        seeded=search.get("seeded", True),
    )
