#include "io/log_csv.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "base/input_error.h"
#include "io/csv_columns.h"
#include "io/fccp.h"

namespace twbmr {
namespace {

using CsvReader = io::CSVReader<kNumLogSignals, io::trim_chars<' ', '\t', '\r'>, io::no_quote_escape<','>>;

[[noreturn]] void Fail(const std::string& file, unsigned line, const std::string& column, const std::string& problem) {
  throw InputError(fmt::format("{}:{}: column {}: {}", file, line, column, problem));
}

// A finite number filling the whole field, else an InputError.
double ParseNumber(const char* text, const std::string& file, unsigned line, const std::string& column) {
  if (text == nullptr || *text == '\0') Fail(file, line, column, "empty field, expected a number");
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0') Fail(file, line, column, fmt::format("expected a number, got '{}'", text));
  if (!std::isfinite(value)) Fail(file, line, column, fmt::format("expected a finite number, got '{}'", text));
  return value;
}

// The file's first line, for messages about its header.
std::string HeaderLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line.size() > 300 ? line.substr(0, 300) + "..." : line;
}

bool Named(const LogLayout& layout, int signal) { return !layout.columns[signal].column.empty(); }

// The column name the parser looks for: the layout's, or for a signal it
// does not read a name with the separator in it, which no column can have.
std::string LookedFor(const LogLayout& layout, int signal) {
  return Named(layout, signal) ? layout.columns[signal].column : std::string(",") + kLogSignalNames[signal];
}

void CheckHeader(const CsvReader& in, const std::string& path, const LogLayout& layout) {
  for (int i = 0; i < kNumLogSignals; ++i) {
    const LogColumn& c = layout.columns[i];
    if (!Named(layout, i) || in.has_column(c.column)) continue;
    if (c.where.empty() && !kLogSignalRequired[i]) continue;  // the default layout's optional pose
    if (c.where.empty()) {
      throw InputError(fmt::format("{}:1: missing column '{}' (a log needs t, v, alpha, alpha_dot, beta_dot, T_L, T_R; "
                                   "name a robot's columns with identify.columns); the header is: {}",
                                   path, c.column, HeaderLine(path)));
    }
    throw InputError(fmt::format("{}: the log {} has no column '{}' for {}; its header is: {}", c.where, path, c.column,
                                 kLogSignalNames[i], HeaderLine(path)));
  }
}

std::string DescribeColumn(int signal, const LogColumn& c) {
  std::string s = c.column == kLogSignalNames[signal] ? c.column : fmt::format("{} <- {}", kLogSignalNames[signal], c.column);
  if (c.scale != 1) s += fmt::format(" x {:.6g}", c.scale);
  if (c.offset != 0) s += fmt::format(" {:+.6g}", c.offset);
  return s;
}

}  // namespace

