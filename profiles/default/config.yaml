# Default profile (picked up automatically by Snakemake 8+): this 2-core machine.
# The console shows the job table, progress and errors (workflow/rules/common.smk filters the
# per-job chatter; NES_REPRO_VERBOSE=1 shows it). After a killed run, `snakemake --unlock`
# once, then the same command: incomplete outputs are rerun.
cores: 2
show-failed-logs: true
rerun-incomplete: true
quiet: [host]
rerun-triggers: [mtime, params, input, software-env, code]
