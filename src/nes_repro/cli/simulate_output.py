"""What ``nes-repro simulate`` prints and writes: the parameters, the summary, the netCDF file."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

__all__ = ["run_parameters", "run_summary", "write_run"]


def run_parameters(args: argparse.Namespace, nes, red) -> dict[str, Any]:
    """The parameters of a run, as written to its file and printed in its summary."""
    return {
        "system": args.system,
        "eps": red.eps,
        "zeta_h": nes.damping,
        "mu": red.mu,
        "xi_h": nes.stiffness,
        "alpha": red.alpha,
        "m_h": nes.mass,
        "delta": args.delta,
        "coupling": args.coupling,
        "t_end": args.t_end,
        "dt": args.dt,
        "theta_hopf": red.sigma_hopf,
        "omega": red.omega,
        "a": [red.a.real, red.a.imag],
        "b": [red.b.real, red.b.imag],
    }


def run_summary(args: argparse.Namespace, res, run, reg, params, extra) -> dict[str, Any]:
    """The printed summary of a run: its regime, where it stopped, its amplitudes."""
    from nes_repro.simulate.rk4 import BLOWUP

    summary: dict[str, Any] = {
        "system": args.system,
        "regime": reg.regime if reg is not None else None,
        "converged": reg.converged if reg is not None else None,
        "reason": reg.reason if reg is not None else "normal form: no regime (jump only)",
        "blew_up": int(res.status[0]) == BLOWUP,
        "t_stop": float(run["tau"][-1]),
        "r_max": float(res.r_max[0]),
        "r_final": float(run["r"][-1]),
        "s_final": float(run["s"][-1]),
        "n_samples": int(len(run["t"])),
        "wall_s": float(res.wall_s),
        "parameters": params,
    }
    if args.system == "normal-form":
        summary["v_blowup"] = extra["v_blowup"]
        summary["v_blowup_airy"] = extra["v_blowup_airy"]
    return summary


def write_run(args: argparse.Namespace, run, reg, data, summary, params, equation) -> None:
    """The sampled run as netCDF at ``args.out`` (complex series split into _re / _im)."""
    import xarray as xr

    from nes_repro.pipeline.io import write_dataset

    ds = xr.Dataset(
        {
            "r": ("time", run["r"]),
            "s": ("time", run["s"]),
            "r_env": ("time", run["r_env"]),
            "s_env": ("time", run["s_env"]),
            **{k: v for k, v in data.items() if not np.iscomplexobj(v[1])},
        },
        coords={"time": run["t"], "tau": ("time", run["tau"])},
    )
    for k, v in data.items():
        if np.iscomplexobj(v[1]):
            ds[f"{k}_re"] = ("time", v[1].real)
            ds[f"{k}_im"] = ("time", v[1].imag)
    ds.attrs["regime"] = summary["regime"] or "none"
    ds.attrs["summary"] = {k: v for k, v in summary.items() if k != "parameters"}
    if reg is not None:
        ds.attrs["regime_details"] = reg.to_dict()
    units = {
        "time": {
            "slow": "T (fast time, omega t)",
            "normal-form": "sigma = tau/eps_hat",
            "full": "t (wing time)",
        }[args.system],
        "tau": "tau (slow time)",
    }
    write_dataset(ds, args.out, parameters=params, equation=equation, units=units)
