#include "io/csv_columns.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <utility>

#include <fmt/format.h>


#include "base/input_error.h"
#include "io/fccp.h"

namespace twbmr {
namespace {

template <std::size_t N>
using Reader = io::CSVReader<N, io::trim_chars<' ', '\t', '\r'>, io::double_quote_escape<',', '"'>>;

template <class CsvReader, std::size_t N, std::size_t... I>
void ReadHeader(CsvReader& in, const std::array<const char*, N>& columns, std::index_sequence<I...>) {
  in.read_header(io::ignore_extra_column, std::string(columns[I])...);
}

template <class CsvReader, std::size_t N, std::size_t... I>
bool ReadRow(CsvReader& in, std::array<char*, N>& cells, std::index_sequence<I...>) {
  return in.read_row(cells[I]...);
}

template <std::size_t N, class... Source>
std::vector<CsvRow<N>> ReadColumns(const std::string& path, const std::array<const char*, N>& columns, int skip_lines,
                                   std::vector<std::string>* skipped, Source&&... source) {
  std::vector<CsvRow<N>> rows;
  try {
    Reader<N> in(path, std::forward<Source>(source)...);
    for (int i = 0; i < skip_lines; ++i) {
      const char* line = in.next_line();
      if (line == nullptr) throw InputError(fmt::format("{}:{}: the file ends before its header", path, i + 1));
      if (skipped) skipped->emplace_back(line);
    }
    ReadHeader(in, columns, std::make_index_sequence<N>());
    std::array<char*, N> cells{};
    while (ReadRow(in, cells, std::make_index_sequence<N>())) {
      CsvRow<N> row;
      row.line = in.get_file_line();
      for (std::size_t i = 0; i < N; ++i) row.cells[i] = cells[i] ? cells[i] : "";
      rows.push_back(std::move(row));
    }
  } catch (const io::error::can_not_open_file&) {
    throw InputError(path + ": cannot open the file");
  } catch (const io::error::missing_column_in_header& e) {
    throw InputError(fmt::format("{}:{}: missing column '{}'", path, skip_lines + 1, e.column_name));
  } catch (const io::error::base& e) {
    throw InputError(fmt::format("{}: {}", path, e.what()));  // the parser's messages name the line
  }
  return rows;
}

}  // namespace

void RejectNulBytes(const std::string& path, const std::string& text) {
  const std::size_t at = text.find('\0');
  if (at == std::string::npos) return;
  const std::size_t line_start = text.rfind('\n', at);
  const std::size_t line = static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n')) + 1;
  const std::size_t column = at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
  throw InputError(fmt::format("{}:{}:{}: a NUL byte (binary data in a text file)", path, line, column));
}

void RejectNulBytesInFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;
  RejectNulBytes(path, std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
}

template <std::size_t N>
std::vector<CsvRow<N>> ReadCsvColumns(const std::string& path, const std::array<const char*, N>& columns,
                                      int skip_lines, std::vector<std::string>* skipped) {
  RejectNulBytesInFile(path);
  return ReadColumns(path, columns, skip_lines, skipped);
}

template <std::size_t N>
std::vector<CsvRow<N>> ReadCsvColumnsOfText(const std::string& path, const std::string& text,
                                            const std::array<const char*, N>& columns, int skip_lines,
                                            std::vector<std::string>* skipped) {
  RejectNulBytes(path, text);
  return ReadColumns(path, columns, skip_lines, skipped, text.data(), text.data() + text.size());
}

template std::vector<CsvRow<5>> ReadCsvColumns<5>(const std::string&, const std::array<const char*, 5>&, int,
                                                  std::vector<std::string>*);
template std::vector<CsvRow<6>> ReadCsvColumns<6>(const std::string&, const std::array<const char*, 6>&, int,
                                                  std::vector<std::string>*);
template std::vector<CsvRow<6>> ReadCsvColumnsOfText<6>(const std::string&, const std::string&,
                                                        const std::array<const char*, 6>&, int, std::vector<std::string>*);
template std::vector<CsvRow<8>> ReadCsvColumns<8>(const std::string&, const std::array<const char*, 8>&, int,
                                                  std::vector<std::string>*);
template std::vector<CsvRow<10>> ReadCsvColumns<10>(const std::string&, const std::array<const char*, 10>&, int,
                                                    std::vector<std::string>*);
template std::vector<CsvRow<11>> ReadCsvColumns<11>(const std::string&, const std::array<const char*, 11>&, int,
                                                    std::vector<std::string>*);
template std::vector<CsvRow<2>> ReadCsvColumns<2>(const std::string&, const std::array<const char*, 2>&, int,
                                                  std::vector<std::string>*);
template std::vector<CsvRow<3>> ReadCsvColumns<3>(const std::string&, const std::array<const char*, 3>&, int,
                                                  std::vector<std::string>*);

double CsvNumber(const std::string& cell, const std::string& path, unsigned line, const char* column) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0') {
    throw InputError(fmt::format("{}:{}: column {}: expected a number, got '{}'", path, line, column, cell));
  }
  return v;
}

}  // namespace twbmr
