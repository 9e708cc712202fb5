#include "io/code_text.h"

#include <fmt/format.h>

namespace twbmr {

std::string CommentText(const std::string& text) {
  std::string c;
  for (const char ch : text) {
    const char safe = static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f ? ' ' : ch;
    const char before = c.empty() ? ' ' : c.back();
    if ((before == '*' && safe == '/') || (before == '/' && safe == '*') || (before == '?' && safe == '?')) c += ' ';
    c += safe;
  }
  return c;
}

std::string CppStringLiteral(const std::string& text) {
  std::string q = "\"";
  for (const char ch : text) {
    const unsigned char u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') q += std::string("\\") + ch;
    else if (u < 0x20 || u >= 0x7f || ch == '?') q += fmt::format("\\{:03o}", u);
    else q += ch;
  }
  return q + "\"";
}

}  // namespace twbmr
