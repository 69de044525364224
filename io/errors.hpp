#pragma once
// Errors raised at the io boundary. Each carries its whole message in what().
#include <stdexcept>
#include <string>

namespace seasweep::io {

// Where a deck or hull-file problem is. Zero or empty members are unknown and left out of the message.
struct InputLocation {
  std::string file;
  int line = 0;      // 1-based line (card) number
  int card_set = 0;  // SMP Data Card Set number
  std::string field;
  int first_column = 0;
  int last_column = 0;
};

// Bad input: names the file, the line (card), the Data Card Set, the field, its columns,
// the value found and what was expected.
class InputError : public std::runtime_error {
 public:
  InputError(InputLocation where, const std::string& found, const std::string& expected);
  const InputLocation& where() const noexcept { return where_; }

 private:
  InputLocation where_;
};

// A sweep config or TOML hull problem; the message lists every problem found.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

// An output file (report, drawing, export) that cannot be written: the message starts with its path.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

// An HDF5 store problem: names the file and the HDF5 path.
class StoreError : public std::runtime_error {
 public:
  StoreError(const std::string& file, const std::string& hdf5_path, const std::string& message);
};

}  // namespace seasweep::io
