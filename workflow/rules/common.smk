# Shared definitions: config validation and work budget, console output, the figures
# (nes_repro.figures.REGISTRY), library sources per stage.
import logging
import os
import sys
from pathlib import Path

import yaml
from snakemake.exceptions import WorkflowError

from nes_repro.figures import ATLAS_FIGURES, FIGURES, REGISTRY, SWEEPS, figure_spec
from nes_repro.model.errors import ParameterError
from nes_repro.pipeline.budget import check_budget, pipeline_work
from nes_repro.pipeline.config import pick
from nes_repro.pipeline.settings import search_settings, validate_config

# Jobs run side by side (--cores 2, or on a cluster); the engine's numba kernels are
# parallel over a batch, so give each job one thread unless the user says otherwise.
os.environ.setdefault("NUMBA_NUM_THREADS", "1")


def refuse(exc):
    """Stop before any job starts: the cause alone on the first line of the output."""
    print(f"nes-repro: {exc}", file=sys.stderr)
    raise WorkflowError("configuration refused (the line above says why)")


class _Quiet(logging.Filter):
    """Console only: drop the per-job chatter (rule blocks with their input lists, job
    starts and finishes, scheduler notes); keep progress, warnings and errors. The log
    file under .snakemake/log/ keeps everything; NES_REPRO_VERBOSE=1 shows it all."""

    DROP_EVENTS = {"job_info", "job_started", "job_finished", "resources_info", "shellcmd"}
    DROP_TEXT = ("Select jobs to execute", "Using shell:", "Assuming unrestricted shared")

    def filter(self, record):
        event = getattr(getattr(record, "event", None), "value", None)
        if event in self.DROP_EVENTS:
            return record.levelno >= logging.WARNING
        return not (record.levelno < logging.WARNING and str(record.msg).startswith(self.DROP_TEXT))


if not os.environ.get("NES_REPRO_VERBOSE"):
    from snakemake.logging import logger as _logger

    for _handler in _logger.handlers:
        if isinstance(_handler, logging.StreamHandler) and not isinstance(_handler, logging.FileHandler):
            _handler.addFilter(_Quiet())

try:
    validate_config(config, yaml.safe_load(Path(workflow.basedir, "workflow/schemas/config.schema.yaml").read_text()))
except ParameterError as exc:
    refuse(exc)


PKG = "src/nes_repro"


def code(script):
    """The library files workflow/scripts/<script>.py runs: the closure of its imports
    (nes_repro._sources), so that an edit reruns exactly the jobs whose code it changes."""
    from nes_repro._sources import source_closure

    return source_closure([REPO / "workflow" / "scripts" / f"{script}.py"], REPO / "src")


def repo_relative(path):
    """``path`` relative to the repository when inside it (a config file named two ways is one);
    a relative path is taken from the repository, where Snakemake is started."""
    p = Path(path)
    full = (p if p.is_absolute() else REPO / p).resolve()
    return full.relative_to(REPO.resolve()).as_posix() if full.is_relative_to(REPO.resolve()) else str(path)


def eps_tag(e):
    return f"{float(e):g}"


SWEEP_FILES = [
    f"results/sweeps/limits_{system}_eps{eps_tag(e)}.nc"
    for system in config["fig06"]["systems"]
    for e in config["fig06"]["eps"]
]


def cfg_of(*keys):
    """The config keys a rule reads (sections or dotted paths), as its params value: editing
    one of them reruns the rule, editing anything else does not. Scripts read only this
    (nes_repro.pipeline.job.rule_config), so a key missing here fails the job by name."""
    return pick(config, *keys)


def _hopf_omega():
    from nes_repro.pipeline.config import wing_from_config
    from nes_repro.theory.reduction import critical_eigenpair, hopf_point

    primary = wing_from_config(config)
    return critical_eigenpair(primary, hopf_point(primary))[0].imag


def _cores():
    return workflow.cores if isinstance(workflow.cores, int) else 1


HOPF_OMEGA = _hopf_omega()


def work_priority(seconds):
    """A job's priority: its estimated CPU milliseconds (at least 1), from the work estimate
    of nes_repro.pipeline.budget (the cost model of nes_repro.simulate.cost), so that the
    scheduler starts the longest jobs first and they do not end the build on one core (the
    jobs that do not simulate have priority 0)."""
    return max(1, round(1e3 * seconds))


try:
    check_budget(pipeline_work(config, HOPF_OMEGA, root=REPO), config["budget"], _cores())
except ParameterError as exc:
    refuse(exc)


def atlas_budget(wildcards):
    """Input function of the atlas target: its work is checked only when it is asked for."""
    from nes_repro.pipeline.atlas import atlas_eps_grid

    a = config["atlas"]
    try:
        check_budget(
            pipeline_work(config, HOPF_OMEGA, atlas_eps_grid(a["eps_min"], a["eps_max"], a["n_eps"]), root=REPO),
            config["budget"],
            _cores(),
        )
    except ParameterError as exc:
        refuse(exc)
    return []
