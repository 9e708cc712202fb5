#include "report/search_section.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <iterator>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "base/statistics.h"
#include "io/csv_columns.h"

namespace twbmr {
namespace {

std::string StartsTable(const std::string& path) {
  const std::array<const char*, 2> columns = {"stage", "best_cost"};
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> costs;
  for (const CsvRow<2>& r : ReadCsvColumns(path, columns)) {
    if (!costs.count(r.cells[0])) order.push_back(r.cells[0]);
    costs[r.cells[0]].push_back(CsvNumber(r.cells[1], path, r.line, columns[1]));
  }
  std::string s = "Where each stage's starts ended (`starts.csv`; successive halving, docs/search.md):\n\n"
                  "| stage | starts | best | median | worst |\n|---|---:|---:|---:|---:|\n";
  for (const std::string& stage : order) {
    const std::vector<double>& c = costs[stage];
    s += fmt::format("| {} | {} | {:.6g} | {:.6g} | {:.6g} |\n", stage, c.size(), *std::min_element(c.begin(), c.end()),
                     Median(c), *std::max_element(c.begin(), c.end()));
  }
  return s + "\n";
}

std::string SeedsTable(const std::string& path) {
  const std::array<const char*, 3> columns = {"seed", "final_cost", "is_best"};
  std::vector<double> costs;
  std::string rows;
  for (const CsvRow<3>& r : ReadCsvColumns(path, columns)) costs.push_back(CsvNumber(r.cells[1], path, r.line, columns[1]));
  if (costs.empty()) return "";
  const double best = *std::min_element(costs.begin(), costs.end()), worst = *std::max_element(costs.begin(), costs.end());
  std::size_t i = 0;
  for (const CsvRow<3>& r : ReadCsvColumns(path, columns)) {
    rows += fmt::format("| {} | {:.6g} | {:.1f} % | {} |\n", r.cells[0], costs[i], 100 * (costs[i] / best - 1),
                        r.cells[2] == "1" ? "this set" : "");
    ++i;
  }
  return fmt::format("The same job tuned from {} seeds (`seeds.csv`, `twbmr tune --seeds`): the worst ends {:.1f} % above "
                     "the best (median {:.6g}); this report's set is the best.\n\n"
                     "| seed | final cost | above the best | |\n|---:|---:|---:|---|\n{}\n",
                     costs.size(), 100 * (worst / best - 1), Median(costs), rows);
}

}  // namespace

std::string SearchSection(const std::string& dir) {
  namespace fs = std::filesystem;
  std::string s;
  if (fs::exists(dir + "/seeds.csv")) s += SeedsTable(dir + "/seeds.csv");
  if (fs::exists(dir + "/starts.csv")) s += StartsTable(dir + "/starts.csv");
  return s.empty() ? "" : "## The search\n\n" + s;
}

}  // namespace twbmr
