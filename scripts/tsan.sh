#!/usr/bin/env bash
# The tuner, search and batch-evaluator tests built with ThreadSanitizer (build-tsan/):
# any data race fails the run. clang with LLVM's OpenMP runtime, whose Archer
# tool (loaded by libomp when TSan is present) tells TSan how OpenMP
# synchronises; GCC's libgomp is not instrumented and reports false races.
set -euo pipefail
cd "$(dirname "$0")/.."
EXTRA_PACKAGES="clang libomp-dev" bash scripts/install_deps.sh
CXX=clang++ cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTWBMR_TSAN=ON -DTWBMR_PYTHON=OFF -DTWBMR_MPI=OFF -DTWBMR_LANE_SETS="baseline;avx2" >/dev/null
# The libraries' threaded code: the tuner's broker and searchers, the batch
# evaluator. The command line's threads are these; building the whole binary
# under TSan as well doubled CI's time.
cmake --build build-tsan -j "$(nproc)" --target tuner_test search_test batch_evaluator_test
# ignore_noninstrumented_modules: the OpenMP runtime itself is not built with TSan.
export TSAN_OPTIONS="halt_on_error=1 ignore_noninstrumented_modules=1"
ctest --test-dir build-tsan --output-on-failure -j "$(nproc)" -R '^(Tuner|Objective|Screening|BatchEvaluator|CostBatch)[./]'
