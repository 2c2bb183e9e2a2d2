"""Structure files: a user's unstable primary structure and NES attachment as YAML.

A structure file describes the linear primary structure of eq:systini,
``M~ x'' + C~(sigma) x' + K~(sigma) x = 0``, whose damping and stiffness entries are
polynomials in the bifurcation parameter ``sigma``, optional cubic stiffnesses of the
primary, and the NES influence vectors ``A`` and ``B~`` of eq:systprotec0.  The schema is
``nes_repro/data/structure.schema.yaml``; docs/design.md is the user guide.  Example::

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

Every problem raises :class:`~nes_repro.model.ParameterError` with a one-line message
that names the file, the key (``damping[1][0]``, ``nes.m_h``, ...) and the offending value.

The same structure can be given directly from Python with :func:`structure_from_arrays`
(coefficient matrices, constant arrays or callables ``sigma -> (N, N) array``).
"""

from __future__ import annotations

import ast
import math
import os
import re
from dataclasses import dataclass, field
from importlib import resources
from types import MappingProxyType
from typing import Any, Callable, Mapping, Sequence, Union

import numpy as np
import yaml

from .model import NES, ParameterError, PrimaryStructure

__all__ = [
    "StructureSpec",
    "load_structure",
    "parse_structure",
    "structure_from_arrays",
    "structure_to_dict",
    "polynomial_from_callable",
    "parse_polynomial",
    "structure_schema",
    "check_mu_range",
    "MAX_DEGREE",
]

#: Highest power of sigma accepted in an entry (guards against ``Theta**1000``).
MAX_DEGREE = 12

MatrixInput = Union[np.ndarray, Sequence[np.ndarray], Callable[[float], np.ndarray]]


# --------------------------------------------------------------------------------------
# Result type
# --------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class StructureSpec:
    """A primary structure with its NES attachment, as read from a structure file.

    Attributes
    ----------
    primary : PrimaryStructure
        ``M~``, ``C~(sigma)``, ``K~(sigma)`` (polynomial coefficients), cubic terms, sigma
        name and range.
    A : (N,) array
        Row influence vector, ``w = h - A x``.
    B_tilde : (N,) array
        Column influence vector of the NES force on the primary.
    m_h : float
        Default rescaled NES mass (``m~_h = eps m_h``).
    xi_h : float
        Default NES cubic stiffness ``k_h``.
    mu_range : (float, float) or None
        Default search interval of ``mu`` (None: the whole of ``(0, 1/sqrt 3)``).
    description : str
    source : str
        File the structure was read from (``"<python>"`` for the Python API).
    constants : mapping
        Named constants of the file (read-only).
    """

    primary: PrimaryStructure
    A: np.ndarray
    B_tilde: np.ndarray
    m_h: float = 1.0
    xi_h: float = 1.0
    mu_range: tuple[float, float] | None = None
    description: str = ""
    source: str = "<python>"
    constants: Mapping[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "constants", MappingProxyType(dict(self.constants)))

    @property
    def name(self) -> str:
        """Name of the structure (``primary.name``)."""
        return self.primary.name

    def nes(self, eps: float, damping: float, m_h: float | None = None,
            xi_h: float | None = None) -> NES:
        """The NES with this attachment.

        Parameters
        ----------
        eps : float
            Small parameter.
        damping : float
            ``eta_h = c_h / m_h`` (``zeta_h`` of the wing).
        m_h, xi_h : float, optional
            Override the file's defaults.
        """
        return NES(
            eps=eps,
            mass=self.m_h if m_h is None else m_h,
            damping=damping,
            stiffness=self.xi_h if xi_h is None else xi_h,
            A=self.A,
            B_tilde=self.B_tilde,
        )


# --------------------------------------------------------------------------------------
# Polynomial expressions
# --------------------------------------------------------------------------------------


def _trim(c: np.ndarray) -> np.ndarray:
    c = np.asarray(c, dtype=float)
    nz = np.flatnonzero(c != 0.0)
    return c[: nz[-1] + 1] if nz.size else np.zeros(1)


