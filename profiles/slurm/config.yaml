# SLURM cluster profile (snakemake-executor-plugin-slurm):
#   snakemake --profile profiles/slurm
# Set your account/partition below (or with --default-resources on the command line).
# Job status is polled with sacct, which needs job accounting (slurmdbd); on a cluster without it
# add `slurm-status-command: squeue` (needs MinJobAge >= 3 x 40 s in slurm.conf). Tried on a
# single-node cluster with scripts/slurm-local.sh: see docs/cluster.md.
executor: slurm
jobs: 100
latency-wait: 60
default-resources:
  slurm_account: "your_account"
  slurm_partition: "your_partition"
  runtime: 30
  mem_mb: 2000
  cpus_per_task: 1
set-resources:
  limit_sweep:
    runtime: 120
