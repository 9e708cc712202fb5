// The tests' one reader of the CSV tables twbmr writes (runs, samples,
// summaries, benchmarks): a header and rows of cells, a cell in double
// quotes kept whole (a gain set's flow mapping holds commas). Cells are
// looked up by their column's name.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace twbmr {

// One line's cells; quotes around a cell are dropped.
inline std::vector<std::string> CsvCells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else if (c != '\r') {
      cells.back() += c;
    }
  }
  return cells;
}

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  // The index of a column; throws for a name the header lacks.
  std::size_t Column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    throw std::out_of_range("no column '" + name + "'");
  }
  bool Has(const std::string& name) const {
    for (const std::string& h : header) {
      if (h == name) return true;
    }
    return false;
  }
  const std::string& Cell(std::size_t row, const std::string& name) const { return rows.at(row).at(Column(name)); }
  double Number(std::size_t row, const std::string& name) const { return std::stod(Cell(row, name)); }
};

// The table of CSV text: its first line the header.
inline CsvTable ParseCsvTable(const std::string& text) {
  CsvTable t;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) return t;
  t.header = CsvCells(line);
  while (std::getline(in, line)) {
    if (!line.empty()) t.rows.push_back(CsvCells(line));
  }
  return t;
}

inline CsvTable ReadCsvTable(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return ParseCsvTable(text.str());
}

}  // namespace twbmr
