#!/usr/bin/env bash
# The main job of the README: tune the paper's controller and write its report
# to reports/paper/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/twbmr tune configs/paper.yaml --out reports/paper "$@"
