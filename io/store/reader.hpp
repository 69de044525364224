#pragma once
// Read-only access to a store: its spec (axes, hulls, attributes), the commit and status flags,
// and the data of one condition (used by `seasweep inspect`, exports and tests).
#include <complex>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/strip/condition_result.hpp"
#include "io/store/schema.hpp"

namespace seasweep::io {

// One condition as stored. Data of a condition whose done is 0 are fill values (NaN).
struct StoredCondition {
  std::size_t condition_id = 0;
  engine::ConditionIndex index;
  engine::Condition condition;
  bool done = false;
  engine::ConditionStatus status = engine::ConditionStatus::not_computed;
  std::string message;
  std::vector<double> wave_frequency;       // rad/s, per wavelength ratio
  std::vector<double> wavenumber;           // rad/m
  std::vector<double> encounter_frequency;  // rad/s
  std::vector<std::uint8_t> low_encounter_frequency;
  std::vector<std::complex<double>> motion;    // [w * 6 + j], as engine::ConditionResult
  std::vector<std::complex<double>> load;      // [(w * n_cuts + c) * 5 + v]; empty without loads
  std::vector<std::complex<double>> pressure;  // [w * n_points + p]; empty without pressures
  // As engine::ConditionResult; empty for a hull without [[points]] (HullInfo::point_name).
  std::vector<std::complex<double>> point_motion;     // [(w * n_points + p) * 9 + c]
  std::vector<std::complex<double>> relative_motion;  // [w * n_points + p]
  std::vector<double> added_resistance;               // [w]
  // As engine::ConditionResult; empty unless the store has coefficients.
  std::vector<double> added_mass, damping, viscous_roll_damping, restoring, mass_matrix;
  std::vector<std::complex<double>> excitation;
  double roll_amplitude = 0.0;
  double roll_damping_equivalent = 0.0;
  int roll_iterations = 0;
  bool roll_converged = false;
};

struct StoreSummary {
  std::string path;
  std::string config_sha256;
  std::string seasweep_version;
  std::int64_t schema_version = 0;
  std::vector<std::string> hulls;
  std::size_t headings = 0, froude_numbers = 0, steepnesses = 0, wavelength_ratios = 0;
  bool loads = false, pressures = false, coefficients = false;
  std::size_t conditions = 0;
  std::size_t done = 0;      // committed
  std::size_t ok = 0;        // committed with status 1
  std::size_t warnings = 0;  // committed with status 2
  std::size_t failed = 0;    // committed with a negative status
  std::size_t pending = 0;   // done == 0
};

class StoreReader {
 public:
  // Opens read-only; a file that is not a complete store gives a StoreError with advice.
  explicit StoreReader(const std::string& path);
  StoreReader(StoreReader&&) noexcept;
  StoreReader& operator=(StoreReader&&) noexcept;
  ~StoreReader();

  const StoreSpec& spec() const;
  engine::ConditionGrid grid() const;
  std::vector<std::uint8_t> done() const;  // per condition id
  std::vector<std::int8_t> status() const;
  StoreSummary summary() const;
  StoredCondition condition(std::size_t condition_id) const;
  // The slab of any per-condition variable (condition_variables()) for a condition, row-major
  // over its trailing dimensions; `text` for the text ones.
  // A chunk that fails its Fletcher32 checksum is a StoreError naming the variable and the condition.
  std::vector<double> values(const std::string& variable, std::size_t condition_id) const;
  std::string text(const std::string& variable, std::size_t condition_id) const;
  // The resume records of the root `history` attribute (history.hpp), oldest first.
  std::vector<std::string> history() const;
  // Reads every chunk of every dataset (`inspect --verify`) and lists each that cannot be read
  // (a failed checksum), naming the variable and, for per-condition variables, the condition.
  std::vector<std::string> verify() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace seasweep::io
