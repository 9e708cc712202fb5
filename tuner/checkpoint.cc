#include "tuner/checkpoint.h"

#include <array>
#include <fstream>
#include <iterator>
#include <sstream>

#include <fmt/format.h>

#include "base/input_error.h"
#include "io/csv_columns.h"

namespace twbmr {
namespace {

constexpr const char* kHeader = "stage,start,evaluation,cost,z,outcome";

std::string Signature(const std::string& job_hash, unsigned long seed) {
  return fmt::format("# twbmr checkpoint: job_hash={} seed={}", job_hash, seed);
}

constexpr std::array<const char*, 6> kColumns = {"stage", "start", "evaluation", "cost", "z", "outcome"};

int CsvInt(const CsvRow<6>& row, int i, const std::string& path) {
  return static_cast<int>(CsvNumber(row.cells[i], path, row.line, kColumns[i]));
}

// The point: its coordinates in hexadecimal floating point, ';'-separated.
std::vector<double> ParsePoint(const CsvRow<6>& row, const std::string& path) {
  std::vector<double> z;
  std::stringstream cell(row.cells[4]);
  for (std::string item; std::getline(cell, item, ';');) z.push_back(CsvNumber(item, path, row.line, "z"));
  return z;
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
  if (!std::ifstream(path)) {
    throw InputError(path + ": cannot open the checkpoint (is this the --out folder of an interrupted tune?)");
  }
  std::vector<std::string> signature;
  const std::vector<CsvRow<6>> rows = ReadCsvColumns(path, kColumns, 1, &signature);
  if (signature.front() != Signature(job_hash, seed)) {
    throw InputError(path + ":1: the checkpoint is of another job or seed (expected '" + Signature(job_hash, seed) + "')");
  }
  std::vector<HistoryRow> history;
  for (const CsvRow<6>& row : rows) {
    history.push_back({CsvInt(row, 0, path), CsvInt(row, 1, path), CsvInt(row, 2, path),
                       CsvNumber(row.cells[3], path, row.line, "cost"), row.cells[5], ParsePoint(row, path)});
  }
  return history;
}

}  // namespace twbmr
