"""Structure files: the shipped examples, expressions, the Python API and error messages."""

from __future__ import annotations

import copy
import pathlib
import time

import numpy as np
import pytest
import yaml

from nes_repro.model.errors import ParameterError
from nes_repro.model.polynomial import parse_polynomial
from nes_repro.model.structure_arrays import (
    polynomial_from_callable,
    structure_from_arrays,
)
from nes_repro.model.structure_file import (
    load_structure,
    parse_structure,
    structure_schema,
)
from nes_repro.model.structure_spec import structure_to_dict
from nes_repro.model.wing import wing_nes
from nes_repro.theory.reduction import hopf_point, reduce_system

SYSTEMS = pathlib.Path(__file__).resolve().parents[1] / "config" / "systems"
WING_YAML = SYSTEMS / "wing.yaml"


@pytest.fixture(scope="module")
def wing_dict():
    with open(WING_YAML, encoding="utf-8") as fh:
        return yaml.safe_load(fh)


def write(tmp_path, data, name="s.yaml"):
    p = tmp_path / name
    p.write_text(data if isinstance(data, str) else yaml.safe_dump(data), encoding="utf-8")
    return p


# --------------------------------------------------------------------------------------
# the paper's wing
# --------------------------------------------------------------------------------------


def test_wing_yaml_reproduces_wing_primary(wing):
    spec = load_structure(WING_YAML)
    p = spec.primary
    assert p.parameter_name == "Theta" and p.dof_names == ("x", "phi")
    assert p.sigma_range == wing.sigma_range
    np.testing.assert_array_equal(p.mass, wing.mass)
    for theta in (0.0, 0.5, 0.933, 1.7):
        np.testing.assert_allclose(p.damping_matrix(theta), wing.damping_matrix(theta), rtol=0, atol=1e-15)
        np.testing.assert_allclose(
            p.stiffness_matrix(theta), wing.stiffness_matrix(theta), rtol=0, atol=1e-15
        )
    ref_nes = wing_nes(0.005, 0.25)
    np.testing.assert_array_equal(spec.A, ref_nes.A)
    np.testing.assert_array_equal(spec.B_tilde, ref_nes.B_tilde)
    assert (spec.m_h, spec.xi_h) == (1.0, 5.0)


def test_wing_yaml_gives_the_core_numbers(wing, wing_red):
    spec = load_structure(WING_YAML)
    th = hopf_point(spec.primary)
    red = reduce_system(spec.primary, spec.nes(0.005, 0.25), th)
    assert abs(th - wing_red.sigma_hopf) < 1e-12
    assert abs(red.omega - wing_red.omega) < 1e-12
    assert abs(red.a - wing_red.a) < 1e-12 and abs(red.b - wing_red.b) < 1e-12
    # the core issue's numbers
    assert th == pytest.approx(0.933046, abs=5e-7)
    assert red.omega == pytest.approx(0.829361, abs=5e-7)
    assert red.a.real == pytest.approx(0.052984, abs=5e-7)
    assert red.a.imag == pytest.approx(1.251766, abs=5e-7)


@pytest.mark.parametrize("name", sorted(p.stem for p in SYSTEMS.glob("*.yaml")))
def test_shipped_systems_load_and_round_trip(name):
    spec = load_structure(SYSTEMS / f"{name}.yaml")
    assert spec.name == name and spec.description
    back = parse_structure(structure_to_dict(spec))
    p, q = spec.primary, back.primary
    np.testing.assert_array_equal(p.mass, q.mass)
    for s in np.linspace(*p.sigma_range, 5):
        np.testing.assert_array_equal(p.damping_matrix(s), q.damping_matrix(s))
        np.testing.assert_array_equal(p.stiffness_matrix(s), q.stiffness_matrix(s))
    np.testing.assert_array_equal(back.A, spec.A)
    np.testing.assert_array_equal(back.B_tilde, spec.B_tilde)
    assert (back.m_h, back.xi_h) == (spec.m_h, spec.xi_h)


