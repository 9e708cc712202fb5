// twbmr bench: the simulation core, the tuner, identification, the batch
// evaluator or the search strategies, timed (study/benchmarks.h).
#include <memory>

#include "apps/command.h"
#include "study/benchmarks.h"

namespace twbmr {

std::function<int()> AddBenchCommand(CLI::App& app) {
  auto o = std::make_shared<BenchSpec>();
  CLI::App* sub = app.add_subcommand("bench", "Measure the simulation core (samples per second) or, with --tune, the tuner");
  sub->add_option("JOB", o->job, "Job file (YAML)")->capture_default_str();
  sub->add_option("--gains", o->gains, "Gain set file; default: the job's gains");
  sub->add_option("--scenario", o->scenario, "Scenario to run")->capture_default_str();
  sub->add_option("--repeat", o->repeat, "Number of runs")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_flag("--identify", o->identify, "Time the job's identification by both methods on its log");
  sub->add_option("--search", o->search,
                  "Compare the search strategies FILE lists (bench/search.yaml) at equal budgets over seeds");
  sub->add_option("--out", o->out, "Where --search writes its tables and figures")->capture_default_str();
  sub->add_option("--problems", o->problems, "With --search: only these problems of FILE, comma separated")->delimiter(',');
  sub->add_option("--strategies", o->strategies, "With --search: only these strategies of FILE, comma separated")->delimiter(',');
  AddThreadsOption(sub, &o->threads, "Threads of --search (0: all cores)");
  sub->add_option("--batches", o->batches, "Time this many empty batches through the batch evaluator (the MPI overhead "
                                          "of a batch under mpirun)")->check(CLI::PositiveNumber);
  sub->add_option("--batch-size", o->batch_size, "Tasks in each of --batches")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_flag("--tune", o->tune, "Time the job's tuning with 1 and 2 threads: evaluations per second and speedup");
  AddLanesOption(sub, &o->lanes);
  sub->add_option("--export", o->export_gains,
                  "Time the step of the C controller `export --format c` writes for this gain file (double and float)");
  sub->add_option("--cc", o->cc, "With --export: the C compiler")->capture_default_str();
  return [o] {
    SetLanes(o->lanes);
    return RunBench(*o);
  };
}

}  // namespace twbmr
