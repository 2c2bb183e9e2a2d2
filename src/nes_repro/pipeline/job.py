"""The plumbing of one workflow job: the config a rule was given, its log, its written dataset.

Kept apart from :mod:`nes_repro.pipeline.config` (the models a config describes) so that a
job that only reads and draws, such as a figure, imports nothing of the science it does not run.
"""

from __future__ import annotations

import contextlib
import json
import logging
import sys
import time
from collections.abc import Iterator
from typing import Any

from nes_repro.model.errors import ParameterError

__all__ = ["CPU_RECORD", "logged", "rule_config", "write_with_provenance"]

#: Format of a job's last log record: CPU-seconds of the whole job and of its start-up.
CPU_RECORD = "job CPU %.3f s, of which start-up %.3f s"


def rule_config(params_cfg: str) -> dict[str, Any]:
    """The sub-config a rule was given by :func:`pick` (the only config a script reads)."""
    return json.loads(params_cfg)


def write_with_provenance(
    ds: Any, path: str, cfg: dict[str, Any], section: str | None = None, equation: str | None = None
) -> None:
    """Attach the config (as JSON) and write ``ds`` atomically to netCDF.

    Parameters
    ----------
    ds : xarray.Dataset
    path : str
    cfg : dict
        The whole pipeline config; stored as ``attrs["config"]``.
    section : str, optional
        The config section the dataset was made from; stored as ``attrs["parameters"]``.
    equation : str, optional
        Paper equation label(s) the dataset implements.
    """
    from nes_repro.pipeline.io import write_dataset

    ds = ds.copy()
    ds.attrs["config"] = json.dumps(cfg, sort_keys=True)
    if section is not None:
        ds.attrs["parameters"] = json.dumps(cfg.get(section, {}), sort_keys=True)
        ds.attrs["config_section"] = section
    write_dataset(ds, path, equation=equation)


@contextlib.contextmanager
def logged(log_path: str | None) -> Iterator[logging.Logger]:
    """Send the library's log records and warnings to ``log_path`` for one job.

    The last record of a job that succeeds is its CPU time (:data:`CPU_RECORD`): the whole
    process's, and the part spent before the job's work began (the interpreter, Snakemake's
    preamble and the script's imports). benchmarks/pipeline_timing.py sums them; Snakemake's
    benchmark files sample a job's CPU once a second (every 30 s after its first 30 s) and
    miss up to one interval of each job.
    """
    start_cpu = time.process_time()
    logger = logging.getLogger("nes_repro")
    handler: logging.Handler
    if log_path:
        handler = logging.FileHandler(log_path, mode="w")
    else:
        handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    logging.captureWarnings(True)
    try:
        yield logger
        logger.info(CPU_RECORD, time.process_time(), start_cpu)
    except ParameterError as exc:
        # a bad input or an unreadable intermediate: its one-line message is the whole story
        logger.error("job failed: %s", exc)
        print(f"nes-repro: {exc}", file=sys.stderr)
        raise SystemExit(1) from None
    except Exception:
        logger.exception("job failed")
        raise
    finally:
        logger.removeHandler(handler)
        handler.close()
