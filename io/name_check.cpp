#include "io/name_check.hpp"

#include <cstdio>

namespace seasweep::io {
namespace {

std::string describe(unsigned code, std::size_t position) {
  const char* what = code == 0x00   ? "a NUL"
                     : code == 0x09 ? "a tab"
                     : code == 0x0a ? "a line feed"
                     : code == 0x0d ? "a carriage return"
                     : code == 0x1b ? "an escape"
                                    : "a control character";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s (U+%04X) at character %zu", what, code, position + 1);
  return buf;
}

}  // namespace

std::optional<std::string> control_character(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) return describe(c, i);
    // U+0080-U+009F are 0xC2 0x80-0x9F in UTF-8.
    if (c == 0xc2 && i + 1 < text.size()) {
      const auto next = static_cast<unsigned char>(text[i + 1]);
      if (next >= 0x80 && next <= 0x9f) return describe(next, i);
    }
  }
  return std::nullopt;
}

std::optional<std::string> not_a_plain_stem(std::string_view name) {
  if (name.empty()) return "it is empty";
  if (name == "." || name == "..") return "'" + std::string(name) + "' names a folder";
  if (auto c = control_character(name)) return "it holds " + *c;
  if (const auto slash = name.find_first_of("/\\"); slash != std::string_view::npos) {
    return "it holds a path separator '" + std::string(1, name[slash]) + "' at character " +
           std::to_string(slash + 1);
  }
  return std::nullopt;
}

}  // namespace seasweep::io