def test_chain3_has_three_dofs_and_a_hopf_point():
    spec = load_structure(SYSTEMS / "chain3.yaml")
    assert spec.primary.n_dof == 3
    # K~(P) = K_s - P (I - 1 e_3^T): the follower-force matrix is not symmetric
    K1 = spec.primary.stiffness[1]
    np.testing.assert_array_equal(K1, [[-1, 0, 1], [0, -1, 1], [0, 0, 0]])
    assert 0.0 < hopf_point(spec.primary) < 1.5


def test_schema_is_packaged_and_strict():
    schema = structure_schema()
    assert schema["additionalProperties"] is False
    assert set(schema["required"]) == {"parameter", "mass", "damping", "stiffness", "nes"}


# --------------------------------------------------------------------------------------
# expressions and coefficient lists
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "expr, expected",
    [
        ("r_phi**2 - eta*gamma*Theta**2", [0.25, 0.0, -0.4 * 0.2]),
        ("(1 + Theta)**2 / 2", [0.5, 1.0, 0.5]),
        ("-(Theta - 2)*(Theta + 2)", [4.0, 0.0, -1.0]),
        ("3", [3.0]),
        ("Theta - Theta", [0.0]),
        ("1e-3*Theta", [0.0, 1e-3]),
        ("cos(pi/3)*Theta + sqrt(eta*10)", [2.0, 0.5]),
        ("Theta*sin(gamma)**2 + exp(0) - log(1)", [1.0, np.sin(0.2) ** 2]),
    ],
)
def test_parse_polynomial(expr, expected):
    c = parse_polynomial(expr, "Theta", {"r_phi": 0.5, "eta": 0.4, "gamma": 0.2})
    np.testing.assert_allclose(c, expected, rtol=0, atol=1e-15)


@pytest.mark.parametrize(
    "expr, needle",
    [
        ("Theta^2", "use **"),
        ("sin(Theta)", "sin() of an expression in Theta is not a polynomial"),
        ("__import__('os').system('true')", "unknown function"),
        ("np.cos(1)", "unknown function 'np.cos'"),
        ("sqrt(-gamma)", "math domain error"),
        ("cos(1, 2)", "cos() takes one argument"),
        ("1/Theta", "division by a polynomial"),
        ("Theta**0.5", "not an integer"),
        ("Theta**Theta", "exponent depends"),
        ("2*gamma_x", "unknown name 'gamma_x'"),
        ("1 +", "syntax error"),
        ("1/0", "division by zero"),
        ("Theta**20", "not an integer in [0, 12]"),
        ("True", "unsupported constant"),
    ],
)
def test_parse_polynomial_rejects(expr, needle):
    with pytest.raises(ParameterError) as exc:
        parse_polynomial(expr, "Theta", {"gamma": 0.2}, where="damping[0][1]")
    msg = str(exc.value)
    assert needle in msg and "damping[0][1]" in msg and "\n" not in msg


def test_coefficient_lists_and_numbers_are_equivalent_to_expressions(tmp_path, wing_dict):
    d = copy.deepcopy(wing_dict)
    d["damping"] = [[[0.01, 0.2], 0], [[0, -0.4 * 0.2], 0.01]]
    d["stiffness"] = [[0.25, [0, 0, 0.2]], [0, [0.25, 0, -0.4 * 0.2]]]
    d["mass"] = [[1, 0.2], [0.2, 0.25]]
    a = load_structure(write(tmp_path, d)).primary
    b = load_structure(WING_YAML).primary
    for k in range(2):
        np.testing.assert_array_equal(a.damping[k], b.damping[k])
    for k in range(3):
        np.testing.assert_array_equal(a.stiffness[k], b.stiffness[k])


def test_yaml12_floats_without_dot(tmp_path, wing_dict):
    text = WING_YAML.read_text().replace("zeta_x: 0.01", "zeta_x: 1e-2")
    spec = load_structure(write(tmp_path, text))
    assert spec.primary.damping[0][0, 0] == 0.01


# --------------------------------------------------------------------------------------
# Python API
# --------------------------------------------------------------------------------------


