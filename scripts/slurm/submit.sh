#!/bin/bash
# Submits an auvplan sweep to Slurm: a job array of N shards (sweep.sbatch), then a merge job that
# waits for all of them (merge.sbatch, --dependency=afterok). docs/sweeps.md explains the steps.
#
#   scripts/slurm/submit.sh --shards N --output OUT [--wait] [--sbatch "ARGS"] [--merge "ARGS"] \
#       -- SCENARIO_OR_DIR... [SWEEP OPTIONS]
#
#   --shards N      tasks of the array (shards of the sweep)
#   --output OUT    shard folders OUT/shard-K and the merged folder OUT/merged (an absolute path
#                   is safest: jobs start in the submission folder)
#   --wait          block until the merge job has finished; exit with its status
#   --sbatch ARGS   extra sbatch options for both jobs (e.g. "--partition=long --time=2:00:00")
#   --merge ARGS    options for `auvplan merge` (e.g. "--baseline ga")
# Everything after -- goes to `auvplan sweep` (not --shard or -o, which the array sets).
# AUVPLAN names the binary the jobs run (default: auvplan on PATH); it is exported to the jobs.
# Prints the two job ids.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
shards="" out="" wait=0 sbatch_args="" merge_args=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --shards) shards=$2; shift 2 ;;
    --output) out=$2; shift 2 ;;
    --wait) wait=1; shift ;;
    --sbatch) sbatch_args=$2; shift 2 ;;
    --merge) merge_args=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "$0: unknown option '$1' (options go before --, sweep arguments after it)" >&2; exit 2 ;;
  esac
done
if [[ -z "$shards" || -z "$out" || $# -eq 0 ]]; then
  echo "usage: $0 --shards N --output OUT [--wait] [--sbatch ARGS] [--merge ARGS] -- SCENARIO_OR_DIR... [SWEEP OPTIONS]" >&2
  exit 2
fi
if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: --shards: expected a positive integer, got '$shards'" >&2
  exit 2
fi
mkdir -p "$out/logs"
export AUVPLAN=${AUVPLAN:-auvplan}
# shellcheck disable=SC2086  # extra sbatch options are split on purpose
array=$(sbatch --parsable $sbatch_args --array="1-$shards" --export=ALL \
          --output="$out/logs/sweep-%A_%a.out" "$here/sweep.sbatch" "$out" "$@")
array=${array%%;*}
echo "sweep array job $array ($shards shards into $out)"
# shellcheck disable=SC2086
merge=$(sbatch --parsable $sbatch_args --dependency="afterok:$array" --kill-on-invalid-dep=yes \
          --export=ALL --output="$out/logs/merge-%j.out" "$here/merge.sbatch" "$out" $merge_args)
merge=${merge%%;*}
echo "merge job $merge (after $array) into $out/merged"
[[ $wait == 1 ]] || exit 0
# sbatch --wait polls with a back-off of up to a minute; a short poll returns as soon as it ends.
while [[ -n "$(squeue -h -j "$merge" -o %i 2> /dev/null)" ]]; do sleep 1; done
state=$(scontrol show job "$merge" 2> /dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
if [[ "$state" != COMPLETED ]]; then
  echo "merge job $merge ended ${state:-in an unknown state}; logs in $out/logs" >&2
  exit 1
fi
echo "merge job $merge completed: $out/merged"
