#!/usr/bin/env bash
# Whole-process timing of `twbmr tune JOB` with 1 and 2 threads, RUNS times
# each (alternating), printing each time, the medians, their ratio, and
# whether every run wrote the same gains.yaml.
#   bash bench/tune_threads.sh [JOB] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/timing.sh
job=${1:-configs/paper.yaml}
runs=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
declare -A times
for ((r = 1; r <= runs; r++)); do
  for threads in 1 2; do
    t=$(wall_seconds build/twbmr tune "$job" --threads "$threads" --no-report --out "$work/t${threads}_$r")
    times[$threads]+="$t "
    printf 'run %d, %d thread(s): %.2f s\n' "$r" "$threads" "$t"
  done
done
m1=$(median "${times[1]}")
m2=$(median "${times[2]}")
printf 'median 1 thread: %.2f s\nmedian 2 threads: %.2f s\nspeedup: %.3f\n' "$m1" "$m2" "$(awk -v a="$m1" -v b="$m2" 'BEGIN {print a / b}')"
same=yes
for f in "$work"/t*/gains.yaml; do cmp -s "$f" "$work/t1_1/gains.yaml" || same=no; done
echo "identical gains.yaml: $same"
