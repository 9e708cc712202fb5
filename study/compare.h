// `twbmr compare JOB --controllers ftsmc,hsmc --seeds N`: a fair comparison
// of controllers. Each controller's own free gains are tuned through the
// job's stages, cost and budget from the same N seeds (HSMC has no terminal
// terms: c2 and c4 are held at 0 and not searched), and each tuned set runs
// the comparison scenarios under its own controller. Per controller and
// metric: the median over the seeds with a bootstrap 95 % interval; between
// the first two controllers, the two-sided Mann-Whitney U test.
#pragma once

#include <string>
#include <vector>

#include "io/compare_file.h"
#include "job/job.h"

namespace twbmr {

struct CompareSpec {
  std::string job;
  std::vector<std::string> controllers = {"ftsmc", "hsmc"};
  int seeds = 8;
  std::string seed;                   // the first seed; empty: the job's tuning.seed
  std::vector<std::string> scenarios; // empty: the job's scenarios named compare* that keep the job's controller
  int threads = 0;
  std::string out = "compare_out";
  bool quiet = false;
};

// One metric of one controller over the seeds.
struct CompareCell {
  std::vector<double> values;  // one per seed
  double median = 0, low = 0, high = 0;  // the median and its bootstrap 95 % interval
};

struct CompareRow {
  std::string metric;            // "cost", or "SCENARIO.METRIC"
  std::vector<CompareCell> cells;  // one per controller
  double u = 0, p = 1;           // Mann-Whitney between the first two controllers
  bool exact = false;
};

struct CompareResult {
  std::vector<std::string> controllers;
  std::vector<unsigned long long> seeds;
  std::vector<CompareRow> rows;
  bool interrupted = false;  // a signal stopped a tuning: the table is incomplete and not to be written
};

// The job as controller `type` (ftsmc or hsmc) tunes it: every scenario that
// runs the job's controller runs this one; for hsmc the terminal gains c2
// and c4 are 0, held in every stage and searched in none.
Job AsController(const Job& job, const std::string& type);

// Runs the study (tunings into OUT/CONTROLLER/seeds/seed_S) and returns its table.
CompareResult CompareControllers(const CompareSpec& spec);

// The metrics the study compares in each scenario.
inline const std::vector<std::string> kComparedMetrics = {"settle_alpha", "overshoot_alpha", "settle_all"};

// OUT/compare.csv (one row a controller and seed), the summary of
// OUT/compare.yaml (io/compare_file.h: medians, intervals, U and p) and
// OUT/compare.md.
std::string FormatCompareCsv(const CompareResult& r);
CompareStudy ToCompareStudy(const CompareResult& r, const std::string& job);
std::string FormatCompareMarkdown(const CompareResult& r);

}  // namespace twbmr
