#pragma once
// Everything one ship's input (deck or TOML) holds, in SI units and the program frame.
#include <optional>
#include <string>
#include <vector>

#include "engine/hull/hull.hpp"
#include "engine/hull/mass.hpp"
#include "engine/model_options.hpp"
#include "engine/roll/roll_damping_input.hpp"
#include "engine/section/irregular_frequency.hpp"

namespace seasweep::engine {

// Data Card Sets 16-20: the conditions a file asks for (a sweep config may override them).
struct ConditionMatrix {
  std::vector<double> headings_deg;  // 180 head seas, 90 beam seas (from starboard), 0 following
  std::vector<double> froude_numbers;
  std::vector<double> wave_steepness;     // lambda/H (INWSTP)
  std::vector<double> wavelength_ratios;  // lambda/Lpp
  friend bool operator==(const ConditionMatrix&, const ConditionMatrix&) = default;
};

// Data Card Set 21: the 2-D coefficient grid in nondimensional omega_e sqrt(Lpp/g).
struct FrequencyGridRequest {
  std::optional<int> count;
  std::optional<double> min_nondimensional;
  std::optional<double> max_nondimensional;
  friend bool operator==(const FrequencyGridRequest&, const FrequencyGridRequest&) = default;
};

struct AnalysisOptions {
  bool loads = false;                   // Set 23 ML = 2
  bool end_terms = false;               // Set 23 IEND = 1: transom end terms at the section `transom_section`
  int transom_section = 0;              // Set 15 IXAST: 1-based sequence number among the NST-2 sections
  std::vector<int> pressure_sections;   // Set 29: 1-based section numbers with pressures (empty: none)
  FrequencyGridRequest frequency_grid;  // Set 21
  IrregularFrequencyMode irregular_frequencies = IrregularFrequencyMode::lid;  // Set 22
  friend bool operator==(const AnalysisOptions&, const AnalysisOptions&) = default;
};

// A named point fixed in the ship whose motions the sweep stores ([[points]] in TOML hull files and
// sweep configs, docs/hull-format.md), in the input files' frame: x aft of the FP, y to starboard,
// z up from the waterline, metres. The roles choose the outputs: `motion` the displacement, velocity
// and acceleration, `relative` the vertical motion relative to the local wave.
struct ShipPointRequest {
  std::string name;
  double x_from_fp = 0.0, y = 0.0, z = 0.0;
  bool motion = true, relative = false;
  friend bool operator==(const ShipPointRequest&, const ShipPointRequest&) = default;
};

struct ShipModel {
  std::string title;  // Set 3
  Hull hull;
  MassModel mass;
  RollDampingInput roll_damping;
  ConditionMatrix conditions;
  AnalysisOptions options;
  ModelOptions model;                    // the model switches ([model] in TOML; decks get the defaults)
  std::vector<ShipPointRequest> points;  // names unique; decks have none
  friend bool operator==(const ShipModel&, const ShipModel&) = default;
};

}  // namespace seasweep::engine
