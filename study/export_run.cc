#include "study/export_run.h"

#include <cstdlib>
#include <iostream>

#include <fmt/format.h>

#include "base/input_error.h"
#include "io/atomic_file.h"
#include "io/c_controller.h"
#include "io/gain_export.h"
#include "objectives/metrics.h"
#include "verify/export_check.h"

namespace twbmr {
namespace {

// The compiler of --check: --cc, else $CC, else cc.
std::string Compiler(const ExportSpec& o) {
  if (!o.cc.empty()) return o.cc;
  const char* cc = std::getenv("CC");
  return cc && *cc ? cc : "cc";
}

// --check: the generated code compiled and replayed against the simulator.
// Exit 0 when every torque agrees to 1e-9 (double), 1 when it does not or
// the code does not compile, 3 when no compiler could be started.
int CheckExport(const ExportSpec& o, const DeployedController& c, const Job& job, CPrecision precision) {
  const std::string compiler = Compiler(o);
  const ExportCheck check = CheckCController(c, job, o.node, precision, StrictC99(compiler));
  if (!check.compiled) {
    std::cerr << "twbmr: check: " << check.problem << "\n";
    return check.problem.find("not found") != std::string::npos ? 3 : 1;
  }
  if (!check.problem.empty()) {
    std::cerr << "twbmr: check: " << check.problem << "\n";
    return 1;
  }
  std::cout << "scenario,rows,max_torque_difference_Nm,max_relative\n";
  for (const ScenarioReplay& s : check.scenarios) {
    std::cout << s.scenario << "," << s.rows << "," << fmt::format("{:.3e},{:.3e}", s.max_difference, s.max_relative) << "\n";
  }
  std::cout << "\nclosed loop (the compiled controller in the simulator's loop / the simulator's own controller):\n"
               "scenario,outcome,settle_all_s,overshoot_alpha_rad,chatter_u1_late_Nm_per_s,chatter_u2_late_Nm_per_s\n";
  for (const ClosedLoopRun& r : check.closed_loop) {
    const RunMetrics &e = r.exported, &s = r.simulator;
    std::cout << fmt::format("{},{} / {},{:.4g} / {:.4g},{:.4g} / {:.4g},{:.4g} / {:.4g},{:.4g} / {:.4g}\n", r.scenario,
                             OutcomeName(e.outcome), OutcomeName(s.outcome), ReportedMetric(e, "settle_all"),
                             ReportedMetric(s, "settle_all"), e.overshoot_alpha, s.overshoot_alpha, e.chatter_u1_late,
                             s.chatter_u1_late, e.chatter_u2_late, s.chatter_u2_late);
  }
  std::cerr << fmt::format("checked {} ({} with {} -std=c99 -Wall -Wextra -Werror -pedantic) against the simulator on {} "
                           "scenarios: largest torque difference {:.3e} N m ({:.3e} relative)\n",
                           o.node, CRealType(precision), compiler, check.scenarios.size(), check.MaxDifference(),
                           check.MaxRelative());
  if (precision == CPrecision::kDouble && check.MaxRelative() > kExportTolerance) {
    std::cerr << "twbmr: check: NOT met: the exported controller differs from the simulator's by more than 1e-9\n";
    return 1;
  }
  if (c.tuned.VoltageDrive()) {
    double worst = 0;
    for (const ScenarioReplay& s : check.scenarios) worst = std::max(worst, s.max_duty_difference);
    std::cerr << fmt::format("checked {}_duty against the duty of the filtered readings: largest difference {:.3e}\n", o.node,
                             worst);
    if (precision == CPrecision::kDouble && !(worst <= kExportTolerance)) {
      std::cerr << "twbmr: check: NOT met: the exported duty differs from the motor's by more than 1e-9\n";
      return 1;
    }
  }
  return 0;
}

int RunCExport(const ExportSpec& o) {
  CPrecision precision{};
  if (!ParseCPrecision(o.precision, &precision)) {
    throw InputError("--precision: expected double or float, got '" + o.precision + "'");
  }
  if (o.out.empty() || o.out == "-") throw InputError("--out: --format c writes two files: name their folder");
  Job job;
  const DeployedController c = DeployGainFile(o.gains, o.job, o.plant, o.identified, &job);
  for (const std::string& w : job.warnings) std::cerr << "twbmr: warning: " << w << "\n";
  const CController code = FormatCController(c, o.node, precision);
  MakeDirectories(o.out, "output");
  const std::string header = o.out + "/" + o.node + ".h", source = o.out + "/" + o.node + ".c";
  RequireRegularOrAbsent(header);
  RequireRegularOrAbsent(source);
  WriteFileAtomically(header, code.header);
  WriteFileAtomically(source, code.source);
  std::cerr << "exported " << o.gains << " as C (" << o.precision << ") to " << header << " and " << source << "\n";
  return o.check ? CheckExport(o, c, job, precision) : 0;
}

}  // namespace

int ExportGainSet(const ExportSpec& o) {
  const std::string problem = ExportNameProblem(o.node);
  if (!problem.empty()) {
    throw InputError("--node: '" + o.node + "' " + problem +
                     "; it names the ROS 2 node, the header's namespace and the C code's prefix");
  }
  if (o.format == "c") return RunCExport(o);
  if (o.check) throw InputError("--check: only --format c is compiled and checked");
  ExportFormat format{};
  if (!ParseExportFormat(o.format, &format)) {
    throw InputError("--format: expected ros2, json, cpp or c, got '" + o.format + "'");
  }
  Job job;
  const DeployedController c = DeployGainFile(o.gains, o.job, o.plant, o.identified, &job);
  for (const std::string& w : job.warnings) std::cerr << "twbmr: warning: " << w << "\n";
  const std::string text = FormatExport(c, format, o.node);
  if (o.out.empty() || o.out == "-") {
    std::cout << text;
  } else {
    WriteFileAtomically(o.out, text);
    std::cerr << "exported " << o.gains << " as " << o.format << " to " << o.out << "\n";
  }
  return 0;
}

}  // namespace twbmr
