#pragma once
// Typed, located access to TOML tables: every problem is collected with its file, line and key,
// and unknown keys are reported, so that a whole file is validated in one pass.
#include <toml++/toml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace seasweep::io {

class TomlProblems {
 public:
  explicit TomlProblems(std::string file) : file_(std::move(file)) {}
  void add(const toml::source_region& where, const std::string& key, const std::string& message);
  void add(const std::string& message);
  bool empty() const { return lines_.empty(); }
  const std::string& file() const { return file_; }
  // Throws ConfigError listing every problem, if there are any.
  void throw_if_any() const;

 private:
  std::string file_;
  std::vector<std::string> lines_;
};

// One table of a TOML document, with the dotted path of its location for messages.
class TomlTable {
 public:
  TomlTable(const toml::table& table, std::string path, TomlProblems& problems)
      : table_(table), path_(std::move(path)), problems_(problems) {}

  std::optional<double> number(const std::string& key, bool required);
  std::optional<bool> boolean(const std::string& key, bool required);
  std::optional<std::string> string(const std::string& key, bool required);
  std::optional<long long> integer(const std::string& key, bool required);
  // A number array; NaN entries are allowed only when `allow_nan` (an "undefined" value).
  std::optional<std::vector<double>> numbers(const std::string& key, bool required, bool allow_nan = false);
  std::optional<std::vector<long long>> integers(const std::string& key, bool required);
  std::optional<std::vector<std::string>> strings(const std::string& key, bool required);
  // Sub-tables and arrays of tables; the returned tables refer into the document.
  std::optional<TomlTable> table(const std::string& key, bool required);
  std::vector<TomlTable> tables(const std::string& key, bool required);

  // Whether `key` holds a table (without marking it used).
  bool holds_table(const std::string& key) const { return table_.get(key) && table_.get(key)->is_table(); }
  // Whether `key` is present at all (without marking it used).
  bool holds(const std::string& key) const { return table_.get(key) != nullptr; }
  // Reports every key that no accessor asked for.
  void reject_unknown_keys();
  void problem(const std::string& key, const std::string& message);
  const std::string& path() const { return path_; }
  TomlProblems& problems() { return problems_; }

 private:
  const toml::node* find(const std::string& key, bool required);
  std::string full_key(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  const toml::table& table_;
  std::string path_;
  TomlProblems& problems_;
  std::set<std::string> used_;
};

// Parses TOML text; a syntax error becomes a ConfigError with the file, line and column.
toml::table parse_toml_text(std::string_view text, const std::string& file_name);

// Reads a whole file; a missing or unreadable file is a ConfigError naming it.
std::string read_text_file(const std::string& path);

// Formats a double so that it reads back exactly (shortest round-trip form, with a decimal point).
std::string toml_number(double v);

// A TOML basic string that reads back to `s`: quotes, backslashes and every control character
// (U+0000-U+001F, U+007F) escaped, as the TOML 1.0 specification requires; other bytes as they are.
std::string toml_string(const std::string& s);

}  // namespace seasweep::io
