// Software in the loop for an exported C controller (`twbmr export --format
// c --check`): the generated files are compiled with a real compiler beside
// a replay driver, which is fed the readings and references of twbmr's own
// simulation of every scenario of the set's job; its torques are compared
// step by step with the simulator's controller.
#pragma once

#include <string>
#include <vector>

#include "core/run_metrics.h"
#include "io/c_controller.h"
#include "job/job.h"

namespace twbmr {

// How close the exported double controller's torques must be to the
// simulator's: relative, or in N m below 1 N m.
inline constexpr double kExportTolerance = 1e-9;

// The compiler and its flags, without the files: {"cc", "-std=c99", ...}.
using CompileCommand = std::vector<std::string>;

// cc (or the program named) in strict C99 with every warning an error.
CompileCommand StrictC99(const std::string& compiler);
// The same sources compiled as C++11 (g++ -std=c++11 -x c++ ...).
CompileCommand AsCpp11(const std::string& compiler);

struct ScenarioReplay {
  std::string scenario;
  int rows = 0;
  double max_difference = 0;  // N m, the largest |T_exported - T_simulator| over both wheels
  double max_relative = 0;    // the same over max(1 N m, |T_simulator|)
  double max_duty_difference = 0;  // with a voltage drive: the largest |NAME_duty - the duty of the readings|
};

// One scenario run in closed loop with the compiled controller in place of
// the simulator's (the plant, sensors and motor twbmr's), beside the
// simulator's own run.
struct ClosedLoopRun {
  std::string scenario;
  RunMetrics exported, simulator;
};

struct ExportCheck {
  bool compiled = false;
  std::string problem;  // why it did not compile or run (with the compiler's output), or ""
  std::vector<ScenarioReplay> scenarios;
  double seconds_per_step = 0;  // the generated step's time per call (when asked for)
  std::vector<ClosedLoopRun> closed_loop;

  double MaxRelative() const;
  double MaxDifference() const;
};

// Compiles c as `name` in precision with command, replays every scenario of
// job (with the deployed controller in place of the scenario's own) and
// compares. timing_repeats > 0 also times that many replays of all rows.
// Then the code, built as a shared library, runs each scenario in closed
// loop (closed_loop).
ExportCheck CheckCController(const DeployedController& c, const Job& job, const std::string& name,
                             CPrecision precision, const CompileCommand& command, int timing_repeats = 0);

}  // namespace twbmr
