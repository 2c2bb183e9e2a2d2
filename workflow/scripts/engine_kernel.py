"""Compile the engine's RK4 kernel into the numba cache once, before the simulation jobs."""

import time

from nes_repro._atomic import atomic_write_text
from nes_repro.pipeline.job import logged

with logged(snakemake.log[0]) as log:  # noqa: F821
    t0 = time.perf_counter()
    from nes_repro.simulate.integrate import simulate
    from nes_repro.simulate.lanes import compile_lanes
    from nes_repro.simulate.slow_flow import SlowFlowSystem

    t1 = time.perf_counter()
    sf = SlowFlowSystem(1 + 0j, 1 + 0j, 0.3, 1.0, 0.01, 0.0)
    simulate(sf, sf.initial_state(1e-3), t_end=0.01, dt=0.005, time="fast")  # compiles; any step
    compile_lanes()  # the searches' lockstep kernel, the same way
    t2 = time.perf_counter()
    msg = f"engine kernel ready: import {t1 - t0:.2f} s, compile or cache load {t2 - t1:.2f} s"
    log.info(msg)
    atomic_write_text(snakemake.output[0], msg + "\n")  # noqa: F821
