# The design tool's placement map (docs/design.md, section 7), a published result: the
# command `nes-repro design --system FILE --eps E --vary NAME=LO:HI` run on the settings of
# config `design_map`; its table, PDF and README-width preview drawn in one job from one table.
from nes_repro.design.placement import map_options, parse_vary, placement_values
from nes_repro.model.structure_file import load_structure

DESIGN_MAP_NAME = f"design_map_{Path(config['design_map']['system']).stem}"
DESIGN_MAP_OUTPUTS = [
    f"figures/{DESIGN_MAP_NAME}.pdf",
    f"figures/data/{DESIGN_MAP_NAME}.csv",
    f"docs/figures/{DESIGN_MAP_NAME}.png",
]


def _check_design_map():
    """Refuse, before any job starts, a map the command would refuse (one line)."""
    d = config["design_map"]
    try:
        spec = load_structure(REPO / d["system"])  # relative to the repository, not the output root
        name, lo, hi = parse_vary(d["vary"])
        placement_values(spec, name, lo, hi, d["n_vary"])
        map_options(d["search"])
    except (ParameterError, OSError) as exc:
        refuse(f"config design_map: {exc}")


_check_design_map()


def design_map_priority(wildcards):
    """The map is one of the longest jobs of the build: started last, it would end the build
    on one core (work_priority, from its cost guard's estimate)."""
    from nes_repro.pipeline.budget import design_map_seconds

    return work_priority(design_map_seconds(config, REPO))


rule design_map:
    input:
        code("design_map"),
        kernel="results/engine_kernel.txt",  # it simulates: the kernel compiled once, first
        system=REPO / config["design_map"]["system"],
    output:
        pdf=report(f"figures/{DESIGN_MAP_NAME}.pdf", category="Design"),
        csv=f"figures/data/{DESIGN_MAP_NAME}.csv",
        png=f"docs/figures/{DESIGN_MAP_NAME}.png",
    params:
        cfg=cfg_of("design_map"),
    log:
        f"logs/{DESIGN_MAP_NAME}.log",
    benchmark:
        f"benchmarks/results/{DESIGN_MAP_NAME}.tsv"
    threads: 1
    priority: design_map_priority
    script:
        "../scripts/design_map.py"
