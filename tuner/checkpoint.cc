#include "tuner/checkpoint.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include <fmt/format.h>

#include "base/input_error.h"

namespace twbmr {
namespace {

constexpr const char* kHeader = "stage,start,evaluation,cost,z,outcome";

std::string Signature(const std::string& job_hash, unsigned long seed) {
  return fmt::format("# twbmr checkpoint: job_hash={} seed={}", job_hash, seed);
}

double ParseHex(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw InputError(where + ": expected a number, got '" + text + "'");
  return v;
}

HistoryRow ParseRow(const std::string& line, const std::string& where) {
  std::vector<std::string> f;
  std::size_t pos = 0;
  for (int i = 0; i < 5; ++i) {
    const std::size_t comma = line.find(',', pos);
    if (comma == std::string::npos) throw InputError(where + ": expected " + kHeader);
    f.push_back(line.substr(pos, comma - pos));
    pos = comma + 1;
  }
  HistoryRow row;
  row.stage = static_cast<int>(ParseHex(f[0], where));
  row.start = static_cast<int>(ParseHex(f[1], where));
  row.evaluation = static_cast<int>(ParseHex(f[2], where));
  row.cost = ParseHex(f[3], where);
  std::stringstream z(f[4]);
  for (std::string item; std::getline(z, item, ';');) row.z.push_back(ParseHex(item, where));
  row.outcome = line.substr(pos);
  return row;
}

}  // namespace

std::string FormatCheckpointCsv(const TuneResult& r, const std::string& job_hash, unsigned long seed) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "{}\n{}\n", Signature(job_hash, seed), kHeader);
  for (const HistoryRow& h : r.history) {
    fmt::format_to(o, "{},{},{},{:a},", h.stage, h.start, h.evaluation, h.cost);
    for (std::size_t i = 0; i < h.z.size(); ++i) fmt::format_to(o, "{}{:a}", i ? ";" : "", h.z[i]);
    fmt::format_to(o, ",{}\n", h.outcome);
  }
  return fmt::to_string(out);
}

std::vector<HistoryRow> ReadCheckpoint(const std::string& path, const std::string& job_hash, unsigned long seed) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the checkpoint (is this the --out folder of an interrupted tune?)");
  std::string line;
  if (!std::getline(in, line) || line != Signature(job_hash, seed)) {
    throw InputError(path + ":1: the checkpoint is of another job or seed (expected '" + Signature(job_hash, seed) + "')");
  }
  if (!std::getline(in, line) || line != kHeader) throw InputError(path + ":2: expected the header " + kHeader);
  std::vector<HistoryRow> rows;
  for (int n = 3; std::getline(in, line); ++n) rows.push_back(ParseRow(line, fmt::format("{}:{}", path, n)));
  return rows;
}

}  // namespace twbmr
