// twbmr compare JOB [--controllers ftsmc,hsmc] [--seeds N] [--seed S] [--scenarios A,B] [--threads N] [--out DIR]
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "apps/command.h"
#include "base/interrupt.h"
#include "io/atomic_file.h"
#include "report/compare_figure.h"
#include "study/compare.h"

namespace twbmr {

std::function<int()> AddCompareCommand(CLI::App& app) {
  auto o = std::make_shared<CompareSpec>();
  CLI::App* sub = app.add_subcommand("compare", "Tune each controller from the same seeds and compare what each reaches");
  sub->add_option("JOB", o->job, "Job file (YAML) with a tuning: section")->required();
  sub->add_option("--controllers", o->controllers, "Controllers to compare (ftsmc, hsmc)")->delimiter(',')->capture_default_str();
  sub->add_option("--seeds", o->seeds, "Tunings per controller, from seeds S, S+1, ...")->check(CLI::Range(2, 1000))->capture_default_str();
  sub->add_option("--seed", o->seed, "The first seed (default: the job's tuning.seed)");
  sub->add_option("--scenarios", o->scenarios, "Scenarios compared (default: the job's compare* running its controller)")->delimiter(',');
  AddThreadsOption(sub, &o->threads, "Threads (0: all cores)")->capture_default_str();
  sub->add_option("--out", o->out, "Output directory")->capture_default_str();
  sub->add_flag("--quiet", o->quiet, "No progress");
  auto lanes = std::make_shared<int>(0);
  AddLanesOption(sub, lanes.get());
  return [o, lanes] {
    SetLanes(*lanes);
    InstallInterruptHandlers();
    const CompareResult r = CompareControllers(*o);
    if (r.interrupted) {
      std::cerr << "twbmr: compare interrupted; no table written (run it again: each seed's folder resumes from its checkpoint)\n";
      return InterruptExitStatus();
    }
    MakeDirectories(o->out, "output");
    WriteFileAtomically(o->out + "/compare.csv", FormatCompareCsv(r));
    WriteFileAtomically(o->out + "/compare.yaml", FormatCompareStudy(ToCompareStudy(r, o->job)));
    const std::string table = FormatCompareMarkdown(r);
    WriteFileAtomically(o->out + "/compare.md", "# Controllers compared\n\n" + table);
    // A metric no seed reached (settling that never came) has no point to draw.
    std::vector<ComparedMetric> metrics;
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      bool finite = false;
      for (const CompareCell& c : r.rows[i].cells) {
        for (double v : c.values) finite = finite || std::isfinite(v);
      }
      if (finite) metrics.push_back({r.rows[i].metric, static_cast<int>(i) + 3});
    }
    const std::string failed = DrawCompareFigure(o->out, r.controllers, metrics);
    if (!failed.empty()) std::cerr << "twbmr: warning: compare.png not drawn: " << failed << "\n";
    std::cout << table << fmt::format("wrote {0}/compare.csv, {0}/compare.yaml, {0}/compare.md and {0}/compare.png\n", o->out);
    return 0;
  };
}

}  // namespace twbmr
