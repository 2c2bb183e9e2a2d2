# Shared definitions: config validation, figure list, library sources per stage.
import json
import os
from pathlib import Path

from snakemake.utils import validate

# Jobs run side by side (--cores 2, or on a cluster); the engine's numba kernels are
# parallel over a batch, so give each job one thread unless the user says otherwise.
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

validate(config, schema="../schemas/config.schema.yaml")

FIGURES = [
    "fig01_critical_manifold",
    "fig02_normal_form",
    "fig03_wing_sketch",
    "fig04_full_system_regimes",
    "fig05_slow_flow_scaling_law",
    "fig06_mitigation_limits",
    "fig07_theta_vs_rho",
    "fig08_optimal_damping",
]

PKG = "src/nes_repro"
# Library modules each stage depends on: editing a formula reruns what uses it.
def _src(*subpackages):
    return sorted(str(p) for sub in subpackages for p in Path(PKG, sub).glob("*.py"))


# Library sources each stage depends on (whole layers): editing a formula reruns what uses it.
CORE_SRC = [f"{PKG}/__init__.py", f"{PKG}/_atomic.py"] + _src("model", "theory", "pipeline")
ENGINE_SRC = CORE_SRC + _src("simulate")
CLAIMS_SRC = ENGINE_SRC + _src("claims")
STYLE_SRC = [f"{PKG}/figures/__init__.py", f"{PKG}/figures/_style.py"]


def fig_src(name):
    return [f"{PKG}/figures/{name}.py"] + STYLE_SRC


def eps_tag(e):
    return f"{float(e):g}"


SWEEP_FILES = [
    f"results/sweeps/limits_{system}_eps{eps_tag(e)}.nc"
    for system in config["fig06"]["systems"]
    for e in config["fig06"]["eps"]
]


def cfg_of(*sections):
    """The config sections a rule reads, as a params value: editing them reruns the rule."""
    return json.dumps({s: config[s] for s in sections}, sort_keys=True)
