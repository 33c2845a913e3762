#!/bin/bash
# The merge step of a Slurm sweep (docs/sweeps.md): combines OUT/shard-* into OUT/merged and
# puts the suite on a page there. Submitted by scripts/slurm/submit.sh with
# --dependency=afterok:<array job>, so it starts once every shard has finished.
#
#   sbatch --dependency=afterok:JOB scripts/slurm/merge.sbatch OUT [MERGE OPTIONS]
#
# AUVPLAN names the binary (default: auvplan on PATH). AUVPLAN_REPORT=0 skips the page.
#SBATCH --job-name=auvplan-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=auvplan-merge-%j.out
set -euo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: sbatch $0 OUT [MERGE OPTIONS]" >&2
  exit 2
fi
out=$1
shift
auvplan=${AUVPLAN:-auvplan}
shopt -s nullglob
shards=("$out"/shard-*)
if [[ ${#shards[@]} -eq 0 ]]; then
  echo "$0: no shard folders in $out" >&2
  exit 1
fi
"$auvplan" merge "${shards[@]}" -o "$out/merged" "$@"
if [[ "${AUVPLAN_REPORT:-1}" != 0 ]]; then
  "$auvplan" report --suite "$out/merged" "$@"
fi
