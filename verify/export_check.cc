#include "verify/export_check.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/private_folder.h"
#include "base/program.h"
#include "core/actuator.h"
#include "core/lanes.h"
#include "core/lowpass.h"
#include "core/simulator.h"
#include "objectives/metrics.h"
#include "io/atomic_file.h"

namespace twbmr {
namespace {

// The replay driver: per run an int row count, then rows of
// NAME_READING_SIZE + NAME_REFERENCE_SIZE doubles (reading, reference); it writes T_L, T_R per row as doubles, and after
// them the two duties where the controller has NAME_duty. With a third
// argument R it then steps through all rows R more times and prints the
// seconds per step. It allocates; the controller does not.
const char* kDriver = R"(#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "$N.h"

#define ROW ($N_READING_SIZE + $N_REFERENCE_SIZE)

static double replay(const double *rows, const int *counts, int runs, FILE *out) {
  double sum = 0;
  int r, k, i;
  for (r = 0; r < runs; ++r) {
    $N_state s;
    $N_init(&s);
    for (k = 0; k < counts[r]; ++k, rows += ROW) {
      $R reading[$N_READING_SIZE], reference[$N_REFERENCE_SIZE], t[$N_TORQUE_SIZE];
      double torque[$N_TORQUE_SIZE];
      for (i = 0; i < $N_READING_SIZE; ++i) reading[i] = ($R)rows[i];
      for (i = 0; i < $N_REFERENCE_SIZE; ++i) reference[i] = ($R)rows[$N_READING_SIZE + i];
      $N_step(&s, reading, reference, t);
      torque[0] = t[0];
      torque[1] = t[1];
      sum += torque[0];
      if (out && fwrite(torque, sizeof torque, 1, out) != 1) exit(3);
#ifdef $N_HAS_DUTY
      {
        $R d[$N_TORQUE_SIZE];
        double duty[$N_TORQUE_SIZE];
        $N_duty(&s, t, d);
        duty[0] = d[0];
        duty[1] = d[1];
        if (out && fwrite(duty, sizeof duty, 1, out) != 1) exit(3);
      }
#endif
    }
  }
  return sum;
}

int main(int argc, char **argv) {
  FILE *in, *out;
  double *rows = 0;
  int *counts = 0;
  int runs = 0, count, total = 0;
  if (argc < 3) return 2;
  in = fopen(argv[1], "rb");
  out = fopen(argv[2], "wb");
  if (!in || !out) return 2;
  while (fread(&count, sizeof count, 1, in) == 1) {
    counts = (int *)realloc(counts, sizeof(int) * (size_t)(runs + 1));
    rows = (double *)realloc(rows, sizeof(double) * ROW * (size_t)(total + count));
    if (!counts || !rows) return 3;
    if (fread(rows + ROW * (size_t)total, sizeof(double) * ROW, (size_t)count, in) != (size_t)count) return 3;
    counts[runs++] = count;
    total += count;
  }
  replay(rows, counts, runs, out);
  if (fclose(out) != 0) return 3;
  if (argc > 3) {
    const int repeats = atoi(argv[3]);
    int i;
    double sum = 0;
    const clock_t start = clock();
    for (i = 0; i < repeats; ++i) sum += replay(rows, counts, runs, 0);
    printf("%.6e %g\n", (double)(clock() - start) / CLOCKS_PER_SEC / ((double)repeats * total), sum);
  }
  free(rows);
  free(counts);
  return 0;
}
)";

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Runs argv in dir with its output to dir/log; "" when it exited 0, else why, with the log.
std::string Run(const std::vector<std::string>& argv, const std::string& dir, const std::string& log) {
  const std::string path = dir + "/" + log;
  const int fd = OpenRegularFile(path, O_WRONLY | O_CREAT | O_TRUNC);
  if (fd < 0) throw InputError(path + ": cannot write: " + std::strerror(errno));
  const ProgramResult result = RunProgram(argv, dir, fd);
  ::close(fd);
  if (result.started && result.exit_status == 0) return "";
  std::string output = ReadAll(path);
  if (output.size() > 4000) output = output.substr(0, 4000) + "\n...";
  return result.problem + (output.empty() ? "" : ":\n" + output);
}

// The scenario as the exported controller runs it: its plant, sensors and
// motor, with the deployed controller's options (the plant's substeps kept).
Scenario WithDeployedController(const Scenario& sc, const ControllerOptions& deployed) {
  Scenario s = sc;
  s.controller = deployed;
  s.controller.substeps = sc.controller.substeps;
  return s;
}

// The duty a voltage-driven motor needs for the controller's torques, from
// the readings as the controller filters them (docs/model.md §12, §13):
// d = clamp((T + k omega) / T_s, -1, 1), omega the wheel speeds of the
// filtered reading, k = T_s / w_0.
class DutyOfReadings {
 public:
  DutyOfReadings(const DeployedController& c, const Scenario& sc) : c_(c) {
    for (int i = 0; i < kStateSize; ++i) a_[i] = LowpassCoefficient(sc.controller.lowpass[static_cast<std::size_t>(i)], sc.controller.Ts);
  }
  std::array<double, 2> Next(const State& h, const ControlOutput& u) {
    for (int i = 0; i < kStateSize; ++i) y_[i] = started_ && a_[i] < 1 ? LowpassStep(y_[i], h[i], a_[i]) : h[i];
    started_ = true;
    const MotorModel& m = c_.tuned.motor;
    const auto [omega_L, omega_R] = WheelSpeeds(y_[kV], y_[kAlphaDot], y_[kBetaDot], c_.plant.R, c_.plant.D);
    const double k = m.stall_torque / m.no_load_speed;
    return {ClampTorque((u.T_L + k * omega_L) / m.stall_torque, -1.0, 1.0),
            ClampTorque((u.T_R + k * omega_R) / m.stall_torque, -1.0, 1.0)};
  }

