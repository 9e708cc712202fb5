#!/usr/bin/env bash
# The speed of a plain scalar C loop of the paper's balance scenario
# (bench/c_loop.c), to read `twbmr bench configs/paper.yaml` against. The
# loop's iae_alpha must be the simulator's (to the 6 digits simulate
# prints): a loop that computes something else would time something else.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cc -O2 -std=c11 -D_GNU_SOURCE -o "$out/c_loop" bench/c_loop.c -lm
"$out/c_loop" | tee "$out/loop.txt"
loop=$(awk -F': ' '$1 == "iae_alpha" { print $2 }' "$out/loop.txt")
sim=$(build/twbmr simulate configs/paper.yaml --scenario balance --out "$out/balance.csv" 2>/dev/null |
      awk '$1 == "iae_alpha" { print $4 }')
awk -v loop="$loop" -v sim="$sim" 'BEGIN {
  d = loop - sim; if (d < 0) d = -d
  if (sim == "" || d > 1e-5 * sim) { printf "c_loop: iae_alpha %s is not the simulator'"'"'s %s\n", loop, sim; exit 1 }
  printf "iae_alpha agrees with twbmr simulate: %s\n", sim
}'
