#!/usr/bin/env bash
# The libraries' tests again, built with AddressSanitizer and
# UndefinedBehaviorSanitizer (build-asan/): any report fails the run. The
# command-line tests (whole tuning runs through the twbmr binary) are left to
# the Release build: built and run under the sanitizers they took most of
# CI's time, on the same library code; the parsers get the sanitizers
# through the fuzzing run (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTWBMR_SANITIZE=ON -DTWBMR_PYTHON=OFF -DTWBMR_MPI=OFF -DTWBMR_LANE_SETS="baseline;avx2" >/dev/null
# The libraries' tests but the exported header's (it needs the whole binary)
# and identify_test's and the spectrum's (slow to build under the
# sanitizers, and covered by the Release run).
targets=(plant_model_test controller_options_test hard_requirement_test seeds_test simulator_test uncertainty_test sliding_linearisation_test robust_cost_test
         metrics_test golden_test lanes_test job_reader_test job_reference_test yaml_writer_test batch_evaluator_test
         tuner_test search_test checkpoint_test robot_log_test identify_residuals_test study_test statistics_test)
cmake --build build-asan -j "$(nproc)" --target "${targets[@]}"
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# A test executable not built here stands in ctest as TARGET_NOT_BUILT. The
# worked example's whole identification (a latency profile of six fits)
# takes minutes under the sanitizers; its reading of the log runs here, its
# fits in the Release run.
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -E '^(Cli|IdentifyCli|BadInput|BadInputCorpus|Corpus|Hostile|HostileCorpus|Python|PyYaml|Mpi)[./]|_NOT_BUILT$|^RobotLog[.]IdentifiesTheLatency'
