#include "io/log_csv.h"

#include "io/csv_columns.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <memory>

#include <fmt/format.h>


#include "base/input_error.h"
#include "io/fccp.h"

namespace twbmr {
namespace {

constexpr int kColumns = 10;
using CsvReader = io::CSVReader<kColumns, io::trim_chars<' ', '\t', '\r'>, io::no_quote_escape<','>>;
constexpr const char* kColumnNames[kColumns] = {"t", "x", "y", "beta", "alpha", "v", "alpha_dot", "beta_dot", "T_L", "T_R"};
constexpr bool kRequired[kColumns] = {true, false, false, false, true, true, true, true, true, true};

[[noreturn]] void Fail(const std::string& file, unsigned line, const std::string& column, const std::string& problem) {
  throw InputError(fmt::format("{}:{}: column {}: {}", file, line, column, problem));
}

// A finite number filling the whole field, else an InputError.
double ParseNumber(const char* text, const std::string& file, unsigned line, const char* column) {
  if (text == nullptr || *text == '\0') Fail(file, line, column, "empty field, expected a number");
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0') Fail(file, line, column, fmt::format("expected a number, got '{}'", text));
  if (!std::isfinite(value)) Fail(file, line, column, fmt::format("expected a finite number, got '{}'", text));
  return value;
}

void CheckHeader(const CsvReader& in, const std::string& file) {
  for (int i = 0; i < kColumns; ++i) {
    if (kRequired[i] && !in.has_column(kColumnNames[i])) {
      throw InputError(fmt::format("{}:1: missing column '{}' (a log needs t, v, alpha, alpha_dot, beta_dot, T_L, T_R)",
                                   file, kColumnNames[i]));
    }
  }
}

void CheckTime(const LogData& log, int k, unsigned line, double Ts) {
  if (k == 0) return;
  const double dt = log.t[k] - log.t[k - 1];
  if (!(dt > 0)) Fail(log.file, line, "t", fmt::format("time must increase, got {} after {}", log.t[k], log.t[k - 1]));
  if (std::abs(dt - Ts) > 0.01 * Ts) {
    Fail(log.file, line, "t", fmt::format("time jumps from {} to {} s: a sample period of {} s, but the controller's Ts is {} s",
                                          log.t[k - 1], log.t[k], dt, Ts));
  }
}

}  // namespace

LogData ReadLog(const std::string& path, double Ts) {
  LogData log;
  log.file = path;
  RejectNulBytesInFile(path);
  try {
    CsvReader in(path);
    in.read_header(io::ignore_extra_column | io::ignore_missing_column, "t", "x", "y", "beta", "alpha", "v",
                   "alpha_dot", "beta_dot", "T_L", "T_R");
    CheckHeader(in, path);
    log.has_pose = in.has_column("x") && in.has_column("y") && in.has_column("beta");
    std::vector<double>* columns[kColumns] = {&log.t,     &log.x,         &log.y,        &log.beta, &log.alpha,
                                              &log.v,     &log.alpha_dot, &log.beta_dot, &log.T_L,  &log.T_R};
    char* f[kColumns];
    for (;;) {
      std::fill(f, f + kColumns, nullptr);
      if (!in.read_row(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8], f[9])) break;
      const unsigned line = in.get_file_line();
      for (int i = 0; i < kColumns; ++i) {
        if (!in.has_column(kColumnNames[i])) continue;
        columns[i]->push_back(ParseNumber(f[i], path, line, kColumnNames[i]));
      }
      CheckTime(log, log.size() - 1, line, Ts);
    }
  } catch (const io::error::header_missing&) {
    throw InputError(fmt::format("{}:1: empty file, expected a CSV header (t, v, alpha, ...)", path));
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
  log.Ts = (log.t.back() - log.t.front()) / (log.size() - 1);
  if (!log.has_pose) log.x.clear(), log.y.clear(), log.beta.clear();
  return log;
}

std::string FormatLogCsv(const LogData& log) {
  std::string out = log.has_pose ? "t,x,y,beta,alpha,v,alpha_dot,beta_dot,u1,u2,T_L,T_R\n"
                                 : "t,alpha,v,alpha_dot,beta_dot,u1,u2,T_L,T_R\n";
  for (int k = 0; k < log.size(); ++k) {
    if (log.has_pose) {
      fmt::format_to(std::back_inserter(out), "{:.9g},{:.9g},{:.9g},{:.9g},", log.t[k], log.x[k], log.y[k], log.beta[k]);
    } else {
      fmt::format_to(std::back_inserter(out), "{:.9g},", log.t[k]);
    }
    fmt::format_to(std::back_inserter(out), "{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", log.alpha[k], log.v[k], log.alpha_dot[k],
                   log.beta_dot[k], log.u1(k), log.u2(k), log.T_L[k], log.T_R[k]);
  }
  return out;
}

}  // namespace twbmr
