// Debian's fast-cpp-csv-parser (libfccp-dev), included once for every CSV
// reader of io/: header mapping, column splitting, line numbers.
#pragma once

#define CSV_IO_NO_THREAD
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-truncation"  // in the parser's error messages
#endif
#include <libfccp/csv.h>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
