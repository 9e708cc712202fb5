#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (address and undefined-behaviour
# sanitizers) and runs each for FUZZ_SECONDS (default 60) from its seed corpus.
# A crash input is kept in build-fuzz/crashes/: copy it into
# tests/fuzz/corpus/<target>/ so that it stays a regression case.
set -euo pipefail
cd "$(dirname "$0")/.."
# clang with its runtime (libFuzzer) and OpenMP library: Recommends that
# install_deps.sh does not pull in by itself.
EXTRA_PACKAGES="clang libclang-rt-dev libomp-dev" bash scripts/install_deps.sh
seconds="${FUZZ_SECONDS:-60}"
CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTWBMR_FUZZ=ON -DTWBMR_BUILD_TESTS=OFF -DTWBMR_PYTHON=OFF -DTWBMR_MPI=OFF -DTWBMR_LANE_SETS="baseline;avx2" >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target job_parser_fuzz log_reader_fuzz
mkdir -p build-fuzz/crashes
for t in job:job_parser_fuzz log:log_reader_fuzz; do
  corpus="${t%%:*}"; target="${t##*:}"
  work="build-fuzz/corpus_${corpus}"
  mkdir -p "$work"
  echo "fuzzing ${target} for ${seconds} s"
  build-fuzz/tests/fuzz/"${target}" -max_total_time="${seconds}" -max_len=4096 -timeout=10 \
    -artifact_prefix=build-fuzz/crashes/"${target}"- -print_final_stats=1 \
    "$work" "tests/fuzz/corpus/${corpus}" 2>&1 | tail -n 12
done