def test_structure_from_arrays_with_callables_reproduces_the_wing(wing):
    p = wing
    spec = structure_from_arrays(
        p.mass,
        lambda th: p.damping_matrix(th),
        lambda th: p.stiffness_matrix(th),
        [1.0, 0.8],
        [1.0, 0.8],
        parameter_name="Theta",
        sigma_range=(0.0, 2.0),
        name="wing_cb",
    )
    assert len(spec.primary.damping) == 2 and len(spec.primary.stiffness) == 3
    for k, c in enumerate(spec.primary.stiffness):
        np.testing.assert_allclose(c, p.stiffness[k], rtol=0, atol=1e-12)
    assert abs(hopf_point(spec.primary) - hopf_point(p)) < 1e-10


def test_structure_from_arrays_with_coefficients_is_exact(wing):
    spec = structure_from_arrays(
        wing.mass, wing.damping, wing.stiffness, [1, 0.8], [1, 0.8], parameter_name="Theta"
    )
    assert hopf_point(spec.primary) == hopf_point(wing)


def test_non_polynomial_callable_is_rejected():
    with pytest.raises(ParameterError, match="stiffness: the callable is not a polynomial"):
        structure_from_arrays(np.eye(1), np.zeros((1, 1)), lambda s: [[np.exp(s)]], [1], [1])


def test_callable_with_wrong_shape_is_rejected():
    with pytest.raises(ParameterError, match=r"damping: callable must return a finite \(2, 2\)"):
        polynomial_from_callable(lambda s: np.eye(3), 2, (0.0, 1.0), key="damping")


# --------------------------------------------------------------------------------------
# bad files: one-line ParameterError naming the key (and the file)
# --------------------------------------------------------------------------------------


def _set(d, path, value):
    *head, last = path
    for k in head:
        d = d[k]
    if value is _DELETE:
        del d[last]
    else:
        d[last] = value


_DELETE = object()

BAD = [
    (("colour",), "red", ["unknown key 'colour'", "at the top level"]),
    (("nes", "damping"), 0.3, ["unknown key 'damping'", "nes"]),
    (("parameter", "unit"), "m/s", ["unknown key 'unit'", "parameter"]),
    (("mass",), _DELETE, ["missing required key 'mass'"]),
    (("nes", "A"), _DELETE, ["missing required key 'A'", "nes"]),
    (("damping", 0), [0.01], ["damping[0]", "1 entries, expected 2"]),
    (("stiffness",), [[1, 0], [0, 1], [0, 0]], ["stiffness", "3 rows, expected 2"]),
    (("nes", "A"), [1, 0.8, 0], ["nes.A", "3 entries, expected 2"]),
    (("nes", "B_tilde"), [0, 0], ["nes.B_tilde", "not attached"]),
    (("mass", 0, 1), 0.3, ["mass", "symmetric", "mass[0][1]=0.3"]),
    (("mass",), [[1, 2], [2, 1]], ["mass", "positive definite"]),
    (("mass", 0, 0), "1 + Theta", ["mass", "must not depend on Theta"]),
    (("nes", "m_h"), -1, ["nes.m_h", "> 0", "-1"]),
    (("nes", "xi_h"), 0, ["nes.xi_h", "> 0"]),
    (("nes", "mu_range"), [0.1, 0.7], ["nes.mu_range", "1/sqrt(3)"]),
    (("parameter", "range"), [2.0, 0.0], ["parameter.range", "lo < hi"]),
    (("parameter", "range"), [0, 1, 2], ["parameter.range", "expected [lo, hi]"]),
    (("parameter", "name"), "2x", ["parameter.name", "'2x'"]),
    (("damping", 1, 0), True, ["damping[1][0]", "True"]),
    (("damping", 1, 0), {"a": 1}, ["damping[1][0]"]),
    (("damping", 1, 0), "-eta*gama*Theta", ["damping[1][0]", "unknown name 'gama'"]),
    (("stiffness", 0, 1), [0, 0, "x"], ["stiffness[0][1]"]),
    (("dofs",), ["x"], ["dofs", "1 names, expected 2"]),
    (("cubic",), [1, 2, 3], ["cubic", "3 entries, expected 2"]),
    (("constants", "Theta"), 1.0, ["constants.Theta", "parameter name"]),
    (("constants", "gamma"), "0.2*Theta", ["constants.gamma", "must not depend on Theta"]),
    (("constants", "gamma"), "0.2*later", ["constants.gamma", "later"]),
    (("nes", "B_tilde"), [1, 0.5], ["nes.B_tilde", "nes.coupling: non-lagrangian"]),
    (("nes", "coupling"), "magnetic", ["nes.coupling", "magnetic"]),
    (("placement",), {"delta": {"range": [0, 1]}}, ["placement.delta", "-0.8", "outside"]),
    (("placement",), {"offset": {"range": [0, 1]}}, ["placement.offset", "not a constant"]),
]


