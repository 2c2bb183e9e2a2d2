"""Placement map of the design tool (nes_repro.design.placement.placement_map).

The same computation as `nes-repro design --system FILE --eps E --vary NAME=LO:HI
--n-vary N` on the settings of config `design_map`; the table, the PDF and the preview are
written from one table (nes_repro.design.report_map.write_map_outputs).
"""

from nes_repro.design.placement import map_options, parse_vary, placement_map, placement_values
from nes_repro.design.report_map import write_map_outputs
from nes_repro.model.structure_file import load_structure
from nes_repro.pipeline.job import logged, rule_config

with logged(snakemake.log[0]) as log:  # noqa: F821
    d = rule_config(snakemake.params.cfg)["design_map"]  # noqa: F821
    spec = load_structure(snakemake.input.system)  # noqa: F821
    name, lo, hi = parse_vary(d["vary"])
    values = placement_values(spec, name, lo, hi, d["n_vary"])
    m = placement_map(spec, d["eps"], name, values, {**map_options(d["search"]), "progress": False})
    log.info(
        "%s over %s: %d cells (%d from theory, %d simulated), %d limit searches, %d runs, %.1f s",
        spec.name,
        name,
        len(m["cells"]),
        m["n_theory"],
        m["n_simulated"],
        m["n_limits"],
        m["n_simulations"],
        m["wall_s"],
    )
    write_map_outputs(m, spec.name, snakemake.output)  # noqa: F821