 private:
  const DeployedController& c_;
  double a_[kStateSize];
  State y_ = State::Zero();
  bool started_ = false;
};

// |a - b|; NaN is a singular step: 0 where both are, the largest difference
// where one is.
double Difference(double a, double b) {
  const bool alike = a == b || (std::isnan(a) && std::isnan(b));
  return alike ? 0.0 : std::isnan(a - b) ? HUGE_VAL : std::abs(a - b);
}

template <class T>
void AppendRaw(std::string* bytes, const T& value) {
  bytes->append(reinterpret_cast<const char*>(&value), sizeof value);
}

// The compiled controller loaded from its shared library, stepped in the
// simulator's loop. Its state lives in a buffer larger than any NAME_state
// (eighteen reals and an int).
class LoadedController final : public ExternalController {
 public:
  LoadedController(const std::string& library, const std::string& name, CPrecision precision)
      : float_(precision == CPrecision::kFloat), handle_(::dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL)) {
    if (!handle_) throw std::runtime_error(library + ": cannot load: " + ::dlerror());
    Symbol(name + "_init", &init_);
    Symbol(name + "_step", &step_);
  }
  ~LoadedController() { ::dlclose(handle_); }
  LoadedController(const LoadedController&) = delete;
  LoadedController& operator=(const LoadedController&) = delete;

  void Reset() { init_(state_); }
  void Step(const double reading[kStateSize], const ReferenceSample& ref, double torque[2]) override {
    const std::array<double, kReferenceSize> vector = ReferenceVector(ref);
    const double* r = vector.data();
    if (!float_) {
      reinterpret_cast<void (*)(void*, const double*, const double*, double*)>(step_)(state_, reading, r, torque);
      return;
    }
    float h[kStateSize], rf[kReferenceSize], t[kNumWheels];
    for (int i = 0; i < kStateSize; ++i) h[i] = static_cast<float>(reading[i]);
    for (int i = 0; i < kReferenceSize; ++i) rf[i] = static_cast<float>(r[i]);
    reinterpret_cast<void (*)(void*, const float*, const float*, float*)>(step_)(state_, h, rf, t);
    torque[0] = t[0];
    torque[1] = t[1];
  }

 private:
  // dlsym's object pointer as a function pointer (POSIX allows it; copied, since C++ casts may not).
  template <class F>
  void Symbol(const std::string& name, F* out) {
    void* symbol = ::dlsym(handle_, name.c_str());
    if (!symbol) throw std::runtime_error(name + ": not in the compiled controller");
    std::memcpy(out, &symbol, sizeof symbol);
  }

  bool float_;
  void* handle_;
  void (*init_)(void*) = nullptr;
  void (*step_)() = nullptr;
  alignas(64) unsigned char state_[1024] = {};
};

// Each scenario with the compiled controller in the loop, and the simulator's own run.
std::vector<ClosedLoopRun> RunClosedLoops(const DeployedController& c, const std::vector<Scenario>& scenarios,
                                          const std::string& library, const std::string& name, CPrecision precision) {
  LoadedController loaded(library, name, precision);
  std::vector<ClosedLoopRun> out;
  const Bands bands;
  for (const Scenario& sc : scenarios) {
    loaded.Reset();
    LaneBatchOptions options;
    options.bands = &bands;
    options.external = &loaded;
    const LaneResult r = RunBatch(c.plant, {LaneRun{&sc, &c.set.gains}}, options).front();
    out.push_back({sc.name, FinishMetrics(r.sums, sc.duration, r.summary.outcome), EvaluateScenario(c.plant, c.set.gains, sc, bands)});
  }
  return out;
}

}  // namespace

