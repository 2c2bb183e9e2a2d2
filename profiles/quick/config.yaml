# Quick profile for CI: the same code on coarser grids and shorter sweeps.
#   snakemake --cores 2 --profile profiles/quick
cores: 2
configfile: [config/config.yaml, config/quick.yaml]
show-failed-logs: true
