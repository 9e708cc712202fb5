#!/usr/bin/env bash
# The robot job on robots other than its example: each synthetic robot of
# tests/data/robots/ (docs/robot.md, "The envelope") tuned by
# configs/robot.yaml from its identification alone, then verified by
# robustness on fresh samples. Exits non-zero when a tune or a verdict does.
#   bash scripts/robots.sh [OUT] [BUDGET] [SAMPLES]
# OUT defaults to reports/robots, BUDGET (the fraction of every stage's
# evaluations, tune --budget) to 1, SAMPLES to 1000.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-reports/robots}"
budget="${2:-1}"
samples="${3:-1000}"
robots=(light_tall compact middle_late)
status=0
for robot in "${robots[@]}"; do
  id="tests/data/robots/$robot.yaml"
  tuned=0
  build/twbmr tune configs/robot.yaml --identified "$id" --threads 2 --budget "$budget" --quiet --no-report \
    --out "$out/$robot" 2> "$out.$robot.log" || tuned=$?
  verdict=0
  build/twbmr robustness configs/robot.yaml --identified "$id" --gains "$out/$robot/gains.yaml" \
    --samples "$samples" --threads 2 --quiet --out "$out/$robot/robustness" >> "$out.$robot.log" 2>&1 || verdict=$?
  echo "robot $robot: tune exit $tuned, robustness exit $verdict"
  grep -h 'NOT met\|misses' "$out.$robot.log" || true
  rm -f "$out.$robot.log"
  [ "$tuned" -eq 0 ] && [ "$verdict" -eq 0 ] || status=1
done
exit "$status"
