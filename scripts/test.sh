#!/usr/bin/env bash
# The test command of the README: installs what is missing, builds, runs the
# whole test suite and the regression check of the shipped gain sets.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [ -f configs/regression.yaml ]; then
  build/twbmr check configs/regression.yaml
fi
