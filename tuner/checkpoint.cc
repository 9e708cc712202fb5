#include "tuner/checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include <fmt/format.h>

#include "base/input_error.h"
#include "io/atomic_file.h"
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

void FormatRow(const HistoryRow& h, fmt::memory_buffer* out) {
  auto o = std::back_inserter(*out);
  fmt::format_to(o, "{},{},{},{:a},", h.stage, h.start, h.evaluation, h.cost);
  for (std::size_t i = 0; i < h.z.size(); ++i) fmt::format_to(o, "{}{:a}", i ? ";" : "", h.z[i]);
  fmt::format_to(o, ",{}\n", h.outcome);
}

// The file's size without a last line that lacks its newline.
long WholeLinesSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t last = text.rfind('\n');
  return last == std::string::npos ? 0 : static_cast<long>(last + 1);
}

}  // namespace

std::string FormatCheckpointCsv(const TuneResult& r, const std::string& job_hash, unsigned long seed) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "{}\n{}\n", Signature(job_hash, seed), kHeader);
  for (const HistoryRow& h : r.history) FormatRow(h, &out);
  return fmt::to_string(out);
}

CheckpointLog::CheckpointLog(const std::string& path, const std::string& job_hash, unsigned long seed, bool resume)
    : path_(path) {
  RequireRegularOrAbsent(path);  // before reading it: a FIFO there would block the read
  const long keep = resume ? WholeLinesSize(path) : 0;
  fd_ = OpenRegularFile(path, O_WRONLY | O_CREAT | (resume ? 0 : O_TRUNC));
  if (fd_ < 0 || (resume && ::ftruncate(fd_, keep) != 0) || ::lseek(fd_, 0, SEEK_END) < 0) {
    const std::string why = std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    throw InputError(path + ": cannot write the checkpoint: " + why);
  }
  if (!resume) {
    const std::string head = Signature(job_hash, seed) + "\n" + kHeader + "\n";
    if (!WriteAll(fd_, head.data(), head.size())) {
      ::close(fd_);
      throw InputError(path + ": cannot write the checkpoint: " + std::strerror(errno));
    }
  }
}

CheckpointLog::~CheckpointLog() { Close(); }

void CheckpointLog::Append(const HistoryRow& row) {
  fmt::memory_buffer line;
  FormatRow(row, &line);
  const std::lock_guard<std::mutex> lock(mu_);
  if (fd_ < 0 || WriteAll(fd_, line.data(), line.size()) || warned_) return;
  warned_ = true;
  std::cerr << "\ntwbmr: warning: " << path_ << ": cannot append to the checkpoint (" << std::strerror(errno)
            << "); the run goes on and writes it whole at the end\n";
}

void CheckpointLog::Close() {
  const std::lock_guard<std::mutex> lock(mu_);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::vector<HistoryRow> ReadCheckpoint(const std::string& path, const std::string& job_hash, unsigned long seed) {
  if (!std::ifstream(path)) {
    throw InputError(path + ": cannot open the checkpoint (is this the --out folder of an interrupted tune?)");
  }
  // Whole lines only: a line cut by a kill is not a row.
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.resize(text.rfind('\n') == std::string::npos ? text.size() : text.rfind('\n') + 1);
  std::vector<std::string> signature;
  const std::vector<CsvRow<6>> rows = ReadCsvColumnsOfText(path, text, kColumns, 1, &signature);
  if (signature.front() != Signature(job_hash, seed)) {
    throw InputError(path + ":1: the checkpoint is of another job or seed (expected '" + Signature(job_hash, seed) + "')");
  }
  std::vector<HistoryRow> history;
  for (const CsvRow<6>& row : rows) {
    // The outcome column is Evaluation::Describe()'s text: "completed" is a
    // set whose every run completed.
    const bool stays_up = row.cells[5] == "completed";
    history.push_back({CsvInt(row, 0, path), CsvInt(row, 1, path), CsvInt(row, 2, path),
                       CsvNumber(row.cells[3], path, row.line, "cost"), row.cells[5], ParsePoint(row, path), stays_up});
  }
  return history;
}

}  // namespace twbmr
