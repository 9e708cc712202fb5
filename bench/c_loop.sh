#!/usr/bin/env bash
# The speed of a plain scalar C loop of the paper's balance scenario
# (bench/c_loop.c), to read `twbmr bench configs/paper.yaml` against.
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cc -O2 -std=c11 -D_GNU_SOURCE -o "$out/c_loop" bench/c_loop.c -lm
"$out/c_loop"
