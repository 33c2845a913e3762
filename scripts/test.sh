#!/usr/bin/env bash
# Sets up (packages, configure, build) and runs every test: the Release suite with -Werror, then
# every test again, every label, under ASan+UBSan (a Debug build), the fuzz corpora included; then
# the static checks (scripts/lint.sh: clang-format and clang-tidy, zero findings).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

"$here/scripts/setup.sh" --build-dir "$here/build" --werror
(cd "$here/build" && ctest --output-on-failure --parallel "$(nproc)")

"$here/scripts/setup.sh" --build-dir "$here/build-asan" --type Debug --sanitize --werror
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS="suppressions=$here/tests/lsan.supp"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
(cd "$here/build-asan" && ctest --output-on-failure --parallel "$(nproc)")

"$here/scripts/lint.sh" --build-dir "$here/build"
