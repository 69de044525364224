#pragma once
// The engine's own error types. File and card context is added by io/ (io/errors.hpp).
#include <stdexcept>
#include <string>

namespace seasweep::engine {

// Invalid model data found by the engine (geometry, mass, options). `field` names the
// quantity, `what()` carries the whole message.
class ModelError : public std::runtime_error {
 public:
  ModelError(std::string field, const std::string& message)
      : std::runtime_error(field + ": " + message), field_(std::move(field)), detail_(message) {}
  const std::string& field() const noexcept { return field_; }
  const std::string& detail() const noexcept { return detail_; }

 private:
  std::string field_;
  std::string detail_;
};

// A numerical failure inside one computation; sweeps turn it into a status, not a crash.
class NumericalError : public std::runtime_error {
 public:
  explicit NumericalError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace seasweep::engine
