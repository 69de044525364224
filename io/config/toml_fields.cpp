#include "io/config/toml_fields.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "io/errors.hpp"
#include "io/input_file.hpp"

namespace seasweep::io {

void TomlProblems::add(const toml::source_region& where, const std::string& key, const std::string& message) {
  std::ostringstream s;
  s << file_;
  if (where.begin.line > 0) s << ":" << where.begin.line << ":" << where.begin.column;
  s << ": " << key << ": " << message;
  lines_.push_back(s.str());
}

void TomlProblems::add(const std::string& message) { lines_.push_back(file_ + ": " + message); }

void TomlProblems::throw_if_any() const {
  if (lines_.empty()) return;
  std::string all =
      std::to_string(lines_.size()) + (lines_.size() == 1 ? " problem" : " problems") + " in " + file_ + ":";
  for (const std::string& l : lines_) all += "\n  " + l;
  throw ConfigError(all);
}

const toml::node* TomlTable::find(const std::string& key, bool required) {
  used_.insert(key);
  const toml::node* n = table_.get(key);
  if (!n && required) problems_.add(table_.source(), full_key(key), "missing; this key is required");
  return n;
}

void TomlTable::problem(const std::string& key, const std::string& message) {
  const toml::node* n = table_.get(key);
  problems_.add(n ? n->source() : table_.source(), full_key(key), message);
}

namespace {

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    default:
      return "a date or time";
  }
}

std::optional<double> as_number(const toml::node& n) {
  if (auto f = n.value_exact<double>()) return *f;
  if (auto i = n.value_exact<int64_t>()) return static_cast<double>(*i);
  return std::nullopt;
}

}  // namespace

std::optional<double> TomlTable::number(const std::string& key, bool required) {
  const toml::node* n = find(key, required);
  if (!n) return std::nullopt;
  auto v = as_number(*n);
  if (!v) {
    problems_.add(n->source(), full_key(key), "found " + type_name(*n) + "; expected a number");
  } else if (!std::isfinite(*v)) {
    problems_.add(n->source(), full_key(key), "found a non-finite value; expected a finite number");
    return std::nullopt;
  }
  return v;
}

std::optional<bool> TomlTable::boolean(const std::string& key, bool required) {
  const toml::node* n = find(key, required);
  if (!n) return std::nullopt;
  auto v = n->value_exact<bool>();
  if (!v) problems_.add(n->source(), full_key(key), "found " + type_name(*n) + "; expected true or false");
  return v;
}

std::optional<std::string> TomlTable::string(const std::string& key, bool required) {
  const toml::node* n = find(key, required);
  if (!n) return std::nullopt;
  auto v = n->value_exact<std::string>();
  if (!v) problems_.add(n->source(), full_key(key), "found " + type_name(*n) + "; expected a string");
  return v;
}

std::optional<long long> TomlTable::integer(const std::string& key, bool required) {
  const toml::node* n = find(key, required);
  if (!n) return std::nullopt;
  auto v = n->value_exact<int64_t>();
  if (!v) {
    problems_.add(n->source(), full_key(key), "found " + type_name(*n) + "; expected an integer");
    return std::nullopt;
  }
  return static_cast<long long>(*v);
}

std::optional<std::vector<double>> TomlTable::numbers(const std::string& key, bool required, bool allow_nan) {
  const toml::node* n = find(key, required);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a) {
    problems_.add(n->source(), full_key(key), "found " + type_name(*n) + "; expected an array of numbers");
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    auto v = as_number(e);
    const std::string where = full_key(key) + "[" + std::to_string(i) + "]";
    if (!v) {
      problems_.add(e.source(), where, "found " + type_name(e) + "; expected a number");
      ok = false;
    } else if (std::isinf(*v) || (std::isnan(*v) && !allow_nan)) {
      problems_.add(e.source(), where, "found a non-finite value; expected a finite number");
      ok = false;
    } else {
      out.push_back(*v);
    }
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<std::vector<long long>> TomlTable::integers(const std::string& key, bool required) {
  const toml::node* n = find(key, required);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a) {
    problems_.add(n->source(), full_key(key), "found " + type_name(*n) + "; expected an array of integers");
    return std::nullopt;
  }
  std::vector<long long> out;
  bool ok = true;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (auto v = e.value_exact<int64_t>()) {
      out.push_back(static_cast<long long>(*v));
    } else {
      problems_.add(e.source(), full_key(key) + "[" + std::to_string(i) + "]",
                    "found " + type_name(e) + "; expected an integer");
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<std::vector<std::string>> TomlTable::strings(const std::string& key, bool required) {
  const toml::node* n = find(key, required);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a) {
    problems_.add(n->source(), full_key(key), "found " + type_name(*n) + "; expected an array of strings");
    return std::nullopt;
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (auto v = e.value_exact<std::string>()) {
      out.push_back(*v);
    } else {
      problems_.add(e.source(), full_key(key) + "[" + std::to_string(i) + "]",
                    "found " + type_name(e) + "; expected a string");
    }
  }
  return out;
}

std::optional<TomlTable> TomlTable::table(const std::string& key, bool required) {
  const toml::node* n = find(key, required);
  if (!n) return std::nullopt;
  const toml::table* t = n->as_table();
  if (!t) {
    problems_.add(n->source(), full_key(key), "found " + type_name(*n) + "; expected a table");
    return std::nullopt;
  }
  return TomlTable(*t, full_key(key), problems_);
}

std::vector<TomlTable> TomlTable::tables(const std::string& key, bool required) {
  std::vector<TomlTable> out;
  const toml::node* n = find(key, required);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) {
    problems_.add(n->source(), full_key(key),
                  "found " + type_name(*n) + "; expected an array of tables ([[" + full_key(key) + "]])");
    return out;
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    const std::string where = full_key(key) + "[" + std::to_string(i) + "]";
    if (const toml::table* t = e.as_table()) {
      out.emplace_back(*t, where, problems_);
    } else {
      problems_.add(e.source(), where, "found " + type_name(e) + "; expected a table");
    }
  }
  return out;
}

void TomlTable::reject_unknown_keys() {
  for (const auto& [k, v] : table_) {
    const std::string key(k.str());
    if (!used_.count(key)) {
      problems_.add(k.source().begin.line > 0 ? k.source() : v.source(), full_key(key),
                    "unknown key (misspelt, or not part of this table)");
    }
  }
}

toml::table parse_toml_text(std::string_view text, const std::string& file_name) {
  try {
    return toml::parse(text, file_name);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << file_name << ":" << e.source().begin.line << ":" << e.source().begin.column
      << ": TOML syntax error: " << e.description();
    throw ConfigError(s.str());
  }
}

std::string read_text_file(const std::string& path) {
  if (auto problem = input_file_problem(path)) throw ConfigError(path + ": " + *problem);
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ConfigError(path + ": cannot open the file for reading (does it exist, and is it readable?)");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": read error");
  return s.str();
}

std::string toml_number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, end);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (const auto u = static_cast<unsigned char>(c); u < 0x20 || u == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04X", u);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

}  // namespace seasweep::io
