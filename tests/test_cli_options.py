"""Command-line options generated from the fields of a settings dataclass (``cli.options``)."""

from __future__ import annotations

import argparse
from dataclasses import dataclass, field, fields

import pytest

from nes_repro.cli.limit import LIMIT_OPTIONS
from nes_repro.cli.main import build_parser
from nes_repro.cli.options import add_field_options, flag_of, settings_from_options
from nes_repro.model.errors import ParameterError
from nes_repro.simulate.limit_search import LimitSettings


@pytest.mark.parametrize("system", ["slow", "full"])
def test_limit_options_are_the_settings_fields_with_their_defaults(system):
    parser = build_parser()
    args = parser.parse_args(["limit", system])
    d = LimitSettings.for_system(system)
    for name in LIMIT_OPTIONS:
        if name == "variant" and system == "full":
            assert not hasattr(args, name)  # the slow flow's only
            continue
        expected = None if name in ("dt", "r0") else getattr(d, name)  # resolved per structure
        assert getattr(args, name) == expected, name
    # every field with command-line help is an option of the slow flow
    helped = {f.name for f in fields(LimitSettings) if "help" in f.metadata}
    assert helped == set(LIMIT_OPTIONS)


def test_options_parse_by_the_field_type_and_name_the_flag_in_errors():
    p = argparse.ArgumentParser()
    add_field_options(p, LimitSettings(), ("n_scan", "rtol", "rho_min", "variant"))
    args = p.parse_args(["--n-scan", "5", "--rtol", "2e-3", "--variant", "complex"])
    assert (args.n_scan, args.rtol, args.rho_min, args.variant) == (5, 2e-3, None, "complex")
    st = settings_from_options(LimitSettings(), args, ("n_scan", "rtol", "rho_min", "variant"))
    assert (st.n_scan, st.rtol, st.rho_min, st.variant) == (5, 2e-3, None, "complex")
    for argv, needle in (
        (["--n-scan", "2"], "--n-scan must be >= 3, got 2"),
        (["--rtol", "0.5"], "--rtol must be < 0.1"),
        (["--rho-min", "nan"], "--rho-min must be finite"),
    ):
        with pytest.raises(ParameterError, match=needle):
            settings_from_options(LimitSettings(), p.parse_args(argv), ("n_scan", "rtol", "rho_min"))
    with pytest.raises(SystemExit):
        p.parse_args(["--n-scan", "2.5"])  # an integer field takes an integer


def test_a_field_without_help_or_type_is_refused():
    @dataclass(frozen=True)
    class S:
        quiet: float = 1.0
        flag: bool = field(default=False, metadata={"help": "a flag"})

    assert flag_of("points_per_round") == "--points-per-round"
    with pytest.raises(TypeError, match="no command-line help"):
        add_field_options(argparse.ArgumentParser(), S(), ("quiet",))
    with pytest.raises(TypeError, match="no command-line type"):
        add_field_options(argparse.ArgumentParser(), S(), ("flag",))
