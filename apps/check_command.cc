// twbmr check FILE [--update]: recompute recorded cost values, exit 1 on drift.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "apps/command.h"
#include "io/atomic_file.h"
#include "report/regression.h"

namespace twbmr {
namespace {

struct CheckOptions {
  std::string file;
  bool update = false;
};

int RunCheck(const CheckOptions& o) {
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
                             ok ? "ok" : "DRIFTED");
  }
  if (o.update) {
    WriteFileAtomically(o.file, FormatRegressionFile(file, rows));
    std::cout << fmt::format("updated {}: {} value(s) changed beyond tolerance\n", o.file, drifted);
    return 0;
  }
  std::cout << fmt::format("check: {} passed, {} failed\n", rows.size() - drifted, drifted);
  return drifted == 0 ? 0 : 1;
}

}  // namespace

std::function<int()> AddCheckCommand(CLI::App& app) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* sub = app.add_subcommand("check", "Recompute the cost values a regression file records; exit 1 on drift");
  sub->add_option("FILE", o->file, "Regression file (YAML), e.g. configs/regression.yaml")->required();
  sub->add_flag("--update", o->update, "Rewrite the records with the values now, on purpose");
  return [o] { return RunCheck(*o); };
}

}  // namespace twbmr
