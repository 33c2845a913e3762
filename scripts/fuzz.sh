#!/usr/bin/env bash
# Fuzzes the scenario loader with libFuzzer under ASan+UBSan.
#   scripts/fuzz.sh [SECONDS]     (default 60)
# Configures build-fuzz with clang (every auvplan target instrumented for coverage and sanitizers),
# builds scenario_loader_fuzz and runs it on tests/fuzz/corpus/; new interesting inputs go to
# build-fuzz/corpus-new/ (merge the few worth keeping into tests/fuzz/corpus/ by hand: keep it small),
# crashes to build-fuzz/artifacts/. Exit status non-zero when the fuzzer found a bug.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
build="$here/build-fuzz"

mkdir -p "$build"
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$flags" -DAUVPLAN_FUZZ=ON \
  -DAUVPLAN_BUILD_BENCHMARKS=OFF > "$build/configure.log" || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" --target scenario_loader_fuzz -j2

mkdir -p "$build/corpus-new" "$build/artifacts"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
"$build/tests/fuzz/scenario_loader_fuzz" "$build/corpus-new" "$here/tests/fuzz/corpus" \
  -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -dict="$here/tests/fuzz/scenario.dict" -artifact_prefix="$build/artifacts/" -print_final_stats=1
