"""Exact polynomial expressions in the bifurcation parameter, for structure files.

:func:`parse_polynomial` expands an expression string in ``sigma`` and named constants
(``+ - * / **``, parentheses; division by constants only) into polynomial coefficients
in increasing powers, walking Python's ``ast`` (no ``eval``).
"""

from __future__ import annotations

import ast
import math
from collections.abc import Mapping

import numpy as np

from nes_repro.model.errors import ParameterError

__all__ = [
    "parse_polynomial",
    "trim_coefficients",
    "MAX_DEGREE",
]

#: Highest power of sigma accepted in an entry (guards against ``Theta**1000``).
MAX_DEGREE = 12
#: Longest expression accepted (a structure file's matrix entry; the file itself is bounded).
MAX_EXPRESSION_CHARS = 20_000


# --------------------------------------------------------------------------------------
# Polynomial expressions
# --------------------------------------------------------------------------------------


def trim_coefficients(c: np.ndarray) -> np.ndarray:
    """The polynomial's coefficients (increasing powers) without trailing zeros.

    Parameters
    ----------
    c : array_like
        Coefficients in increasing powers of sigma.

    Returns
    -------
    ndarray
        ``c`` up to its last non-zero coefficient; ``[0.0]`` for the zero polynomial (its
        degree is then 0, never an empty array).
    """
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


#: functions an expression may apply to a constant (never to the parameter: the result would
#: not be a polynomial); textbook structures need them for angles and square roots
FUNCTIONS = {
    "sqrt": math.sqrt,
    "sin": math.sin,
    "cos": math.cos,
    "tan": math.tan,
    "exp": math.exp,
    "log": math.log,
}


def _call_name(node: ast.Call, fail) -> str:
    """The function of :data:`FUNCTIONS` a call names, checked before its argument is read."""
    name = node.func.id if isinstance(node.func, ast.Name) else None
    if name not in FUNCTIONS:
        allowed = ", ".join(sorted(FUNCTIONS))
        raise fail(f"unknown function {ast.unparse(node.func)!r} (allowed, on constants only: {allowed})")
    if len(node.args) != 1 or node.keywords:
        raise fail(f"{name}() takes one argument")
    return name


def _apply_call(name: str, arg: np.ndarray, parameter: str, fail) -> np.ndarray:
    """A function of :data:`FUNCTIONS` applied to a constant sub-expression."""
    arg = trim_coefficients(arg)
    if arg.size > 1:
        raise fail(f"{name}() of an expression in {parameter} is not a polynomial")
    try:
        return np.array([FUNCTIONS[name](float(arg[0]))])
    except (ValueError, OverflowError) as err:
        raise fail(f"{name}({float(arg[0])!r}): {err}") from None


def _children(node: ast.AST, fail) -> list[ast.AST] | None:
    """The operands of an operation node; ``None`` for a leaf (a number or a name)."""
    if isinstance(node, (ast.Constant, ast.Name)):
        return None
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        return [node.operand]
    if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow)):
        return [node.left, node.right]
    if isinstance(node, ast.Call):
        _call_name(node, fail)
        return [node.args[0]]
    raise fail(f"unsupported syntax {type(node).__name__}")


def _evaluate(root: ast.AST, leaf, combine, fail) -> np.ndarray:
    """Post-order evaluation of an expression tree with an explicit stack: a user's
    expression, however long (a sum of a thousand terms is a tree a thousand deep), never
    recurses."""
    stack: list[tuple[ast.AST, bool]] = [(root, False)]
    values: list[np.ndarray] = []
    while stack:
        node, ready = stack.pop()
        children = _children(node, fail)
        if children is None:
            values.append(leaf(node))
        elif ready:
            args = values[len(values) - len(children) :]
            del values[len(values) - len(children) :]
            values.append(combine(node, args))
        else:
            stack.append((node, True))
            stack.extend((c, False) for c in reversed(children))
    return values[0]


def parse_polynomial(
    expr: str,
    parameter: str,
    constants: Mapping[str, float] | None = None,
    where: str = "expression",
) -> np.ndarray:
    """Expand an expression string into polynomial coefficients in increasing powers.

    Parameters
    ----------
    expr : str
        E.g. ``"r_phi**2 - eta*gamma*Theta**2"``.  Allowed: numbers, the parameter name,
        the constants, ``pi``, ``+ - * / **``, parentheses and the functions of
        :data:`FUNCTIONS` applied to constant sub-expressions (``k*cos(alpha)**2``).
        Powers must be integers in ``[0, MAX_DEGREE]``; division only by a constant.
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

    shown = repr(expr) if len(expr) <= 80 else f"{expr[:60]!r}... ({len(expr)} characters)"

    def fail(why: str) -> ParameterError:
        return ParameterError(f"{where}: {why} in expression {shown}")

    if "^" in text:
        raise fail("'^' is not a power operator (use **)")
    if len(text) > MAX_EXPRESSION_CHARS:
        raise fail(f"{len(text)} characters is over the {MAX_EXPRESSION_CHARS} an expression may have")
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError:
        raise fail("syntax error") from None
    except (RecursionError, MemoryError):  # the parser's own limit on nesting
        raise fail("too deeply nested") from None

    def leaf(node: ast.AST) -> np.ndarray:
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
                raise fail(f"unsupported constant {node.value!r}")
            return np.array([float(node.value)])
        if node.id == parameter:
            return np.array([0.0, 1.0])
        if node.id in consts:
            return np.array([float(consts[node.id])])
        if node.id == "pi":
            return np.array([math.pi])
        known = ", ".join([parameter, *sorted(consts)])
        raise fail(f"unknown name {node.id!r} (known: {known})")

    def combine(node: ast.AST, args: list[np.ndarray]) -> np.ndarray:
        if isinstance(node, ast.UnaryOp):
            return -args[0] if isinstance(node.op, ast.USub) else args[0]
        if isinstance(node, ast.Call):
            return _apply_call(node.func.id, args[0], parameter, fail)
        lhs, rhs = args
        if isinstance(node.op, ast.Add):
            return _padd(lhs, rhs)
        if isinstance(node.op, ast.Sub):
            return _padd(lhs, rhs, -1.0)
        if isinstance(node.op, ast.Mult):
            return _pmul(lhs, rhs)
        if isinstance(node.op, ast.Div):
            r = trim_coefficients(rhs)
            if r.size > 1:
                raise fail(f"division by a polynomial in {parameter}")
            if r[0] == 0.0:
                raise fail("division by zero")
            return lhs / r[0]
        e = trim_coefficients(rhs)  # ast.Pow
        if e.size > 1:
            raise fail(f"exponent depends on {parameter}")
        k = e[0]
        if not (float(k).is_integer() and 0 <= k <= MAX_DEGREE):
            raise fail(f"exponent {k!r} is not an integer in [0, {MAX_DEGREE}]")
        out = np.array([1.0])
        for _ in range(int(k)):
            out = _pmul(out, lhs)
        return out

    def walk(tree: ast.Expression) -> np.ndarray:
        return _evaluate(tree.body, leaf, combine, fail)

    coeffs = trim_coefficients(walk(tree))
    if not np.all(np.isfinite(coeffs)):
        raise fail("non-finite coefficient")
    if coeffs.size - 1 > MAX_DEGREE:
        raise fail(f"degree {coeffs.size - 1} exceeds {MAX_DEGREE}")
    return coeffs
