#pragma once
// Seakeeping criteria evaluated on a store's motions in irregular seas, and the operability index
// per hull, heading, Froude number and wave steepness (docs/theory/operability.md §3-5).
#include <string>
#include <vector>

#include "engine/statistics/wave_spectrum.hpp"
#include "io/operability/criteria.hpp"

namespace seasweep::io {

class StoreReader;

struct OperabilityRequest {
  std::vector<engine::SeaState> seas;  // each with its probability in `weights`
  std::vector<double> weights;         // sum 1: the index is the weighted fraction of seas passed
  double spreading = 0.0;              // s of cos^2s; 0: long-crested
};

// One criterion in one sea state at one (hull, heading, Froude number, steepness).
struct CriterionValue {
  double value = 0.0;  // NaN when the store's data (some wavelength) are missing
  bool pass = false;
  double m0 = 0.0, m2e = 0.0;  // of the response behind it (relative motion for probabilities)
};

struct OperabilityRow {
  std::size_t hull = 0, heading = 0, froude = 0, steepness = 0;  // indices into the store's axes
  double speed = 0.0;                                            // m/s
  std::vector<std::vector<CriterionValue>> values;               // [sea][criterion]
  double index = 0.0;  // sum of the weights of the seas in which every criterion holds
  int limiting = -1;   // the criterion with the largest value/limit over the seas, -1 if none
  std::string note;    // why a condition was left out (then index is NaN)
};

struct OperabilityResult {
  std::vector<OperabilityRow> rows;
};

// Evaluates `criteria` for every hull and condition of the store. Points are converted to the
// program frame with each hull's origin_from_fp. A store with no usable condition is an InputError-
// like ConfigError naming the store.
OperabilityResult evaluate_operability(const StoreReader& store, const std::string& store_path,
                                       const Criteria& criteria, const OperabilityRequest& request);

// Ochi's probabilities (docs/theory/operability.md §4): slamming exp(-T^2/(2 m0r) - v^2/(2 m2r)) and deck
// wetness exp(-f^2/(2 m0r)).
double slamming_probability(double draft, double threshold_velocity, double m0r, double m2r);
double deck_wetness_probability(double freeboard, double m0r);

}  // namespace seasweep::io
