#include "io/errors.hpp"

namespace seasweep::io {
namespace {

std::string format_input_error(const InputLocation& w, const std::string& found,
                               const std::string& expected) {
  std::string s = w.file.empty() ? std::string("<input>") : w.file;
  if (w.line > 0) s += ":" + std::to_string(w.line);
  s += ":";
  if (w.card_set > 0) s += " Data Card Set " + std::to_string(w.card_set) + ",";
  if (!w.field.empty()) s += " field " + w.field;
  if (w.first_column > 0) {
    s += " (columns " + std::to_string(w.first_column) + "-" + std::to_string(w.last_column) + ")";
  }
  if (s.back() == ',') s.pop_back();
  s += ": found '" + found + "'; expected " + expected;
  return s;
}

}  // namespace

InputError::InputError(InputLocation where, const std::string& found, const std::string& expected)
    : std::runtime_error(format_input_error(where, found, expected)), where_(std::move(where)) {}

StoreError::StoreError(const std::string& file, const std::string& hdf5_path, const std::string& message)
    : std::runtime_error(file + (hdf5_path.empty() ? std::string() : ":" + hdf5_path) + ": " + message) {}

}  // namespace seasweep::io
