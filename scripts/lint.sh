#!/usr/bin/env bash
# Static checks CI runs beside the tests: every C++ file formatted as .clang-format says
# (clang-format --dry-run -Werror), and clang-tidy with the project's .clang-tidy over every source
# file of src/ with zero findings. Needs a configured build folder for compile_commands.json.
# usage: scripts/lint.sh [--build-dir DIR] [--format-only] [--fix-format]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build"
format_only=0
fix=0
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build="$2"; shift 2 ;;
    --format-only) format_only=1; shift ;;
    --fix-format) fix=1; format_only=1; shift ;;
    *) echo "lint.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
cd "$here"
mapfile -t files < <(git ls-files 'src/*.h' 'src/*.cpp' 'tests/*.h' 'tests/*.cpp' 'benchmarks/*.cpp')
if [ "$fix" -eq 1 ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
echo "lint: clang-format on ${#files[@]} files"
clang-format --dry-run -Werror "${files[@]}"
[ "$format_only" -eq 1 ] && exit 0

[ -f "$build/compile_commands.json" ] || { echo "lint: $build/compile_commands.json missing (configure first)" >&2; exit 2; }
mapfile -t sources < <(git ls-files 'src/*.cpp')
echo "lint: clang-tidy on ${#sources[@]} files"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
# run-clang-tidy exits non-zero only for crashes; findings are counted from its output.
run-clang-tidy -p "$build" -j "$(nproc)" -quiet "${sources[@]/#/$here/}" >"$log" 2>&1 || true
findings=$(grep -c ': warning: \|: error: ' "$log" || true)
if [ "$findings" -gt 0 ]; then
  grep -A3 ': warning: \|: error: ' "$log" | sed 's/\x1b\[[0-9;]*m//g'
  echo "lint: clang-tidy: $findings finding(s)" >&2
  exit 1
fi
echo "lint: clean"
