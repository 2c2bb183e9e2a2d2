# Stage 4: one PDF per figure, its plotted data as a tidy CSV (figures/data/<figure>.csv)
# and its README preview (docs/figures/<figure>.png, 900 px wide), all three drawn in one job
# from the same table. One rule for every figure of nes_repro.figures.REGISTRY: its inputs
# are exactly the datasets the registry names for it, and the code that draws it.


def figure_code(name):
    """The library files the figure job runs: the figure's module (imported by name, so no
    import names it) and every file it and the script import."""
    from nes_repro._sources import source_closure

    drawn_by = REPO / "src/nes_repro/figures" / f"{name}.py"
    imported = source_closure([REPO / "workflow/scripts/figure.py", drawn_by], REPO / "src")
    return sorted({str(drawn_by), *imported})


def figure_inputs(wildcards):
    spec = figure_spec(wildcards.figure)
    return {"code": figure_code(spec.name)} | {
        k: (SWEEP_FILES if path == SWEEPS else path) for k, path in spec.inputs
    }


rule figure:
    input:
        unpack(figure_inputs),
    output:
        pdf=report("figures/{figure}.pdf", category="Figures"),
        csv="figures/data/{figure}.csv",
        png="docs/figures/{figure}.png",
    wildcard_constraints:
        figure="|".join(f.name for f in REGISTRY),
    log:
        "logs/{figure}.log",
    benchmark:
        "benchmarks/results/{figure}.tsv"
    script:
        "../scripts/figure.py"
