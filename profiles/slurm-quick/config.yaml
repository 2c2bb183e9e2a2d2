# Quick config through SLURM, on top of profiles/slurm (used by scripts/slurm-local.sh):
#   snakemake --profile profiles/slurm --workflow-profile profiles/slurm-quick [atlas]
# Snakemake merges the two; keys here override profiles/slurm's.
configfile: [config/config.yaml, config/quick.yaml]
jobs: 8
latency-wait: 10
show-failed-logs: true
default-resources:
  slurm_account: "nesrepro"
  slurm_partition: "local"
  runtime: 30
  mem_mb: 1500
  cpus_per_task: 1
slurm-init-seconds-before-status-checks: 5
