#include "report/gnuplot.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/private_folder.h"
#include "base/program.h"
#include "io/atomic_file.h"

namespace twbmr {
namespace {

namespace fs = std::filesystem;

// The folder figures are drawn into: a variable the script reads, '' (the
// working directory) when a user runs `gnuplot figures.gp` by hand.
constexpr const char* kFolderVariable = "twbmr_figures";

std::string LogTail(const std::string& log, int lines) {
  std::ifstream in(log);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && text.back() == '\n') text.pop_back();
  std::size_t at = text.size();
  for (int i = 0; i < lines && at != std::string::npos && at > 0; ++i) at = text.rfind('\n', at - 1);
  text = at == std::string::npos || at == 0 ? text : text.substr(at + 1);
  for (char& ch : text) {
    if (ch == '\n') ch = ' ';
  }
  return text;
}

// Moves every regular file gnuplot left in the private folder into dir,
// refusing (InputError) a name where a link or a device stands.
void MoveInto(const std::string& from, const std::string& dir) {
  for (const auto& entry : fs::directory_iterator(from)) {
    if (entry.is_symlink() || !entry.is_regular_file()) continue;
    const std::string target = dir + "/" + entry.path().filename().string();
    RequireRegularOrAbsent(target);
    if (std::rename(entry.path().c_str(), target.c_str()) != 0) {
      throw InputError(target + ": cannot replace the file: " + std::strerror(errno));
    }
  }
}

// The parts' logs as one gnuplot.log, in part order, and the parts' own
// files removed, so that only the figures and the log are moved out.
void JoinLogs(const std::string& folder, const std::vector<std::string>& logs, std::size_t parts) {
  std::string text;
  for (const std::string& log : logs) {
    std::ifstream in(log);
    text.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    std::remove(log.c_str());
  }
  for (std::size_t p = 0; p < parts; ++p) std::remove((folder + fmt::format("/part_{}.gp", p)).c_str());
  WriteFileAtomically(folder + "/gnuplot.log", text);
}

}  // namespace

std::string GnuplotPreamble() {
  return fmt::format(
      "set terminal pngcairo size 1100,800 font 'sans,11' noenhanced\nset datafile separator ','\n"
      "set key autotitle columnhead\nset grid\nset xlabel 't (s)'\nif (!exists('{0}')) {0} = ''\n",
      kFolderVariable);
}

std::string GnuplotOutput(const std::string& name) {
  return fmt::format("set output {}.{}\n", kFolderVariable, GnuplotQuote(name));
}

std::string GnuplotQuote(const std::string& text) {
  std::string q = "'";
  for (const char ch : text) {
    if (ch == '\'') q += "''";
    else if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) q += ' ';
    else q += ch;
  }
  return q + "'";
}

std::string FileStem(const std::string& name) {
  std::string stem;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const unsigned char ch = static_cast<unsigned char>(name[i]);
    const bool plain = std::isalnum(ch) || ch == '_' || ch == '+' || ch == '-' || (ch == '.' && i > 0);
    stem += plain ? std::string(1, static_cast<char>(ch)) : fmt::format("%{:02X}", ch);
  }
  return stem.empty() ? "%" : stem;
}

std::string RunGnuplot(const std::string& dir, const std::string& script) { return RunGnuplot(dir, script, {}, 1); }

std::string RunGnuplot(const std::string& dir, const std::string& preamble, const std::vector<std::string>& figures,
                       int processes) {
  std::string whole = preamble;
  for (const std::string& f : figures) whole += f;
  WriteFileAtomically(dir + "/figures.gp", whole);
  RequireRegularOrAbsent(dir + "/gnuplot.log");
  const PrivateFolder drawing(dir, ".gnuplot");
  // Figure i is drawn by process i mod k, from the preamble and its own
  // figures: each figure sets and unsets what it uses, so its bytes do not
  // depend on which figures came before it in the same process.
  const std::size_t k = std::clamp<std::size_t>(figures.size(), 1, static_cast<std::size_t>(std::max(processes, 1)));
  std::vector<std::string> scripts(1, "figures.gp"), logs(1, drawing.path() + "/gnuplot.log");
  if (k > 1) {
    scripts.clear();
    logs.clear();
    for (std::size_t p = 0; p < k; ++p) {
      std::string part = preamble;
      for (std::size_t i = p; i < figures.size(); i += k) part += figures[i];
      const std::string name = fmt::format("part_{}.gp", p);
      WriteFileAtomically(drawing.path() + "/" + name, part);
      scripts.push_back(drawing.name() + "/" + name);
      logs.push_back(drawing.path() + fmt::format("/part_{}.log", p));
    }
  }
  // The folder's name is mkdtemp's: letters and digits after ".gnuplot.".
  const std::string folder = fmt::format("{}='{}/'", kFolderVariable, drawing.name());
  std::vector<ProgramResult> runs(scripts.size());
  const auto draw = [&](std::size_t p) {
    const int log_fd = OpenRegularFile(logs[p], O_WRONLY | O_CREAT | O_TRUNC);
    if (log_fd < 0) {
      runs[p].problem = logs[p] + ": cannot write: " + std::strerror(errno);
      return;
    }
    runs[p] = RunProgram({"gnuplot", "-e", folder, scripts[p]}, dir, log_fd);
    ::close(log_fd);
  };
  std::vector<std::thread> others;
  for (std::size_t p = 1; p < scripts.size(); ++p) others.emplace_back(draw, p);
  draw(0);
  for (std::thread& t : others) t.join();
  if (k > 1) JoinLogs(drawing.path(), logs, scripts.size());
  for (const ProgramResult& run : runs) {
    if (!run.started) return run.problem;
  }
  MoveInto(drawing.path(), dir);
  for (const ProgramResult& run : runs) {
    if (run.exit_status == 0) continue;
    const std::string tail = LogTail(dir + "/gnuplot.log", 3);
    return run.problem + (tail.empty() ? "" : ": " + tail);
  }
  return "";
}

}  // namespace twbmr
