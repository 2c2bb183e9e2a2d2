# Default profile (picked up automatically by Snakemake 8+): this 2-core machine.
cores: 2
printshellcmds: true
show-failed-logs: true
rerun-triggers: [mtime, params, input, software-env, code]
