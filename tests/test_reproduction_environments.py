"""The numerical environments of the reproduction check: one definition, said in the README."""

import importlib.util
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _environments() -> dict:
    spec = importlib.util.spec_from_file_location(
        "envs", ROOT / "benchmarks" / "reproduction_environments.py"
    )
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod.ENVIRONMENTS


def test_the_ci_build_runs_in_the_ci_environment_and_not_in_the_publishing_one():
    envs = _environments()
    m = re.search(r"^ci_env=\(([^)]*)\)", (ROOT / "scripts" / "test.sh").read_text(), re.M)
    ci = dict(x.split("=", 1) for x in m.group(1).split())
    assert ci == envs["ci"]
    assert all(envs["publish"].get(k) != v for k, v in ci.items())  # every variable differs


def test_the_readme_names_both_environments():
    text = (ROOT / "README.md").read_text()
    for name in ("publish", "ci"):
        words = " ".join(f"{k}={v}" for k, v in _environments()[name].items())
        assert f"`{words}`" in text, words