@pytest.mark.parametrize("path, value, needles", BAD, ids=[".".join(map(str, b[0])) for b in BAD])
def test_bad_structure_file_names_the_key(tmp_path, wing_dict, path, value, needles):
    d = copy.deepcopy(wing_dict)
    _set(d, path, value)
    f = write(tmp_path, d)
    with pytest.raises(ParameterError) as exc:
        load_structure(f)
    msg = str(exc.value)
    assert "\n" not in msg
    assert str(f) in msg
    for n in needles:
        assert n in msg, msg


def test_invalid_yaml_gives_line(tmp_path):
    f = write(tmp_path, "name: x\nmass: [[1, 0]\n")
    with pytest.raises(ParameterError, match=r"invalid YAML \(line \d+, column \d+\)"):
        load_structure(f)


def test_duplicate_key_is_an_error(tmp_path):
    text = WING_YAML.read_text() + "\nmass: [[1, 0], [0, 1]]\n"
    with pytest.raises(ParameterError, match="duplicate key 'mass'"):
        load_structure(write(tmp_path, text))


def test_missing_file_and_non_mapping(tmp_path):
    with pytest.raises(ParameterError, match="cannot read structure file"):
        load_structure(tmp_path / "nope.yaml")
    with pytest.raises(ParameterError, match="expected a mapping"):
        load_structure(write(tmp_path, "- 1\n- 2\n"))


def test_yaml_aliases_are_refused_at_once(tmp_path):
    # nested aliases that would expand to gigabytes ("billion laughs")
    lines = ["a: &a [x, x, x, x, x, x, x, x, x]"]
    for k in range(1, 9):
        lines.append(f"{chr(97 + k)}: &{chr(97 + k)} [" + ", ".join([f"*{chr(96 + k)}"] * 9) + "]")
    f = tmp_path / "bomb.yaml"
    f.write_text("\n".join(lines) + "\n")
    t0 = time.perf_counter()
    with pytest.raises(ParameterError) as exc:
        load_structure(f)
    assert time.perf_counter() - t0 < 0.5
    msg = str(exc.value)
    assert "\n" not in msg and "anchor" in msg and "line 1" in msg


def test_oversized_structure_file_is_refused_before_parsing(tmp_path):
    f = tmp_path / "big.yaml"
    f.write_text("# " + "x" * 2_000_000 + "\n")
    t0 = time.perf_counter()
    with pytest.raises(ParameterError, match="2000003 bytes is over the 1000000"):
        load_structure(f)
    assert time.perf_counter() - t0 < 0.5


def test_constants_may_be_expressions_of_earlier_constants(tmp_path, wing_dict):
    d = copy.deepcopy(wing_dict)
    d["constants"] = {"l": "1/3", "two_l": "2*l", **d["constants"]}
    spec = load_structure(write(tmp_path, d))
    assert spec.constants["l"] == pytest.approx(1 / 3, rel=1e-15)
    assert spec.constants["two_l"] == pytest.approx(2 / 3, rel=1e-15)


def test_non_lagrangian_attachment_is_declared_and_kept(tmp_path, wing_dict):
    d = copy.deepcopy(wing_dict)
    d["nes"]["B_tilde"] = [1, 0.5]
    d["nes"]["coupling"] = "non-lagrangian"
    spec = load_structure(write(tmp_path, d))
    assert spec.coupling == "non-lagrangian"
    assert load_structure("config/systems/wing.yaml").coupling == "lagrangian"


def test_placement_parameter_rebuilds_the_attachment():
    from nes_repro.model.structure_file import with_constants

    spec = load_structure("config/systems/wing.yaml")
    assert dict(spec.placement["delta"]) == {
        "range": (-1.5, 1.5),
        "description": spec.placement["delta"]["description"],
    }
    moved = with_constants(spec, {"delta": 1.0})
    assert moved.A.tolist() == [1.0, -1.0] and moved.B_tilde.tolist() == [1.0, -1.0]
    assert spec.A.tolist() == [1.0, 0.8]


