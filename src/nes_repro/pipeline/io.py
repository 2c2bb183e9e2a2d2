"""netCDF input/output of simulation results (engine ``h5netcdf``).

:func:`write_dataset` writes atomically (temporary file in the target directory, then
``os.replace``), so a reader never sees a half-written file and an interrupted write
leaves the previous file intact.  Every file carries the provenance attributes

``nes_repro_version``  package version (``nes_repro.__version__``)
``git_commit``         commit of the source tree when it is a git checkout (read from
                       ``.git`` directly, no ``git`` process), else ``"unknown"``
``parameters``         JSON object of the run parameters
``equation``           paper label(s) of the integrated equations
``created``            UTC time stamp (ISO 8601)

and a ``units`` attribute on every data variable and coordinate (``"1"`` for
dimensionless).  Attribute values that netCDF cannot store (dicts, lists of mixed
types, ``None``, booleans) are serialised to JSON strings; :func:`read_dataset` decodes
the JSON attributes listed in :data:`JSON_ATTRS` back into Python objects.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from nes_repro._atomic import atomic_write
from nes_repro._json import to_jsonable
from nes_repro.model.errors import ParameterError
from nes_repro.theory.equations import number_refs

__all__ = [
    "JSON_ATTRS",
    "write_dataset",
    "read_dataset",
    "git_commit",
    "to_jsonable",
]

#: Global attributes stored as JSON strings and decoded by :func:`read_dataset`.
JSON_ATTRS = ("parameters", "summary", "regime_details")


def git_commit(start: str | os.PathLike | None = None) -> str | None:
    """Commit hash of the git checkout containing ``start`` (default: this package).

    Reads ``.git/HEAD`` and the referenced ref (loose or packed) without running git.
    Returns ``None`` outside a checkout or if anything is unreadable.
    """
    here = Path(start if start is not None else __file__).resolve()
    for d in [here] + list(here.parents):
        g = d / ".git"
        if g.is_file():  # worktree / submodule: "gitdir: <path>"
            try:
                txt = g.read_text().strip()
            except OSError:
                return None
            if not txt.startswith("gitdir:"):
                return None
            g = (d / txt.split(":", 1)[1].strip()).resolve()
        if g.is_dir():
            try:
                head = (g / "HEAD").read_text().strip()
                if not head.startswith("ref:"):
                    return head or None
                ref = head.split(":", 1)[1].strip()
                common = g
                cfile = g / "commondir"
                if cfile.is_file():
                    common = (g / cfile.read_text().strip()).resolve()
                for base in (g, common):
                    f = base / ref
                    if f.is_file():
                        return f.read_text().strip() or None
                for base in (g, common):
                    packed = base / "packed-refs"
                    if packed.is_file():
                        for line in packed.read_text().splitlines():
                            parts = line.split()
                            if len(parts) == 2 and parts[1] == ref:
                                return parts[0]
            except OSError:
                return None
            return None
    return None


def _attr_value(v: Any) -> Any:
    if isinstance(v, (str, int, float, np.integer, np.floating)) and not isinstance(v, bool):
        return v
    if isinstance(v, np.ndarray) and v.dtype.kind in "iuf":
        return v
    return json.dumps(to_jsonable(v))


def write_dataset(
    ds: xr.Dataset,
    path: str | os.PathLike,
    *,
    parameters: Mapping[str, Any] | None = None,
    equation: str | None = None,
    units: Mapping[str, str] | None = None,
) -> Path:
    """Write ``ds`` to ``path`` (netCDF4/HDF5 via h5netcdf), atomically.

    Parameters
    ----------
    ds : xarray.Dataset
    path : path-like
        Target file; its directory must exist.
    parameters : mapping, optional
        Run parameters, stored as JSON in the ``parameters`` attribute (merged over an
        existing ``ds.attrs["parameters"]`` mapping).
    equation : str, optional
        Paper equation label(s), stored in ``equation`` with their numbers
        (``eq:slowRealSlow2 (eq. 38)``, :func:`nes_repro.theory.equations.number_refs`).
    units : mapping, optional
        ``{variable: units}``; variables without units get ``"1"``.

    Returns
    -------
    Path
        The written path.

    Raises
    ------
    ParameterError
        If the target directory does not exist.
    """
    from nes_repro import __version__

    path = Path(path)
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        raise ParameterError(f"output directory {str(parent)!r} does not exist (--out {path})")
    out = ds.copy()
    attrs = dict(out.attrs)
    params = attrs.get("parameters")
    if isinstance(params, str):
        try:
            params = json.loads(params)
        except ValueError:
            params = {"value": params}
    merged = dict(params or {})
    if parameters:
        merged.update(parameters)
    attrs["parameters"] = merged
    if equation is not None:
        attrs["equation"] = number_refs(equation)
    attrs.setdefault("equation", "unspecified")
    attrs["nes_repro_version"] = __version__
    attrs["git_commit"] = git_commit() or "unknown"
    attrs["created"] = datetime.now(UTC).isoformat(timespec="seconds")
    out.attrs = {k: _attr_value(v) for k, v in attrs.items()}
    units = dict(units or {})
    for name in list(out.data_vars) + list(out.coords):
        var = out[name]
        var.attrs = {k: _attr_value(v) for k, v in var.attrs.items()}
        var.attrs["units"] = units.get(name, var.attrs.get("units", "1"))
    # encoded in memory first: HDF5 meeting a full disk mid-write fails in its destructors
    # (tracebacks, a crash at exit); a plain write fails with one OSError and no file
    data = bytes(out.to_netcdf(engine="h5netcdf"))

    def _write(tmp: str) -> None:
        with open(tmp, "wb") as fh:
            fh.write(data)

    atomic_write(path, _write)
    return path


def read_dataset(path: str | os.PathLike) -> xr.Dataset:
    """Load a file written by :func:`write_dataset` into memory (file closed on return).

    The attributes of :data:`JSON_ATTRS` are decoded from JSON.

    Raises
    ------
    ParameterError
        If the file does not exist, or cannot be read (cut short, not netCDF): one line
        naming the file and the command that rebuilds it.
    """
    path = Path(path)
    if not path.is_file():
        raise ParameterError(f"no such file: {str(path)!r}")
    try:
        ds = xr.load_dataset(path, engine="h5netcdf")
    except (OSError, ValueError) as exc:
        cause = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise ParameterError(
            f"cannot read {str(path)!r} ({cause}); rebuild it with "
            f"`snakemake --cores 2 --force {path}`, then rerun"
        ) from None
    for key in JSON_ATTRS:
        v = ds.attrs.get(key)
        if isinstance(v, str):
            try:
                ds.attrs[key] = json.loads(v)
            except ValueError:
                pass
    return ds