LogData ReadLog(const std::string& path, const LogLayout& layout) {
  LogData log;
  log.file = path;
  RejectNulBytesInFile(path);
  std::vector<double>* values[kNumLogSignals] = {&log.t, &log.x, &log.y, &log.beta, &log.alpha, &log.v,
                                                 &log.alpha_dot, &log.beta_dot, &log.T_L, &log.T_R};
  try {
    CsvReader in(path);
    in.read_header(io::ignore_extra_column | io::ignore_missing_column, LookedFor(layout, 0), LookedFor(layout, 1),
                   LookedFor(layout, 2), LookedFor(layout, 3), LookedFor(layout, 4), LookedFor(layout, 5),
                   LookedFor(layout, 6), LookedFor(layout, 7), LookedFor(layout, 8), LookedFor(layout, 9));
    CheckHeader(in, path, layout);
    bool read[kNumLogSignals];
    for (int i = 0; i < kNumLogSignals; ++i) {
      read[i] = Named(layout, i) && in.has_column(layout.columns[i].column);
      if (read[i]) log.columns.push_back(DescribeColumn(i, layout.columns[i]));
    }
    log.has_pose = read[kLogSigX] && read[kLogSigY] && read[kLogSigBeta];
    char* f[kNumLogSignals];
    for (;;) {
      std::fill(f, f + kNumLogSignals, nullptr);
      if (!in.read_row(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8], f[9])) break;
      const unsigned line = in.get_file_line();
      for (int i = 0; i < kNumLogSignals; ++i) {
        if (!read[i]) continue;
        const LogColumn& c = layout.columns[i];
        values[i]->push_back(c.scale * ParseNumber(f[i], path, line, c.column) + c.offset);
      }
      const int k = log.size() - 1;
      if (k > 0 && !(log.t[k] > log.t[k - 1])) {
        Fail(path, line, layout.columns[kLogT].column,
             fmt::format("time must increase, got {} s after {} s", log.t[k], log.t[k - 1]));
      }
    }
  } catch (const io::error::header_missing&) {
    throw InputError(fmt::format("{}:1: empty file, expected a CSV header (t, v, alpha, ...)", path));
  } catch (const io::error::duplicated_column_in_header& e) {
    std::string key;
    for (const LogColumn& c : layout.columns) {
      if (c.column == e.column_name && !c.where.empty()) key = " (named by " + c.where + ")";
    }
    throw InputError(fmt::format("{}:1: column '{}' appears twice in the header{}; the header is: {}", path,
                                 e.column_name, key, HeaderLine(path)));
  } catch (const io::error::too_few_columns& e) {
    throw InputError(fmt::format("{}:{}: fewer fields than the header has columns (a truncated line?)", path, e.file_line));
  } catch (const io::error::too_many_columns& e) {
    throw InputError(fmt::format("{}:{}: more fields than the header has columns", path, e.file_line));
  } catch (const io::error::base& e) {
    // The parser's own messages name the file and the line.
    throw InputError(fmt::format("{}: {}", path, e.what()));
  }
  if (log.size() < kMinLogSamples) {
    throw InputError(fmt::format("{}:{}: ends after {} samples, too few to identify from (at least {})", path,
                                 log.size() + 1, log.size(), kMinLogSamples));
  }
  if (!log.has_pose) log.x.clear(), log.y.clear(), log.beta.clear();
  FindSegments(&log, layout.max_gap);
  return log;
}

std::string LogSummary(const LogData& log) {
  std::vector<std::string> segments;
  for (const auto& [first, last] : log.segments) {
    segments.push_back(fmt::format("rows {}-{} ({:.3g} s)", first + 2, last + 1, log.t[last - 1] - log.t[first]));
  }
  return fmt::format("{}: {} rows, period {:.4g} ms median ({:.4g} to {:.4g} ms); columns {}; {} segment{}: {}", log.file,
                     log.size(), 1e3 * log.Ts, 1e3 * log.period_min, 1e3 * log.period_max, fmt::join(log.columns, ", "),
                     log.segments.size(), log.segments.size() == 1 ? "" : "s", fmt::join(segments, ", "));
}

std::string FormatLogCsv(const LogData& log, const LogLayout& layout) {
  const std::vector<double>* values[kNumLogSignals] = {&log.t, &log.x, &log.y, &log.beta, &log.alpha, &log.v,
                                                       &log.alpha_dot, &log.beta_dot, &log.T_L, &log.T_R};
  std::string out;
  if (layout.where.empty()) {
    out = log.has_pose ? "t,x,y,beta,alpha,v,alpha_dot,beta_dot,u1,u2,T_L,T_R\n" : "t,alpha,v,alpha_dot,beta_dot,u1,u2,T_L,T_R\n";
    for (int k = 0; k < log.size(); ++k) {
      if (log.has_pose) {
        fmt::format_to(std::back_inserter(out), "{:.9g},{:.9g},{:.9g},{:.9g},", log.t[k], log.x[k], log.y[k], log.beta[k]);
      } else {
        fmt::format_to(std::back_inserter(out), "{:.9g},", log.t[k]);
      }
      fmt::format_to(std::back_inserter(out), "{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", log.alpha[k],
                     log.v[k], log.alpha_dot[k], log.beta_dot[k], log.u1(k), log.u2(k), log.T_L[k], log.T_R[k]);
    }
    return out;
  }
  std::vector<int> written;
  for (int i = 0; i < kNumLogSignals; ++i) {
    if (!layout.columns[i].column.empty() && !values[i]->empty()) written.push_back(i);
  }
  for (std::size_t j = 0; j < written.size(); ++j) out += (j ? "," : "") + layout.columns[written[j]].column;
  out += "\n";
  for (int k = 0; k < log.size(); ++k) {
    for (std::size_t j = 0; j < written.size(); ++j) {
      const LogColumn& c = layout.columns[written[j]];
      fmt::format_to(std::back_inserter(out), "{}{:.10g}", j ? "," : "", ((*values[written[j]])[k] - c.offset) / c.scale);
    }
    out += "\n";
  }
  return out;
}

}  // namespace twbmr
