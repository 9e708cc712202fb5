// Named columns of a CSV file that twbmr wrote (checkpoints, sweep and poles
// tables), read with fast-cpp-csv-parser: the columns may stand in any order
// among others; errors are InputErrors naming the file and the line.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace twbmr {

template <std::size_t N>
struct CsvRow {
  unsigned line = 0;                 // in the file, 1-based
  std::array<std::string, N> cells;  // in the order the columns were asked for
};

// skip_lines: lines before the header (a signature line, say), handed back
// in *skipped when given.
template <std::size_t N>
std::vector<CsvRow<N>> ReadCsvColumns(const std::string& path, const std::array<const char*, N>& columns,
                                      int skip_lines = 0, std::vector<std::string>* skipped = nullptr);

// The same, of text already read from path (named in the messages).
template <std::size_t N>
std::vector<CsvRow<N>> ReadCsvColumnsOfText(const std::string& path, const std::string& text,
                                            const std::array<const char*, N>& columns, int skip_lines = 0,
                                            std::vector<std::string>* skipped = nullptr);

// An InputError "path:line:column: a NUL byte ..." at the first NUL byte of
// the text: the parser would end a field there and read the rest as nothing.
void RejectNulBytes(const std::string& path, const std::string& text);
// The same of the file at path (nothing when it cannot be read: the reader says so).
void RejectNulBytesInFile(const std::string& path);

// A cell as a double: decimal, hexadecimal (%a), nan or inf; an InputError
// "path:line: column: ..." when it is anything else.
double CsvNumber(const std::string& cell, const std::string& path, unsigned line, const char* column);

}  // namespace twbmr
