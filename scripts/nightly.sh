#!/usr/bin/env bash
# Nightly visual regression (docs/nightly.md): builds auvplan, re-runs every golden scenario listed in
# tests/golden/scenarios.txt into a fresh folder and compares the figures and result.json files with
# tests/golden/ using `auvplan compare`.
#
# usage: scripts/nightly.sh [--build-dir DIR] [--out DIR] [--no-build] [--jobs N] [-- COMPARE_OPTIONS...]
#   --build-dir DIR  build folder (default build-nightly), configured Release if missing
#   --out DIR        where the new results and the comparison go
#                    (default reports/nightly/<UTC date-time>); DIR/compare/index.html is the page
#   --no-build       use the auvplan binary already in the build folder
#   --jobs N         parallel build jobs (default 2)
#   -- ...           passed on to `auvplan compare` (e.g. --max-cluster 20, --update)
# Exit status: 0 everything passes, 1 a figure or number regressed, 2 bad input (see the message),
#              3 the build or a scenario run failed.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build-nightly"
out=""
do_build=1
jobs=2
compare_args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --no-build) do_build=0; shift ;;
    --jobs) jobs="$2"; shift 2 ;;
    --) shift; compare_args=("$@"); break ;;
    -h|--help) sed -n '2,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "nightly.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ -n "$out" ]] || out="$here/reports/nightly/$(date -u +%Y%m%d-%H%M%S)"
golden="$here/tests/golden"
manifest="$golden/scenarios.txt"
auvplan="$build/src/cli/auvplan"

if [[ ! -f "$manifest" ]]; then
  echo "nightly.sh: $manifest: error: no golden scenario list" >&2
  exit 2
fi

if [[ $do_build -eq 1 ]]; then
  if [[ ! -f "$build/CMakeCache.txt" ]]; then
    cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DAUVPLAN_BUILD_TESTS=OFF \
      -DAUVPLAN_BUILD_BENCHMARKS=OFF || { echo "nightly.sh: configuring failed" >&2; exit 3; }
  fi
  cmake --build "$build" --target auvplan -j "$jobs" || { echo "nightly.sh: build failed" >&2; exit 3; }
fi
if [[ ! -x "$auvplan" ]]; then
  echo "nightly.sh: $auvplan: error: no auvplan binary (build it or drop --no-build)" >&2
  exit 3
fi

mkdir -p "$out/new"
echo "nightly: $("$auvplan" --version), results in $out"
cd "$here"  # scenario paths in the manifest are relative to the repository root
# Manifest lines: NAME SCENARIO [plan options...] [-- render options...]; '#' starts a comment.
while read -r name scenario rest; do
  [[ -z "${name:-}" || "$name" == \#* ]] && continue
  plan_opts=() render_opts=() seen_sep=0
  for word in $rest; do
    if [[ "$word" == "--" ]]; then seen_sep=1; continue; fi
    if [[ $seen_sep -eq 0 ]]; then plan_opts+=("$word"); else render_opts+=("$word"); fi
  done
  dir="$out/new/$name"
  echo "nightly: $name: auvplan plan $scenario -o $dir ${plan_opts[*]}"
  "$auvplan" plan "$scenario" -o "$dir" "${plan_opts[@]}" > "$out/new/$name.plan.log" 2>&1
  status=$?
  # plan exits 1 when no collision-free path was found: its results are still compared.
  if [[ $status -ne 0 && $status -ne 1 ]]; then
    echo "nightly.sh: $name: auvplan plan failed with status $status (see $out/new/$name.plan.log)" >&2
    exit 3
  fi
  if [[ $seen_sep -eq 1 ]]; then
    echo "nightly: $name: auvplan render $dir ${render_opts[*]}"
    if ! "$auvplan" render "$dir" "${render_opts[@]}" >> "$out/new/$name.plan.log" 2>&1; then
      echo "nightly.sh: $name: auvplan render failed (see $out/new/$name.plan.log)" >&2
      exit 3
    fi
  fi
done < "$manifest"

"$auvplan" compare "$golden" "$out/new" -o "$out/compare" "${compare_args[@]}"
status=$?
case $status in
  0) echo "nightly: PASS ($out/compare/index.html)" ;;
  1) echo "nightly: REGRESSION, see $out/compare/index.html" ;;
  *) echo "nightly: bad input (status $status)" ;;
esac
exit $status
