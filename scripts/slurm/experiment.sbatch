#!/usr/bin/env bash
# One array task of a sharded experiment: shard $SLURM_ARRAY_TASK_ID of $FS_SHARDS.
# Submitted by scripts/slurm/submit, which sets the array (1-N), the CPUs, the memory and
# the log files; the experiment's own arguments follow the script's name. A task that dies
# or is preempted is requeued (--requeue): its rerun keeps every cell it had finished.
#SBATCH --job-name=failurespot-experiment
#SBATCH --requeue
set -euo pipefail

: "${FS_SHARDS:?FS_SHARDS (the number of shards) is not set; submit with scripts/slurm/submit}"
: "${SLURM_ARRAY_TASK_ID:?not an array task; submit with scripts/slurm/submit}"
cli="${FS_CLI:-failurespot-cli}"
# The task's CPUs run cells side by side, one matrix-product thread each, so its numbers are
# those of a workstation run with the default --threads 1 (docs/experiments.md).
jobs="${SLURM_CPUS_PER_TASK:-1}"

echo "failurespot: shard ${SLURM_ARRAY_TASK_ID}/${FS_SHARDS} on $(hostname -s), ${jobs} jobs, restart ${SLURM_RESTART_COUNT:-0}" >&2
exec "$cli" experiment "$@" --shard "${SLURM_ARRAY_TASK_ID}/${FS_SHARDS}" --jobs "$jobs" --threads 1 --no-figures
