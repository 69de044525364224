// The TOML text helpers of io/config/toml_fields.hpp.
#include "io/config/toml_fields.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace seasweep::io {
namespace {

// What a TOML parser reads back from `key = <toml_string(s)>`.
std::string read_back(const std::string& s) {
  const toml::table t = parse_toml_text("key = " + toml_string(s) + "\n", "written.toml");
  return t["key"].value<std::string>().value_or("<not a string>");
}

TEST(TomlString, HostileTextReadsBackUnchanged) {
  for (const std::string& s : std::vector<std::string>{
           "plain", "", "a \"quoted\" name", "back\\slash", "tab\there", "new\nline", "carriage\rreturn",
           "form\ffeed", "back\bspace", "escape \x1b[0m", "unit\x1fsep", "delete\x7f",
           std::string("nul\0byte", 8), "non-ASCII: Ærø, 船, λ/L"}) {
    EXPECT_EQ(read_back(s), s) << toml_string(s);
  }
}

TEST(TomlString, ControlCharactersNeverAppearRawInTheOutput) {
  std::string all;
  for (int c = 0; c < 0x20; ++c) all += static_cast<char>(c);
  all += '\x7f';
  for (const char c : toml_string(all)) {
    const auto u = static_cast<unsigned char>(c);
    EXPECT_TRUE(u >= 0x20 && u != 0x7f) << "raw control character " << static_cast<int>(u);
  }
}

}  // namespace
}  // namespace seasweep::io
