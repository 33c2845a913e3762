#!/usr/bin/env bash
# Sets up (packages, configure, build) and runs the main job: the paper report into reports/paper/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" --build-dir "$here/build"
"$here/build/src/cli/auvplan" check "$here"/scenarios/*.yaml
