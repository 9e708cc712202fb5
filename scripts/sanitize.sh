#!/usr/bin/env bash
# The test suite again, built with AddressSanitizer and
# UndefinedBehaviorSanitizer (build-asan/): any report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTWBMR_SANITIZE=ON -DTWBMR_PYTHON=OFF -DTWBMR_MPI=OFF >/dev/null
cmake --build build-asan -j "$(nproc)"
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ctest --test-dir build-asan --output-on-failure -j "$(nproc)"
