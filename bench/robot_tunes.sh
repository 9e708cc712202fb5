#!/usr/bin/env bash
# Times `tune configs/robot.yaml --identified ROBOT --threads 2` as a whole
# process for the example robot and each robot of tests/data/robots/
# (docs/robot.md, "The envelope"), one after the other, and prints the
# seconds of each.
#   bash bench/robot_tunes.sh [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-$(mktemp -d)}"
for id in configs/robot_identified.yaml tests/data/robots/light_tall.yaml tests/data/robots/compact.yaml \
          tests/data/robots/middle_late.yaml; do
  name=$(basename "$id" .yaml)
  start=$(date +%s.%N)
  status=0
  build/twbmr tune configs/robot.yaml --identified "$id" --threads 2 --quiet --no-report --out "$out/$name" \
    >/dev/null 2>&1 || status=$?
  end=$(date +%s.%N)
  echo "$name: $(awk "BEGIN { printf \"%.1f\", $end - $start }") s, exit $status"
done
