#!/usr/bin/env bash
# The main job of the README, in minutes: the identification example, the
# tuning of the paper's controller and of the robot job (reports/paper/,
# reports/robot/), the robot's sets verified on 1000 fresh plants, and the
# paper's report. The trade-offs that report also shows (fronts, torque
# limits, linear designs) come from scripts/paper.sh, which runs them and
# then this script; their committed folders are read as they are.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/twbmr identify configs/identify.yaml --out reports/paper/identify/identified.yaml --report reports/paper/identify
# The paper set is the best of 8 tunings from seeds 1 to 8; the report shows all eight.
build/twbmr tune configs/paper.yaml --seeds 8 --out reports/paper --no-report "$@"
# The robot of the identification example: its plant identified from its log,
# tuned with its sensors, delay, bias, torque limit, motor lag and uncertainty,
# then the sets verified on 1000 fresh plants of it (the paper's, the robot's
# set tuned for an ideal actuator, and the new one); the paper report compares them.
build/twbmr identify configs/identify.yaml --out configs/robot_identified.yaml >/dev/null
# tune exits 4 when the set misses a requirement of its last stage (README,
# "Exit status"): the main job stops there rather than verify a set that is
# not good enough.
build/twbmr tune configs/robot.yaml --identified configs/robot_identified.yaml --out reports/robot "$@"
robot=(configs/robot.yaml --identified configs/robot_identified.yaml --samples 1000 --quiet)
build/twbmr robustness "${robot[@]}" --gains reports/robot/gains.yaml --out reports/robot/robustness
build/twbmr robustness "${robot[@]}" --gains reports/robot/gains.yaml --out reports/paper/on_robot/robot_set >/dev/null
# The paper's set and the set tuned for an ideal motor miss the robot's
# requirements, which the report shows: their verdict (exit 1, or 3 for
# undecided) is the finding, not a failure of this script.
verdict() { local status=0; "$@" || status=$?; [ "$status" -eq 0 ] || [ "$status" -eq 1 ] || [ "$status" -eq 3 ]; }
verdict build/twbmr robustness "${robot[@]}" --gains reports/paper/gains.yaml --out reports/paper/on_robot/paper_set >/dev/null 2>&1
verdict build/twbmr robustness "${robot[@]}" --gains configs/sets/robot_ideal_actuator.yaml \
  --out reports/paper/on_robot/ideal_actuator_set >/dev/null 2>&1
build/twbmr report configs/paper.yaml --gains reports/paper/gains.yaml --history reports/paper/history.csv \
  --claims configs/paper_claims.yaml --figures configs/paper_figures.yaml --out reports/paper
