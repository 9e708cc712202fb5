#!/usr/bin/env bash
# Whole-process timing of a twbmr command as 1 rank x 1 thread, 1 rank x 2
# threads and 2 ranks x 1 thread (mpirun), RUNS times each, alternating;
# prints each time, the medians, the ratios, whether every configuration
# wrote the same files, and the MPI overhead of one 2-rank run (batches,
# bytes and time per batch).
#   bash bench/mpi_scaling.sh RUNS twbmr-arguments...   (no --threads, no --out)
#   bash bench/mpi_scaling.sh 3 tune configs/paper.yaml --no-report
#   bash bench/mpi_scaling.sh 3 robustness configs/robot.yaml --identified configs/robot_identified.yaml \
#        --gains reports/robot/gains.yaml --samples 10000
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/timing.sh
runs=$1
shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Open MPI refuses root unless told (CI and containers run as root).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
declare -A times
pairs=""  # 2x1 / 1x2 of each round: the machine's drift cancels within a round
for ((r = 1; r <= runs; r++)); do
  for config in 1x1 1x2 2x1; do
    case $config in
      1x1) cmd=(build/twbmr "$@" --quiet --threads 1) ;;
      1x2) cmd=(build/twbmr "$@" --quiet --threads 2) ;;
      2x1) cmd=(mpirun -np 2 build/twbmr "$@" --quiet --threads 1) ;;
    esac
    t=$(wall_seconds "${cmd[@]}" --out "$work/${config}_$r")
    times[$config]+="$t "
    [ "$config" = 1x2 ] && t12=$t
    [ "$config" = 2x1 ] && pairs+="$(awk -v a="$t" -v b="$t12" 'BEGIN {print a / b}') "
    printf 'run %d, %s (ranks x threads): %.2f s\n' "$r" "$config" "$t"
  done
done
m11=$(median "${times[1x1]}")
m12=$(median "${times[1x2]}")
m21=$(median "${times[2x1]}")
printf 'median 1x1: %.2f s\nmedian 1x2: %.2f s\nmedian 2x1: %.2f s\n' "$m11" "$m12" "$m21"
awk -v a="$m11" -v b="$m12" -v c="$m21" 'BEGIN {printf "speedup 1x2: %.3f\nspeedup 2x1: %.3f\n2x1 / 1x2 (of the medians): %.3f\n", a / b, a / c, c / b}'
printf '2x1 / 1x2 (median of the rounds'"'"' ratios: %s): %.3f\n' "$pairs" "$(median "$pairs")"
same=yes
for d in "$work"/*_*/; do
  diff -r -x '*.log' "$d" "$work/1x1_1/" >/dev/null || same=no
done
echo "identical files in every run: $same"
# The overhead of the batches, from one more 2-rank run that reports it.
mpirun -np 2 build/twbmr "$@" --threads 1 --out "$work/traffic" 2>&1 >/dev/null | grep '^mpi:' || true
