#!/usr/bin/env bash
# The main job: installs the packages, configures and builds (scripts/setup.sh), then regenerates
# the paper report into reports/paper/ (index.html, report.md, every figure and table).
# Usage: scripts/paper.sh [auvplan report options...]   e.g. --force, --threads 2, --runs 10
# Result folders whose inputs are unchanged are reused, so a second run only rewrites the page.
# auvplan prints what it wrote and how long it took ("report: done in …").
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" --build-dir "$here/build"
cd "$here"  # the report reads scenarios/paper-exp1.yaml and paper-exp2.yaml from the root
"$here/build/src/cli/auvplan" report --paper -o "$here/reports/paper" "$@"
echo "paper.sh: open $here/reports/paper/index.html"