CompileCommand StrictC99(const std::string& compiler) {
  return {compiler, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2"};
}

CompileCommand AsCpp11(const std::string& compiler) {
  return {compiler, "-std=c++11", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", "-x", "c++"};
}

double ExportCheck::MaxRelative() const {
  double m = 0;
  for (const ScenarioReplay& s : scenarios) m = std::max(m, s.max_relative);
  return m;
}

double ExportCheck::MaxDifference() const {
  double m = 0;
  for (const ScenarioReplay& s : scenarios) m = std::max(m, s.max_difference);
  return m;
}

ExportCheck CheckCController(const DeployedController& c, const Job& job, const std::string& name,
                             CPrecision precision, const CompileCommand& command, int timing_repeats) {
  const char* tmp = std::getenv("TMPDIR");
  const PrivateFolder folder(tmp && *tmp ? tmp : "/tmp", "twbmr-export");
  const std::string& dir = folder.path();
  const CController code = FormatCController(c, name, precision);
  WriteFileAtomically(dir + "/" + name + ".h", code.header);
  WriteFileAtomically(dir + "/" + name + ".c", code.source);
  WriteFileAtomically(dir + "/replay.c", FillCTemplate(kDriver, name, precision));

  ExportCheck check;
  std::vector<std::vector<Sample>> runs;
  std::vector<Scenario> scenarios;
  std::string readings;
  for (const Scenario& sc : job.scenarios) {
    if (sc.excitation.active()) continue;  // the simulator adds known torques to the controller's there
    scenarios.push_back(WithDeployedController(sc, c.controller));
    runs.push_back(RecordRun(c.plant, c.set.gains, scenarios.back()));
    check.scenarios.push_back({sc.name, static_cast<int>(runs.back().size()), 0, 0});
    AppendRaw(&readings, static_cast<int>(runs.back().size()));
    for (const Sample& row : runs.back()) {
      const State& h = sc.sensors.present ? row.seen : row.s;
      for (int i = 0; i < kStateSize; ++i) AppendRaw(&readings, h[i]);
      for (const double r : ReferenceVector(row.ref)) AppendRaw(&readings, r);
    }
  }
  WriteFileAtomically(dir + "/readings.bin", readings);

  CompileCommand compile = command;
  for (const char* arg : {"-o", "replay"}) compile.push_back(arg);
  compile.push_back(name + ".c");
  compile.push_back("replay.c");
  for (const char* arg : {"-x", "none", "-lm"}) compile.push_back(arg);
  check.problem = Run(compile, dir, "compile.log");
  if (!check.problem.empty()) return check;
  check.compiled = true;
  std::vector<std::string> replay = {dir + "/replay", "readings.bin", "torques.bin"};
  if (timing_repeats > 0) replay.push_back(std::to_string(timing_repeats));
  check.problem = Run(replay, dir, "replay.log");
  if (!check.problem.empty()) return check;
  if (timing_repeats > 0) check.seconds_per_step = std::atof(ReadAll(dir + "/replay.log").c_str());

  const std::string torques = ReadAll(dir + "/torques.bin");
  const bool duty = c.tuned.VoltageDrive();
  std::size_t at = 0;
  // The next two doubles the replay wrote; false past its end.
  const auto next_pair = [&](double out[2]) {
    if (at + 2 * sizeof(double) > torques.size()) return false;
    std::memcpy(out, torques.data() + at, 2 * sizeof(double));
    at += 2 * sizeof(double);
    return true;
  };
  for (std::size_t r = 0; r < runs.size(); ++r) {
    DutyOfReadings expected(c, scenarios[r]);
    for (const Sample& row : runs[r]) {
      double t[2];
      if (!next_pair(t)) {
        check.problem = "the replay wrote fewer torques than it was given rows";
        return check;
      }
      ScenarioReplay& s = check.scenarios[r];
      for (const auto& [exported, simulated] : {std::pair{t[0], row.control.T_L}, std::pair{t[1], row.control.T_R}}) {
        const double d = Difference(exported, simulated);
        s.max_difference = std::max(s.max_difference, d);
        s.max_relative = std::max(s.max_relative, d / std::max(1.0, std::abs(simulated)));
      }
      if (!duty) continue;
      double exported[2];
      if (!next_pair(exported)) {
        check.problem = "the replay wrote fewer duties than it was given rows";
        return check;
      }
      const std::array<double, 2> want = expected.Next(scenarios[r].sensors.present ? row.seen : row.s, row.control);
      for (int i = 0; i < 2; ++i) s.max_duty_difference = std::max(s.max_duty_difference, Difference(exported[i], want[i]));
    }
  }

  CompileCommand shared = command;
  for (const char* arg : {"-shared", "-fPIC", "-o"}) shared.push_back(arg);
  shared.push_back("lib" + name + ".so");
  shared.push_back(name + ".c");
  for (const char* arg : {"-x", "none", "-lm"}) shared.push_back(arg);
  check.problem = Run(shared, dir, "shared.log");
  if (!check.problem.empty()) return check;
  try {
    check.closed_loop = RunClosedLoops(c, scenarios, dir + "/lib" + name + ".so", name, precision);
  } catch (const std::runtime_error& e) {
    check.problem = e.what();
  }
  return check;
}

}  // namespace twbmr
