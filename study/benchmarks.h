// twbmr bench [JOB] [--scenario NAME] [--repeat N] [--lanes N]: lane-steps
// (controller samples of one run) per second of the simulation core with its
// metrics, one thread, no I/O.
// twbmr bench JOB --tune: the job's whole tuning with 1 and then 2 threads in
// one run: cost evaluations per second, the speedup, and whether the gains
// are identical.
// twbmr bench JOB --identify: the job's identification by both methods on
// its log, one thread. Every mode ends with the process's peak memory.
#pragma once

#include <string>
#include <vector>

namespace twbmr {

struct BenchSpec {
  std::string job = "configs/paper.yaml";
  std::string gains;
  std::string scenario = "balance";
  int repeat = 200;
  bool tune = false;
  bool identify = false;
  std::string search;  // a search benchmark file
  std::string out = "search_bench";
  std::vector<std::string> problems, strategies;  // of --search: a subset
  int threads = 0;
  int batches = 0;     // time this many empty batches through the batch evaluator
  int batch_size = 8;  // tasks in each
  int lanes = 0;       // runs per vector; 0: the machine's width
  std::string export_gains;  // time the C controller `export --format c` writes for this gain file
  std::string cc = "cc";     // and compile it with this compiler
};

// Runs the benchmark the spec asks for and prints its figures, one
// "name: value" line each; returns the exit status.
int RunBench(const BenchSpec& spec);

}  // namespace twbmr