def test_ziegler_pendulum_hopf_point_is_the_routh_hurwitz_closed_form():
    from nes_repro.theory.reduction import hopf_point

    spec = load_structure("config/systems/ziegler.yaml")
    c = spec.constants["c_h"]
    assert hopf_point(spec.primary) == pytest.approx((41 + 14 * c**2) / 28, rel=1e-10)


def test_hoffmann_friction_model_flutters_where_the_closed_form_says():
    # M = I, C = c I: lambda = j omega needs kappa = omega^2 - j c omega for an eigenvalue
    # kappa of K~(mu_f), i.e. omega^2 = (k11 + k22)/2 and
    # mu_f = (k12 + ((k11 - k22)^2 + 4 c^2 omega^2) / (4 k21)) / kn
    spec = load_structure(SYSTEMS / "hoffmann.yaml")
    k = spec.constants
    w2 = (k["k11"] + k["k22"]) / 2
    mu_f = (k["k12"] + ((k["k11"] - k["k22"]) ** 2 + 4 * k["c"] ** 2 * w2) / (4 * k["k21"])) / k["kn"]
    red = reduce_system(spec.primary, spec.nes(0.005, 0.1))
    assert red.sigma_hopf == pytest.approx(mu_f, abs=1e-9)
    assert red.omega == pytest.approx(np.sqrt(w2), abs=1e-9)


def test_hoffmann_mode_coupling_fails_the_single_mode_premise():
    from nes_repro.design import design_structure

    out = design_structure(load_structure(SYSTEMS / "hoffmann.yaml"), 0.005, optimise="theory")
    assert out.paper_mechanism is False
    assert "single-mode reduction's premise fails" in out.paper_mechanism_reason


@pytest.mark.parametrize(
    "expr",
    [
        "+".join(["0.001*Theta"] * 1500),  # a sum: a tree 1500 deep, evaluated without recursion
        "*".join(["1.0"] * 1200) + " * Theta",
        "-" * 400 + "Theta",
    ],
)
def test_long_expressions_are_evaluated_without_recursion(expr):
    from nes_repro.model.polynomial import parse_polynomial

    c = parse_polynomial(expr, "Theta")
    assert c.size == 2 and c[0] == 0.0
    assert abs(c[1]) == pytest.approx(1.5 if expr.startswith("0.001") else 1.0)


@pytest.mark.parametrize(
    "expr", ["-" * 5000 + "Theta", "(" * 250 + "Theta" + ")" * 250, "Theta + " * 4000 + "1"]
)
def test_too_deep_or_too_long_expressions_are_one_line_refusals(expr):
    from nes_repro.model.polynomial import parse_polynomial

    with pytest.raises(ParameterError) as err:
        parse_polynomial(expr, "Theta", where="stiffness[0][0]")
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith("stiffness[0][0]: ") and len(msg) < 300


def _fifo(tmp_path):
    import os

    p = tmp_path / "pipe.yaml"
    os.mkfifo(p)
    return p


@pytest.mark.parametrize(
    ("make", "expected"),
    [
        (_fifo, "not a regular file"),  # opening a FIFO to read would wait for a writer forever
        (lambda tmp: pathlib.Path("/dev/null"), "not a regular file"),
        (lambda tmp: tmp, "is a directory"),
        (lambda tmp: _write(tmp, "\ufeffname: x\n".encode("utf-16")), "UTF-16 text, not UTF-8"),
        (lambda tmp: _write(tmp, b"name: caf\xe9\n"), "not UTF-8 text (byte 0xe9 at offset 9)"),
    ],
)
def test_a_structure_file_that_is_not_regular_utf8_text_is_one_line(tmp_path, make, expected):
    from nes_repro.model.structure_file import load_structure

    with pytest.raises(ParameterError) as err:
        load_structure(make(tmp_path))
    assert expected in str(err.value) and "\n" not in str(err.value)


def _write(tmp, data: bytes):
    p = tmp / "s.yaml"
    p.write_bytes(data)
    return p
