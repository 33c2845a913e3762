#!/usr/bin/env bash
# Installs the build tree BUILD into a fresh prefix, builds tests/install/consumer against it (a
# project outside this tree, find_package(auvplan)), and runs it on SCENARIO.
# usage: run_consumer.sh BUILD SOURCE SCENARIO
set -euo pipefail
build="$1" source="$2" scenario="$3"
work="$(mktemp -d "${TMPDIR:-/tmp}/auvplan-install-XXXXXX")"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -x "$work/prefix/bin/auvplan"
test -f "$work/prefix/include/auvplan/app/run_plan.h"
test ! -e "$work/prefix/include/auvplan/render/osmesa"  # private headers stay private
cmake -S "$source/tests/install/consumer" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix"
cmake --build "$work/build"
"$work/build/consumer" "$scenario"
"$work/prefix/bin/auvplan" --version
