#include "report/gnuplot.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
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

std::string RunGnuplot(const std::string& dir, const std::string& script) {
  WriteFileAtomically(dir + "/figures.gp", script);
  RequireRegularOrAbsent(dir + "/gnuplot.log");
  const PrivateFolder drawing(dir, ".gnuplot");
  const std::string log = drawing.path() + "/gnuplot.log";
  const int log_fd = OpenRegularFile(log, O_WRONLY | O_CREAT | O_TRUNC);
  if (log_fd < 0) throw InputError(log + ": cannot write: " + std::strerror(errno));
  // The folder's name is mkdtemp's: letters and digits after ".gnuplot.".
  const std::string folder = fmt::format("{}='{}/'", kFolderVariable, drawing.name());
  const ProgramResult run = RunProgram({"gnuplot", "-e", folder, "figures.gp"}, dir, log_fd);
  ::close(log_fd);
  if (!run.started) return run.problem;
  MoveInto(drawing.path(), dir);
  if (run.exit_status == 0) return "";
  const std::string tail = LogTail(dir + "/gnuplot.log", 3);
  return run.problem + (tail.empty() ? "" : ": " + tail);
}

}  // namespace twbmr
