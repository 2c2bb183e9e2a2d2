"""The atlas target: its own config section, one job per (system, eps), not part of `all`."""

import re
import shutil
import subprocess
from pathlib import Path

import pytest
import yaml

from nes_repro.figures import ATLAS_FIGURES, FIGURES, REGISTRY

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = shutil.which("snakemake")
needs_snakemake = pytest.mark.skipif(SNAKEMAKE is None, reason="snakemake not installed")


def _jobs(*args):
    res = subprocess.run(
        [SNAKEMAKE, "-n", "--forceall", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=180,
    )
    assert res.returncode == 0, res.stderr[-2000:]
    return res.stdout + res.stderr


def _count(out, rule):
    m = re.search(rf"^{rule}\s+(\d+)", out, flags=re.M)
    return int(m.group(1)) if m else 0


def test_atlas_grid_covers_the_stated_range():
    from nes_repro.model.structure import MU_MAX
    from nes_repro.pipeline.atlas import atlas_eps_grid, atlas_mu_grid

    a = yaml.safe_load((ROOT / "config/config.yaml").read_text())["atlas"]
    eps = atlas_eps_grid(a["eps_min"], a["eps_max"], a["n_eps"])
    mu = atlas_mu_grid(a["mu_min"], a["n_mu"], a["mu_margin"])
    assert eps.size >= 24 and eps.min() >= 5e-4 and eps.max() <= 0.2
    assert mu.size >= 20 and mu.min() >= 0.05 and mu.max() < MU_MAX
    assert set(a["systems"]) == {"slow", "full"}


@needs_snakemake
def test_atlas_dag_one_job_per_system_and_eps():
    a = yaml.safe_load((ROOT / "config/config.yaml").read_text())["atlas"]
    out = _jobs("atlas")
    assert _count(out, "atlas_chunk") == len(a["systems"]) * a["n_eps"]
    for rule in ("atlas_merge", "atlas_claims"):
        assert _count(out, rule) == 1, rule
    assert _count(out, "figure") == len(ATLAS_FIGURES)
    assert _count(out, "limit_sweep") == 0 and _count(out, "claims") == 0


@needs_snakemake
def test_all_does_not_build_the_atlas_and_quick_is_small():
    out = _jobs()
    assert _count(out, "atlas_chunk") == 0 and _count(out, "figure") == len(FIGURES)
    q = yaml.safe_load((ROOT / "config/quick.yaml").read_text())["atlas"]
    out = _jobs("--profile", "profiles/quick", "atlas")
    assert _count(out, "atlas_chunk") == 2 * q["n_eps"] < 24


def test_every_figure_of_the_registry_is_a_target_of_all_or_of_atlas():
    snakefile = (ROOT / "Snakefile").read_text()
    atlas = (ROOT / "workflow/rules/atlas.smk").read_text()
    assert 'expand("figures/{fig}.pdf", fig=FIGURES)' in snakefile
    assert 'f"docs/figures/{f}.png" for f in ATLAS_FIGURES' in atlas
    assert set(FIGURES) | set(ATLAS_FIGURES) == {f.name for f in REGISTRY}
