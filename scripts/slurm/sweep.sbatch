#!/bin/bash
# One shard of an auvplan sweep per task of a Slurm job array (docs/sweeps.md).
#
#   sbatch --array=1-N scripts/slurm/sweep.sbatch OUT SCENARIO_OR_DIR... [SWEEP OPTIONS]
#
# Task K of the array runs `auvplan sweep ... --shard K/N -o OUT/shard-K` on the CPUs Slurm gave
# it; scripts/slurm/submit.sh submits the array and the dependent merge job (merge.sbatch).
# AUVPLAN names the binary (default: auvplan on PATH). A task that is run again (requeued, or the
# array resubmitted) resumes its shard: finished jobs are not run again.
#SBATCH --job-name=auvplan-sweep
#SBATCH --cpus-per-task=2
#SBATCH --output=auvplan-sweep-%A_%a.out
set -euo pipefail

if [[ $# -lt 2 ]]; then
  echo "usage: sbatch --array=1-N $0 OUT SCENARIO_OR_DIR... [SWEEP OPTIONS]" >&2
  exit 2
fi
if [[ -z "${SLURM_ARRAY_TASK_ID:-}" ]]; then
  echo "$0: not a task of a job array (submit with sbatch --array=1-N)" >&2
  exit 2
fi
out=$1
shift
auvplan=${AUVPLAN:-auvplan}
# Shards are numbered from 1 whatever the array's first index is.
k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
n=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - ${SLURM_ARRAY_TASK_MIN:-1} + 1))}
mkdir -p "$out"
echo "auvplan sweep shard $k/$n on $(hostname) with ${SLURM_CPUS_PER_TASK:-all} CPUs"
exec "$auvplan" sweep "$@" --shard "$k/$n" -o "$out/shard-$k" --threads "${SLURM_CPUS_PER_TASK:-0}"
