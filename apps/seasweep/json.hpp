#pragma once
// The little JSON the --json outputs need: quoted strings and round-trip numbers.
#include <cstdio>
#include <string>

namespace seasweep::apps {

inline std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

inline std::string json_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace seasweep::apps