def _padd(p: np.ndarray, q: np.ndarray, sign: float = 1.0) -> np.ndarray:
    n = max(p.size, q.size)
    out = np.zeros(n)
    out[: p.size] += p
    out[: q.size] += sign * q
    return out


def _pmul(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    return np.convolve(p, q)


def parse_polynomial(
    expr: str, parameter: str, constants: Mapping[str, float] | None = None,
    where: str = "expression",
) -> np.ndarray:
    """Expand an expression string into polynomial coefficients in increasing powers.

    Parameters
    ----------
    expr : str
        E.g. ``"r_phi**2 - eta*gamma*Theta**2"``.  Allowed: numbers, the parameter name,
        the constants, ``+ - * / **`` and parentheses.  Powers must be integers in
        ``[0, MAX_DEGREE]``; division only by a constant.
    parameter : str
        Name of sigma.
    constants : mapping, optional
        Named numbers.
    where : str
        Key used in error messages.

    Returns
    -------
    (d + 1,) float array
        ``c`` with ``expr = sum_k c[k] sigma^k``.

    Raises
    ------
    ParameterError
        Naming ``where`` and the expression, for a syntax error, an unknown name or an
        unsupported operation.
    """
    consts = dict(constants or {})
    text = expr.strip()

    def fail(why: str) -> ParameterError:
        return ParameterError(f"{where}: {why} in expression {expr!r}")

    if "^" in text:
        raise fail("'^' is not a power operator (use **)")
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError:
        raise fail("syntax error") from None

    def walk(node: ast.AST) -> np.ndarray:
        if isinstance(node, ast.Expression):
            return walk(node.body)
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
                raise fail(f"unsupported constant {node.value!r}")
            return np.array([float(node.value)])
        if isinstance(node, ast.Name):
            if node.id == parameter:
                return np.array([0.0, 1.0])
            if node.id in consts:
                return np.array([float(consts[node.id])])
            known = ", ".join([parameter, *sorted(consts)])
            raise fail(f"unknown name {node.id!r} (known: {known})")
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = walk(node.operand)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.BinOp):
            lhs, rhs = walk(node.left), walk(node.right)
            if isinstance(node.op, ast.Add):
                return _padd(lhs, rhs)
            if isinstance(node.op, ast.Sub):
                return _padd(lhs, rhs, -1.0)
            if isinstance(node.op, ast.Mult):
                return _pmul(lhs, rhs)
            if isinstance(node.op, ast.Div):
                r = _trim(rhs)
                if r.size > 1:
                    raise fail(f"division by a polynomial in {parameter}")
                if r[0] == 0.0:
                    raise fail("division by zero")
                return lhs / r[0]
            if isinstance(node.op, ast.Pow):
                e = _trim(rhs)
                if e.size > 1:
                    raise fail(f"exponent depends on {parameter}")
                k = e[0]
                if not (float(k).is_integer() and 0 <= k <= MAX_DEGREE):
                    raise fail(f"exponent {k!r} is not an integer in [0, {MAX_DEGREE}]")
                out = np.array([1.0])
                for _ in range(int(k)):
                    out = _pmul(out, lhs)
                return out
        raise fail(f"unsupported syntax {type(node).__name__}")

    coeffs = _trim(walk(tree))
    if not np.all(np.isfinite(coeffs)):
        raise fail("non-finite coefficient")
    if coeffs.size - 1 > MAX_DEGREE:
        raise fail(f"degree {coeffs.size - 1} exceeds {MAX_DEGREE}")
    return coeffs


def _entry_coeffs(value: Any, parameter: str, consts: Mapping[str, float], where: str
                  ) -> np.ndarray:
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
                raise ParameterError(
                    f"{where}[{k}]: polynomial coefficients must be numbers, got {c!r}"
                )
            if not math.isfinite(float(c)):
                raise ParameterError(f"{where}[{k}]: must be finite, got {c!r}")
            out.append(float(c))
        if len(out) - 1 > MAX_DEGREE:
            raise ParameterError(f"{where}: degree {len(out) - 1} exceeds {MAX_DEGREE}")
        return np.array(out)
    raise ParameterError(
        f"{where}: expected a number, a coefficient list or an expression, got {value!r}"
    )


