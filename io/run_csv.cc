#include "io/run_csv.h"

#include <iterator>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace twbmr {

std::array<double, kRunCsvColumns> RunCsvRow(const Sample& r) {
  const ControlOutput& c = r.control;
  return {r.t,  r.s[kX], r.s[kY], r.s[kBeta], r.s[kAlpha], r.s[kV],  r.s[kAlphaDot], r.s[kBetaDot], c.u1,
          c.u2, c.T_L,   c.T_R,   c.e_x,      c.e_y,       c.e_beta, r.ref.x_d,       r.ref.y_d,      r.ref.beta_d,
          r.wheel_L, r.wheel_R};
}

std::string RunCsvHeader() { return fmt::format("{}\n", fmt::join(kRunCsvNames, ",")); }

void AppendRunCsvLine(const Sample& r, std::string* out) {
  fmt::format_to(std::back_inserter(*out), "{}\n", fmt::join(RunCsvRow(r), ","));
}

std::string FormatRunCsv(const std::vector<Sample>& rows) {
  std::string out = RunCsvHeader();
  for (const Sample& r : rows) AppendRunCsvLine(r, &out);
  return out;
}

}  // namespace twbmr
