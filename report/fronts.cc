#include "report/fronts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "io/csv_columns.h"
#include "report/gnuplot.h"

namespace twbmr {
namespace {

std::vector<FrontPoint> ReadFront(const std::string& path) {
  const std::array<const char*, 3> columns = {"overshoot_alpha_max", "front_settle_all", "peak_torque"};
  std::vector<FrontPoint> points;
  for (const CsvRow<3>& r : ReadCsvColumns(path, columns)) {
    points.push_back({CsvNumber(r.cells[0], path, r.line, columns[0]), CsvNumber(r.cells[1], path, r.line, columns[1]),
                      CsvNumber(r.cells[2], path, r.line, columns[2])});
  }
  return points;
}

std::string Label(const Front& f) { return f.limit > 0 ? fmt::format("{:g} N m per wheel", f.limit) : "no torque limit"; }

std::string Script(const std::vector<Front>& fronts) {
  std::string s = "set xlabel 'alpha overshoot bound (rad)'\n"
                  "set ylabel 'fastest settling within the bound (s)'\n"
                  "set title 'Overshoot fronts, re-tuned under each per-wheel torque limit'\n"
                  "set key top right\nplot ";
  for (std::size_t i = 0; i < fronts.size(); ++i) {
    s += fmt::format("{}{} using 1:7 with linespoints lw 2 pt 7 title {}", i ? ", " : "",
                     GnuplotQuote(fronts[i].folder + "/sweep.csv"), GnuplotQuote(Label(fronts[i])));
  }
  return s + "\n";
}

std::string Cell(const std::vector<FrontPoint>& points, double bound) {
  for (const FrontPoint& p : points) {
    if (p.bound == bound) return std::isnan(p.front) ? "no set within the bound" : fmt::format("{:.3f} s ({:.0f} N m)", p.front, p.peak);
  }
  return "";
}

}  // namespace

std::vector<Front> FindFronts(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<Front> fronts;
  if (fs::exists(dir + "/pareto/sweep.csv")) fronts.push_back({0, "pareto", ReadFront(dir + "/pareto/sweep.csv")});
  std::map<double, std::string, std::greater<>> limited;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const std::string prefix = "pareto_torque_";
    if (name.rfind(prefix, 0) != 0 || !fs::exists(e.path() / "sweep.csv")) continue;
    char* end = nullptr;
    const double limit = std::strtod(name.c_str() + prefix.size(), &end);
    if (end && *end == '\0' && limit > 0) limited[limit] = name;
  }
  for (const auto& [limit, folder] : limited) fronts.push_back({limit, folder, ReadFront(dir + "/" + folder + "/sweep.csv")});
  return fronts;
}

std::string FrontsScript(const std::vector<Front>& fronts) { return fronts.size() < 2 ? "" : Script(fronts); }

std::string FrontsSection(const std::vector<Front>& fronts, const std::string& failed) {
  if (fronts.size() < 2) return "";
  std::vector<double> bounds;
  for (const Front& f : fronts) {
    for (const FrontPoint& p : f.points) bounds.push_back(p.bound);
  }
  std::sort(bounds.begin(), bounds.end());
  bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "## Fronts a motor can drive\n\nThe balancing stage re-tuned at each overshoot bound "
                    "(`twbmr sweep --requirement overshoot_alpha`), without a torque limit and with every scenario's "
                    "per-wheel torque clamped (`--torque-limit`), tightest bound first: each bound's search starts from "
                    "the set kept for the bound before it and keeps that set unless it finds one that settles sooner. "
                    "Each cell is the fastest settling of any set of that sweep within the bound, with the peak torque "
                    "per wheel of the set kept for the bound.\n\n"
                    "| overshoot bound (rad) |");
  for (const Front& f : fronts) fmt::format_to(o, " {} (`{}/`) |", Label(f), f.folder);
  fmt::format_to(o, "\n|---:|{}\n", fmt::join(std::vector<std::string>(fronts.size(), "---:|"), ""));
  for (double b : bounds) {
    fmt::format_to(o, "| {} |", b);
    for (const Front& f : fronts) fmt::format_to(o, " {} |", Cell(f.points, b));
    fmt::format_to(o, "\n");
  }
  fmt::format_to(o, "\n{}\n", failed.empty() ? "![Overshoot fronts under torque limits](fronts.png)\n"
                                             : "(fronts.png is missing: " + failed + ")\n");
  return fmt::to_string(out);
}

}  // namespace twbmr