def _constant(value: Any, parameter: str, consts: Mapping[str, float], where: str) -> float:
    c = _trim(_entry_coeffs(value, parameter, consts, where))
    if c.size > 1:
        raise ParameterError(f"{where}: must not depend on {parameter}, got {value!r}")
    return float(c[0])


def _matrix_coeffs(rows: Any, n: int | None, parameter: str, consts: Mapping[str, float],
                   key: str) -> tuple[np.ndarray, ...]:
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
                f"{key}[{i}]: row has {len(row)} entries, expected {n_rows} "
                "(matrices are square)"
            )
        entries.append([
            _entry_coeffs(v, parameter, consts, f"{key}[{i}][{j}]") for j, v in enumerate(row)
        ])
    degree = max(c.size for row in entries for c in row) - 1
    out = np.zeros((degree + 1, n_rows, n_rows))
    for i, row in enumerate(entries):
        for j, c in enumerate(row):
            out[: c.size, i, j] = c
    return tuple(out[k] for k in range(degree + 1))


# --------------------------------------------------------------------------------------
# YAML loading and schema validation
# --------------------------------------------------------------------------------------


class _Loader(yaml.SafeLoader):
    """Safe loader with YAML 1.2 floats (``1e-3``) and duplicate-key detection."""


_Loader.add_implicit_resolver(  # class-local copy: does not touch yaml.SafeLoader
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |[-+]?\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


def _construct_mapping(loader: _Loader, node: yaml.MappingNode, deep: bool = False):
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in seen:
            raise ParameterError(
                f"duplicate key {key!r} (lines {seen[key] + 1} and {key_node.start_mark.line + 1})"
            )
        seen[key] = key_node.start_mark.line
    return loader.construct_mapping(node, deep=deep)


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def structure_schema() -> dict[str, Any]:
    """The JSON schema of structure files (``nes_repro/data/structure.schema.yaml``)."""
    text = resources.files("nes_repro").joinpath("data/structure.schema.yaml").read_text()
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
        return (f"{where}: expected a number, a list of coefficients or an expression "
                f"string, got {err.instance!r}")
    if v == "exclusiveMinimum":
        return f"{where}: must be > {err.validator_value}, got {err.instance!r}"
    if v == "pattern":
        return f"{where}: {err.instance!r} is not a valid name"
    return f"{where}: {err.message}"


def _validate_schema(data: Any) -> None:
    import jsonschema

    validator = jsonschema.Draft202012Validator(structure_schema())
    errors = sorted(validator.iter_errors(data),
                    key=lambda e: (len(list(e.absolute_path)), str(list(e.absolute_path))))
    if errors:
        raise ParameterError(_schema_error_message(errors[0]))


def load_structure(path: str | os.PathLike[str]) -> StructureSpec:
    """Read, validate and convert a structure file.

    Parameters
    ----------
    path : str or path-like
        YAML file following ``nes_repro/data/structure.schema.yaml``.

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
    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except OSError as err:
        raise ParameterError(f"cannot read structure file {path!r}: {err.strerror}") from None
    try:
        data = yaml.load(text, Loader=_Loader)  # noqa: S506 - _Loader is a SafeLoader
    except ParameterError as err:
        raise ParameterError(f"{path}: {err}") from None
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        loc = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        problem = getattr(err, "problem", None) or str(err).splitlines()[0]
        raise ParameterError(f"{path}: invalid YAML{loc}: {problem}") from None
    default_name = os.path.splitext(os.path.basename(path))[0]
    try:
        return parse_structure(data, source=path, default_name=default_name)
    except ParameterError as err:
        raise ParameterError(f"{path}: {err}") from None


def parse_structure(data: Any, source: str = "<dict>", default_name: str = "structure"
                    ) -> StructureSpec:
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
    consts = {str(k): float(v) for k, v in (data.get("constants") or {}).items()}
    if pname in consts:
        raise ParameterError(f"constants.{pname}: clashes with the parameter name")
    for k, v in consts.items():
        if not math.isfinite(v):
            raise ParameterError(f"constants.{k}: must be finite, got {v!r}")

    mass_c = _matrix_coeffs(data["mass"], None, pname, consts, "mass")
    n = mass_c[0].shape[0]
    if len(_trim_matrix(mass_c)) > 1:
        raise ParameterError(f"mass: must not depend on {pname} (M~ is constant)")
    mass = mass_c[0]
    _check_mass(mass)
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
        vecs[key] = np.array(
            [_constant(v, pname, consts, f"nes.{key}[{i}]") for i, v in enumerate(vec)]
        )
    mu_range = None
    if "mu_range" in nes:
        mu_range = check_mu_range(nes["mu_range"], "nes.mu_range")
    spec = dict(
        mass=mass, damping=damping, stiffness=stiffness, cubic=cubic,
        parameter_name=pname, sigma_range=(lo, hi), dof_names=dofs,
        name=str(data.get("name", default_name)),
    )
    primary = PrimaryStructure(**spec)
    return _make_spec(
        primary, vecs["A"], vecs["B_tilde"], m_h=float(nes.get("m_h", 1.0)),
        xi_h=float(nes.get("xi_h", 1.0)), mu_range=mu_range,
        description=str(data.get("description", "")).strip(), source=source,
        constants=consts,
    )


def _trim_matrix(coeffs: Sequence[np.ndarray]) -> tuple[np.ndarray, ...]:
    nz = [k for k, c in enumerate(coeffs) if np.any(c != 0.0)]
    return tuple(coeffs[: (nz[-1] + 1 if nz else 1)])


def _check_mass(mass: np.ndarray) -> None:
    if not np.allclose(mass, mass.T, rtol=1e-12, atol=0.0):
        i, j = np.unravel_index(np.argmax(np.abs(mass - mass.T)), mass.shape)
        raise ParameterError(
            f"mass: must be symmetric, got mass[{i}][{j}]={float(mass[i, j])!r} != "
            f"mass[{j}][{i}]={float(mass[j, i])!r}"
        )
    ev = np.linalg.eigvalsh(mass)
    if ev[0] <= 1e-12 * max(1.0, abs(ev[-1])):
        raise ParameterError(
            f"mass: must be positive definite (non-physical), smallest eigenvalue {ev[0]:.6g}"
        )


def check_mu_range(value: Any, name: str = "mu_range") -> tuple[float, float]:
    """Validate a search interval of ``mu`` strictly inside ``(0, 1/sqrt 3)``.

    Raises
    ------
    ParameterError
        Naming ``name`` and the value.
    """
    from .slowflow import MU_MAX

    try:
        lo, hi = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name}: expected [lo, hi], got {value!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 < lo < hi < MU_MAX):
        raise ParameterError(
            f"{name}: expected 0 < lo < hi < 1/sqrt(3)={MU_MAX:.6f} (eq:rocond), "
            f"got [{value[0]!r}, {value[1]!r}]"
        )
    return lo, hi


def _make_spec(primary: PrimaryStructure, A: Any, B_tilde: Any, *, m_h: float, xi_h: float,
               mu_range: tuple[float, float] | None, description: str, source: str,
               constants: Mapping[str, float] | None = None) -> StructureSpec:
    n = primary.n_dof
    vecs = []
    for key, v in (("A", A), ("B_tilde", B_tilde)):
        arr = np.asarray(v, dtype=float).reshape(-1)
        if arr.shape != (n,):
            raise ParameterError(f"nes.{key}: has {arr.size} entries, expected {n}")
        if not np.all(np.isfinite(arr)):
            raise ParameterError(f"nes.{key}: has non-finite entries: {arr.tolist()}")
        if not np.any(arr != 0.0):
            raise ParameterError(f"nes.{key}: is zero: the NES is not attached to the structure")
        vecs.append(arr)
    for key, v in (("m_h", m_h), ("xi_h", xi_h)):
        if not (math.isfinite(v) and v > 0):
            raise ParameterError(f"nes.{key}: must be > 0, got {v!r}")
    if primary.cubic is not None and not np.all(np.isfinite(primary.cubic)):
        raise ParameterError("cubic: has non-finite entries")
    return StructureSpec(
        primary=primary, A=vecs[0], B_tilde=vecs[1], m_h=float(m_h), xi_h=float(xi_h),
        mu_range=mu_range, description=description, source=source,
        constants=dict(constants or {}),
    )


# --------------------------------------------------------------------------------------
# Python API: arrays, coefficient sequences or callables
# --------------------------------------------------------------------------------------


def polynomial_from_callable(
    fn: Callable[[float], Any], n: int, sigma_range: tuple[float, float],
    max_degree: int = 8, rtol: float = 1e-10, key: str = "matrix",
) -> tuple[np.ndarray, ...]:
    """Coefficient matrices of a matrix-valued polynomial given as a callable.

    The lowest degree ``d <= max_degree`` whose interpolant at ``d + 1`` Chebyshev nodes
    of ``sigma_range`` reproduces ``fn`` at 25 other points to ``rtol`` (relative to the
    largest entry) is used.

    Raises
    ------
    ParameterError
        If ``fn`` does not return an ``(n, n)`` finite array or is not a polynomial of
        degree ``<= max_degree`` on ``sigma_range`` (to ``rtol``).
    """
    lo, hi = sigma_range

    def ev(s: float) -> np.ndarray:
        try:
            v = np.asarray(fn(float(s)), dtype=float)
        except ParameterError:
            raise
        except Exception as err:  # user callable
            raise ParameterError(f"{key}: callable failed at sigma={s}: {err}") from None
        v = np.atleast_2d(v)
        if v.shape != (n, n) or not np.all(np.isfinite(v)):
            raise ParameterError(
                f"{key}: callable must return a finite ({n}, {n}) array, got shape {v.shape}"
            )
        return v

    check = np.linspace(lo, hi, 25) + 0.0137 * (hi - lo) * np.sin(np.arange(25))
    check = np.clip(check, lo, hi)
    vals_check = np.array([ev(s) for s in check])
    scale = max(1.0, float(np.max(np.abs(vals_check))))
    for d in range(max_degree + 1):
        k = np.arange(d + 1)
        nodes = 0.5 * (lo + hi) + 0.5 * (hi - lo) * np.cos((2 * k + 1) * np.pi / (2 * d + 2))
        vals = np.array([ev(s) for s in nodes]).reshape(d + 1, n * n)
        V = np.vander(nodes, d + 1, increasing=True)
        coef = np.linalg.solve(V, vals)  # (d + 1, n*n)
        pred = np.vander(check, d + 1, increasing=True) @ coef
        if np.max(np.abs(pred - vals_check.reshape(len(check), n * n))) <= rtol * scale:
            return tuple(coef[i].reshape(n, n) for i in range(d + 1))
    raise ParameterError(
        f"{key}: the callable is not a polynomial of degree <= {max_degree} in sigma on "
        f"[{lo}, {hi}] (to rtol={rtol}); give coefficient matrices instead"
    )


def _as_coeffs(value: MatrixInput, n: int, sigma_range: tuple[float, float], key: str,
               max_degree: int) -> tuple[np.ndarray, ...]:
    if callable(value):
        return polynomial_from_callable(value, n, sigma_range, max_degree, key=key)
    if isinstance(value, np.ndarray) and value.ndim == 2:
        return (value,)
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 2:
        return (arr,)
    if arr.ndim == 3:
        return tuple(arr[k] for k in range(arr.shape[0]))
    raise ParameterError(
        f"{key}: expected an (N, N) array, a sequence of (N, N) coefficient matrices or a "
        f"callable, got an array of shape {arr.shape}"
    )


def structure_from_arrays(
    mass: Any,
    damping: MatrixInput,
    stiffness: MatrixInput,
    A: Any,
    B_tilde: Any,
    *,
    parameter_name: str = "sigma",
    sigma_range: tuple[float, float] = (0.0, 2.0),
    cubic: Any = None,
    dof_names: Sequence[str] = (),
    name: str = "structure",
    m_h: float = 1.0,
    xi_h: float = 1.0,
    mu_range: tuple[float, float] | None = None,
    max_degree: int = 8,
) -> StructureSpec:
    """Build a :class:`StructureSpec` directly from Python objects.

    Parameters
    ----------
    mass : (N, N) array_like
        ``M~``, symmetric positive definite.
    damping, stiffness : array_like or callable
        ``C~(sigma)``, ``K~(sigma)`` as one of: an ``(N, N)`` array (constant), a sequence
        ``(C_0, C_1, ...)`` of ``(N, N)`` coefficient matrices in increasing powers, or a
        callable ``sigma -> (N, N)`` array that is a polynomial in sigma (interpolated by
        :func:`polynomial_from_callable`, rejected if it is not a polynomial).
    A, B_tilde : (N,) array_like
        NES influence vectors.
    parameter_name, sigma_range, cubic, dof_names, name
        As in :class:`~nes_repro.model.PrimaryStructure`.
    m_h, xi_h, mu_range
        Default NES mass, stiffness and mu search interval.
    max_degree : int
        Highest degree tried for callables.

    Returns
    -------
    StructureSpec
    """
    m = np.atleast_2d(np.asarray(mass, dtype=float))
    if m.ndim != 2 or m.shape[0] != m.shape[1]:
        raise ParameterError(f"mass: must be a square matrix, got shape {m.shape}")
    if not np.all(np.isfinite(m)):
        raise ParameterError("mass: has non-finite entries")
    _check_mass(m)
    n = m.shape[0]
    lo, hi = (float(v) for v in sigma_range)
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise ParameterError(f"sigma_range: expected finite lo < hi, got {sigma_range!r}")
    C = _as_coeffs(damping, n, (lo, hi), "damping", max_degree)
    K = _as_coeffs(stiffness, n, (lo, hi), "stiffness", max_degree)
    for key, coeffs in (("damping", C), ("stiffness", K)):
        for c in coeffs:
            if np.shape(c) != (n, n):
                raise ParameterError(
                    f"{key}: coefficient has shape {np.shape(c)}, expected {(n, n)}"
                )
    if mu_range is not None:
        mu_range = check_mu_range(mu_range)
    primary = PrimaryStructure(
        mass=m, damping=C, stiffness=K, cubic=cubic, parameter_name=parameter_name,
        sigma_range=(lo, hi), dof_names=tuple(dof_names), name=name,
    )
    return _make_spec(primary, A, B_tilde, m_h=m_h, xi_h=xi_h, mu_range=mu_range,
                      description="", source="<python>")


def structure_to_dict(spec: StructureSpec) -> dict[str, Any]:
    """Plain-data form of ``spec`` that :func:`parse_structure` reads back.

    Matrix entries are written as coefficient lists (numbers for constant entries).
    """
    p = spec.primary

    def mat(coeffs: Sequence[np.ndarray]) -> list[list[Any]]:
        n = p.n_dof
        out = []
        for i in range(n):
            row = []
            for j in range(n):
                c = _trim(np.array([ck[i, j] for ck in coeffs]))
                row.append(float(c[0]) if c.size == 1 else [float(x) for x in c])
            out.append(row)
        return out

    d: dict[str, Any] = {
        "name": p.name,
        "parameter": {"name": p.parameter_name, "range": [float(v) for v in p.sigma_range]},
        "dofs": list(p.dof_names),
        "mass": [[float(x) for x in row] for row in p.mass],
        "damping": mat(p.damping),
        "stiffness": mat(p.stiffness),
        "nes": {"A": spec.A.tolist(), "B_tilde": spec.B_tilde.tolist(),
                "m_h": spec.m_h, "xi_h": spec.xi_h},
    }
    if spec.description:
        d["description"] = spec.description
    if p.cubic is not None:
        d["cubic"] = [float(x) for x in p.cubic]
    if spec.mu_range is not None:
        d["nes"]["mu_range"] = list(spec.mu_range)
    return d
