#!/usr/bin/env bash
# Fuzzes what reads untrusted bytes with libFuzzer under ASan+UBSan.
#   scripts/fuzz.sh [SECONDS] [TARGET...]     (default 60 seconds per target, every target)
# Targets (tests/fuzz/): scenario_loader_fuzz (corpus/), grid_reader_fuzz (corpus-grid/),
# netcdf_header_fuzz (corpus-netcdf/), png_compare_fuzz (corpus-png/), args_fuzz (corpus-args/),
# result_readers_fuzz (corpus-readers/).
# Configures build-fuzz with clang (every auvplan target instrumented for coverage and sanitizers),
# builds the targets and runs each on its corpus; new interesting inputs go to
# build-fuzz/new/TARGET/ (merge the few worth keeping into the corpus by hand: keep it small),
# crashes to build-fuzz/artifacts/. Exit status non-zero when a fuzzer found a bug.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] ||
  targets=(scenario_loader_fuzz grid_reader_fuzz netcdf_header_fuzz png_compare_fuzz args_fuzz
           result_readers_fuzz)
build="$here/build-fuzz"

corpus_of() {
  case "$1" in
    scenario_loader_fuzz) echo corpus ;;
    grid_reader_fuzz) echo corpus-grid ;;
    netcdf_header_fuzz) echo corpus-netcdf ;;
    png_compare_fuzz) echo corpus-png ;;
    args_fuzz) echo corpus-args ;;
    result_readers_fuzz) echo corpus-readers ;;
    *) echo "fuzz.sh: unknown target '$1'" >&2; exit 2 ;;
  esac
}

mkdir -p "$build"
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$flags -DEIGEN_MALLOC_ALREADY_ALIGNED=1" \
  -DAUVPLAN_FUZZ=ON -DAUVPLAN_BUILD_BENCHMARKS=OFF > "$build/configure.log" ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" --target "${targets[@]}" -j2

mkdir -p "$build/artifacts"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export LSAN_OPTIONS="suppressions=$here/tests/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for t in "${targets[@]}"; do
  corpus="$here/tests/fuzz/$(corpus_of "$t")"
  dict=()
  [ "$t" = scenario_loader_fuzz ] && dict=(-dict="$here/tests/fuzz/scenario.dict")
  mkdir -p "$build/new/$t"
  echo "fuzz.sh: $t for $seconds s on $corpus"
  "$build/tests/fuzz/$t" "$build/new/$t" "$corpus" -max_total_time="$seconds" -max_len=65536 \
    -timeout=10 -rss_limit_mb=2048 "${dict[@]}" -artifact_prefix="$build/artifacts/$t-" \
    -print_final_stats=1 || status=1
done
exit $status
