#include "study/check_run.h"

#include <filesystem>
#include <iostream>
#include <vector>

#include <fmt/format.h>

#include "base/input_error.h"
#include "io/atomic_file.h"
#include "verify/regression.h"

namespace twbmr {
namespace {

// Adds a record to the file (new or not), recorded now; the other records
// keep their recorded values.
int RunInit(const RegressionCheckSpec& o) {
  namespace fs = std::filesystem;
  RegressionFile file;
  file.path = o.file;
  if (fs::exists(o.file)) file = LoadRegressionFile(o.file);
  const std::string name = o.name.empty() ? fs::path(o.init).stem().string() : o.name;
  for (const RegressionRecord& r : file.records) {
    if (r.name == name) throw InputError(o.file + ": a record named '" + name + "' is there already (give --name)");
  }
  RegressionFile added{o.file, {NewRecord(name, o.init, o.gains, o.file)}};
  std::vector<CheckRow> rows = RecordedRows(file);
  const std::vector<CheckRow> now = RunChecks(added);
  rows.insert(rows.end(), now.begin(), now.end());
  file.records.push_back(added.records.front());
  WriteFileAtomically(o.file, FormatRegressionFile(file, rows));
  for (const CheckRow& r : now) std::cout << fmt::format("{:<24} {:<28} {:>22.17g}\n", r.record, r.quantity, r.now);
  std::cout << fmt::format("recorded '{}' in {} ({} values); `twbmr check {}` checks them\n", name, o.file, now.size(), o.file);
  return 0;
}

}  // namespace

int CheckRegressionFile(const RegressionCheckSpec& o) {
  if (!o.init.empty()) return RunInit(o);
  const RegressionFile file = LoadRegressionFile(o.file);
  const std::vector<CheckRow> rows = RunChecks(file);
  std::cout << fmt::format("{:<24} {:<28} {:>22} {:>22} {:>11} {:>20} {}\n", "record", "quantity", "recorded", "now",
                           "difference", "tolerance", "verdict");
  int drifted = 0;
  for (const CheckRow& r : rows) {
    const bool ok = r.ok();
    drifted += ok ? 0 : 1;
    std::cout << fmt::format("{:<24} {:<28} {:>22.17g} {:>22.17g} {:>11.3g} {:>20} {}\n", r.record, r.quantity,
                             r.recorded, r.now, r.now - r.recorded,
                             fmt::format("rel {:.0e} abs {:.0e}", r.tolerance.rel, r.tolerance.abs),
                             ok ? "ok" : r.never_recorded ? "NOT RECORDED (run --update)" : "DRIFTED");
  }
  if (o.update) {
    WriteFileAtomically(o.file, FormatRegressionFile(file, rows));
    std::cout << fmt::format("updated {}: {} value(s) changed beyond tolerance\n", o.file, drifted);
    return 0;
  }
  std::cout << fmt::format("check: {} passed, {} failed\n", rows.size() - drifted, drifted);
  return drifted == 0 ? 0 : 1;
}

}  // namespace twbmr
