"""Structure files: a user's unstable primary structure and NES attachment as YAML.

A structure file describes the linear primary structure of eq:systini,
``M~ x'' + C~(sigma) x' + K~(sigma) x = 0``, whose damping and stiffness entries are
polynomials in the bifurcation parameter ``sigma``, optional cubic stiffnesses of the
primary, and the NES influence vectors ``A`` and ``B~`` of eq:systprotec0.  The schema is
``nes_repro/model/data/structure.schema.yaml``; docs/design.md is the user guide.  Example::

    name: wing
    parameter: {name: Theta, range: [0.0, 2.0]}
    constants: {gamma: 0.2, eta: 0.4, r_phi: 0.5}
    mass:      [[1, 0.2], [0.2, r_phi**2]]
    damping:   [[0.01 + gamma*Theta, 0], [-eta*gamma*Theta, 0.01]]
    stiffness: [[0.25, gamma*Theta**2], [0, r_phi**2 - eta*gamma*Theta**2]]
    nes: {A: [1, 0.8], B_tilde: [1, 0.8], m_h: 1, xi_h: 5}

Each matrix entry is a number, a list of polynomial coefficients in *increasing* powers of
sigma (``[c0, c1, c2]`` is ``c0 + c1 sigma + c2 sigma^2``) or an expression string in sigma
and the named ``constants`` (``+ - * / **``, parentheses; division by constants only).
Expressions are expanded into exact polynomial coefficients (no ``eval``).

Every problem raises :class:`~nes_repro.model.errors.ParameterError` with a one-line message
that names the file, the key (``damping[1][0]``, ``nes.m_h``, ...) and the offending value.

The same structure can be given directly from Python with :func:`structure_from_arrays`
(coefficient matrices, constant arrays or callables ``sigma -> (N, N) array``).
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from nes_repro.model.errors import ParameterError
from nes_repro.model.polynomial import MAX_DEGREE, parse_polynomial, trim_coefficients
from nes_repro.model.structure import PrimaryStructure
from nes_repro.model.structure_spec import (
    StructureSpec,
    check_mass_matrix,
    check_mu_range,
    make_spec,
    trim_matrix_coefficients,
)
from nes_repro.model.structure_yaml import MAX_FILE_BYTES, StructureLoader
from nes_repro.model.user_files import read_user_text

__all__ = [
    "MAX_FILE_BYTES",
    "load_structure",
    "with_constants",
    "parse_structure",
    "structure_schema",
]


def _entry_coeffs(value: Any, parameter: str, consts: Mapping[str, float], where: str) -> np.ndarray:
    if isinstance(value, bool):
        raise ParameterError(f"{where}: expected a number, got {value!r}")
    if isinstance(value, (int, float)):
        v = float(value)
        if not math.isfinite(v):
            raise ParameterError(f"{where}: must be finite, got {value!r}")
        return np.array([v])
    if isinstance(value, str):
        return parse_polynomial(value, parameter, consts, where)
    if isinstance(value, (list, tuple)):
        if not value:
            raise ParameterError(f"{where}: empty coefficient list")
        out = []
        for k, c in enumerate(value):
            if isinstance(c, bool) or not isinstance(c, (int, float)):
                raise ParameterError(f"{where}[{k}]: polynomial coefficients must be numbers, got {c!r}")
            if not math.isfinite(float(c)):
                raise ParameterError(f"{where}[{k}]: must be finite, got {c!r}")
            out.append(float(c))
        if len(out) - 1 > MAX_DEGREE:
            raise ParameterError(f"{where}: degree {len(out) - 1} exceeds {MAX_DEGREE}")
        return np.array(out)
    raise ParameterError(f"{where}: expected a number, a coefficient list or an expression, got {value!r}")


def _constant(value: Any, parameter: str, consts: Mapping[str, float], where: str) -> float:
    c = trim_coefficients(_entry_coeffs(value, parameter, consts, where))
    if c.size > 1:
        raise ParameterError(f"{where}: must not depend on {parameter}, got {value!r}")
    return float(c[0])


def _matrix_coeffs(
    rows: Any, n: int | None, parameter: str, consts: Mapping[str, float], key: str
) -> tuple[np.ndarray, ...]:
    """Coefficient matrices ``(C_0, ..., C_d)`` of a matrix given entry by entry."""
    if not isinstance(rows, (list, tuple)) or not rows:
        raise ParameterError(f"{key}: expected a list of rows, got {rows!r}")
    n_rows = len(rows)
    if n is not None and n_rows != n:
        raise ParameterError(f"{key}: has {n_rows} rows, expected {n} (N from mass)")
    entries = []
    for i, row in enumerate(rows):
        if not isinstance(row, (list, tuple)):
            raise ParameterError(f"{key}[{i}]: expected a row (list), got {row!r}")
        if len(row) != n_rows:
            raise ParameterError(
                f"{key}[{i}]: row has {len(row)} entries, expected {n_rows} (matrices are square)"
            )
        entries.append([_entry_coeffs(v, parameter, consts, f"{key}[{i}][{j}]") for j, v in enumerate(row)])
    degree = max(c.size for row in entries for c in row) - 1
    out = np.zeros((degree + 1, n_rows, n_rows))
    for i, row in enumerate(entries):
        for j, c in enumerate(row):
            out[: c.size, i, j] = c
    return tuple(out[k] for k in range(degree + 1))


# --------------------------------------------------------------------------------------
# YAML loading and schema validation
# --------------------------------------------------------------------------------------


def structure_schema() -> dict[str, Any]:
    """The JSON schema of structure files (``nes_repro/model/data/structure.schema.yaml``)."""
    # next to this module (not importlib.resources: an editable install may resolve the
    # package data of another checkout)
    text = (Path(__file__).parent / "data" / "structure.schema.yaml").read_text(encoding="utf-8")
    return yaml.safe_load(text)


def _path(parts: Sequence[Any]) -> str:
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _schema_error_message(err) -> str:
    where = _path(list(err.absolute_path))
    in_where = f"in {where}" if where else "at the top level"
    where = where or "top level"
    v = err.validator
    if v == "additionalProperties":
        allowed = sorted(err.schema.get("properties", {}))
        extra = sorted(set(err.instance) - set(allowed))
        pretty = ", ".join(repr(k) for k in extra)
        return f"unknown key {pretty} {in_where} (allowed: {', '.join(allowed)})"
    if v == "required":
        missing = [k for k in err.validator_value if k not in err.instance]
        return f"missing required key {', '.join(map(repr, missing))} {in_where}"
    if v in ("minItems", "maxItems") and err.validator_value == 2 and where.endswith("range"):
        return f"{where}: expected [lo, hi], got {err.instance!r}"
    if v == "oneOf":
        return (
            f"{where}: expected a number, a list of coefficients or an expression "
            f"string, got {err.instance!r}"
        )
    if v == "exclusiveMinimum":
        return f"{where}: must be > {err.validator_value}, got {err.instance!r}"
    if v == "pattern":
        return f"{where}: {err.instance!r} is not a valid name"
    return f"{where}: {err.message}"


def _validate_schema(data: Any) -> None:
    import jsonschema

    validator = jsonschema.Draft202012Validator(structure_schema())
    errors = sorted(
        validator.iter_errors(data), key=lambda e: (len(list(e.absolute_path)), str(list(e.absolute_path)))
    )
    if errors:
        raise ParameterError(_schema_error_message(errors[0]))


def load_structure(path: str | os.PathLike[str]) -> StructureSpec:
    """Read, validate and convert a structure file.

    Parameters
    ----------
    path : str or path-like
        YAML file following ``nes_repro/model/data/structure.schema.yaml``.

    Returns
    -------
    StructureSpec

    Raises
    ------
    ParameterError
        Message ``"<file>: <key>: <problem>"`` for an unreadable file, invalid YAML, a
        schema violation (unknown or missing key, wrong type), a shape mismatch or a
        non-physical value.
    """
    path = os.fspath(path)
    text = read_user_text(path, "structure file", MAX_FILE_BYTES)
    try:
        data = yaml.load(text, Loader=StructureLoader)  # noqa: S506 - StructureLoader is a SafeLoader
    except ParameterError as err:
        raise ParameterError(f"{path}: {err}") from None
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        loc = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        problem = getattr(err, "problem", None) or str(err).splitlines()[0]
        raise ParameterError(f"{path}: invalid YAML{loc}: {problem}") from None
    # the name makes output file names: the file's stem, cut to the schema's name pattern
    default_name = re.sub(r"[^A-Za-z0-9_.-]+", "_", os.path.splitext(os.path.basename(path))[0]).strip("._")
    default_name = default_name or "structure"
    try:
        return parse_structure(data, source=path, default_name=default_name)
    except ParameterError as err:
        raise ParameterError(f"{path}: {err}") from None


def parse_structure(data: Any, source: str = "<dict>", default_name: str = "structure") -> StructureSpec:
    """Validate and convert the parsed content of a structure file.

    Parameters
    ----------
    data : mapping
        Content of the file (as loaded from YAML or built in Python).
    source : str
        Recorded as ``StructureSpec.source``.
    default_name : str
        Name if the file has no ``name`` key.

    Returns
    -------
    StructureSpec
    """
    if not isinstance(data, Mapping):
        raise ParameterError(f"top level: expected a mapping of keys, got {type(data).__name__}")
    _validate_schema(data)
    par = data["parameter"]
    pname = par["name"]
    lo, hi = (float(v) for v in par["range"])
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo >= hi:
        raise ParameterError(f"parameter.range: expected finite lo < hi, got {par['range']!r}")
    consts = _constants(data.get("constants") or {}, pname)

    mass_c = _matrix_coeffs(data["mass"], None, pname, consts, "mass")
    n = mass_c[0].shape[0]
    if len(trim_matrix_coefficients(mass_c)) > 1:
        raise ParameterError(f"mass: must not depend on {pname} (M~ is constant)")
    mass = mass_c[0]
    check_mass_matrix(mass)
    damping = _matrix_coeffs(data["damping"], n, pname, consts, "damping")
    stiffness = _matrix_coeffs(data["stiffness"], n, pname, consts, "stiffness")

    dofs = tuple(str(d) for d in data.get("dofs", ()))
    if dofs and len(dofs) != n:
        raise ParameterError(f"dofs: has {len(dofs)} names, expected {n}")
    cubic = None
    if "cubic" in data:
        cub = data["cubic"]
        if len(cub) != n:
            raise ParameterError(f"cubic: has {len(cub)} entries, expected {n}")
        cubic = np.array([_constant(v, pname, consts, f"cubic[{i}]") for i, v in enumerate(cub)])

    nes = data["nes"]
    vecs = {}
    for key in ("A", "B_tilde"):
        vec = nes[key]
        if len(vec) != n:
            raise ParameterError(f"nes.{key}: has {len(vec)} entries, expected {n} (N from mass)")
        vecs[key] = np.array([_constant(v, pname, consts, f"nes.{key}[{i}]") for i, v in enumerate(vec)])
    mu_range = None
    if "mu_range" in nes:
        mu_range = check_mu_range(nes["mu_range"], "nes.mu_range")
    placement = _placement(data.get("placement") or {}, consts)
    spec = dict(
        mass=mass,
        damping=damping,
        stiffness=stiffness,
        cubic=cubic,
        parameter_name=pname,
        sigma_range=(lo, hi),
        dof_names=dofs,
        name=str(data.get("name", default_name)),
    )
    primary = PrimaryStructure(**spec)
    return make_spec(
        primary,
        vecs["A"],
        vecs["B_tilde"],
        m_h=float(nes.get("m_h", 1.0)),
        xi_h=float(nes.get("xi_h", 1.0)),
        mu_range=mu_range,
        description=str(data.get("description", "")).strip(),
        source=source,
        constants=consts,
        coupling=nes.get("coupling"),
        placement=placement,
        data=data,
    )


def _constants(raw: Mapping[str, Any], pname: str) -> dict[str, float]:
    """Constants in file order; each may be an expression of the ones before it (``1/3``)."""
    consts: dict[str, float] = {}
    for k, v in raw.items():
        k = str(k)
        if k == pname:
            raise ParameterError(f"constants.{k}: clashes with the parameter name")
        c = _constant(v, pname, consts, f"constants.{k}")
        if not math.isfinite(c):
            raise ParameterError(f"constants.{k}: must be finite, got {v!r}")
        consts[k] = c
    return consts


def _placement(raw: Mapping[str, Any], consts: Mapping[str, float]) -> dict[str, dict[str, Any]]:
    """Placement parameters: constants of the file with a ``range`` or a list of ``values``."""
    out: dict[str, dict[str, Any]] = {}
    for name, decl in raw.items():
        where = f"placement.{name}"
        if name not in consts:
            raise ParameterError(
                f"{where}: not a constant of the file (known: {', '.join(consts) or 'none'})"
            )
        v = consts[name]
        if "range" in decl:
            lo, hi = (float(x) for x in decl["range"])
            if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
                raise ParameterError(f"{where}.range: expected finite lo < hi, got {decl['range']!r}")
            if not lo <= v <= hi:
                raise ParameterError(
                    f"{where}: the constant's value {v:g} is outside its range [{lo:g}, {hi:g}]"
                )
            out[name] = {"range": (lo, hi)}
        else:
            vals = tuple(float(x) for x in decl["values"])
            if v not in vals:
                raise ParameterError(
                    f"{where}: the constant's value {v:g} is not one of its values {list(vals)}"
                )
            out[name] = {"values": vals}
        if decl.get("description"):
            out[name]["description"] = str(decl["description"])
    return out


def with_constants(spec: StructureSpec, values: Mapping[str, float]) -> StructureSpec:
    """``spec`` rebuilt from its file with some constants replaced (a placement of the NES).

    Raises
    ------
    ParameterError
        When ``spec`` was not read from a file, a name is not a constant of it, or the
        rebuilt structure is invalid (naming the value).
    """
    if spec.data is None:
        raise ParameterError(f"{spec.name}: built from Python, not from a file: no constants to vary")
    raw = dict(spec.data)
    consts = dict(raw.get("constants") or {})
    for k, v in values.items():
        if k not in consts:
            raise ParameterError(f"{k}: not a constant of {spec.source} (known: {', '.join(consts)})")
        consts[k] = float(v)
    raw["constants"] = consts
    return parse_structure(raw, source=spec.source, default_name=spec.name)
