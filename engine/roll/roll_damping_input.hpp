#pragma once
// The viscous roll-damping inputs of SMP (Data Card Sets 23-28, 32-33) in SI units. Set 31's
// per-condition estimates are io's (LoadedShip), given to the engine per condition (ConditionInputs).
#include <vector>

namespace seasweep::engine {

enum class RollDampingModel {
  none,         // potential damping only
  smp_option1,  // IDAMP = 1: friction (Kato), eddy making (Tanaka), bilge keels (Kato)
  smp_option2,  // IDAMP = 2: user totals B2, B3 per Froude number (Set 32)
  ikeda,        // Ikeda's component method (TOML only)
};

enum class FlowRegime { laminar, turbulent };  // Set 24 MOD = 1, 2

// Set 28, one row per interior station (Figure 8 of the manual).
struct BilgeKeelSection {
  double deadrise = 0.0;                   // m, RFD
  double length_on_section = 0.0;          // m, DELTAD (0: no keel at this station)
  double distance_to_cg_axis = 0.0;        // m, RKCD
  double root_girth_from_waterline = 0.0;  // m, SD
  double cos_angle = 1.0;                  // COSPHD
  double angle = 1.0;                      // rad, PHID
  friend bool operator==(const BilgeKeelSection&, const BilgeKeelSection&) = default;
};

// Set 32 (and the pairs of Set 33): linear and quadratic viscous roll damping.
struct RollDampingPair {
  double linear = 0.0;     // N m s (B2); in Set 33: percent of B2
  double quadratic = 0.0;  // N m s^2 (B3); in Set 33: percent of B3
  friend bool operator==(const RollDampingPair&, const RollDampingPair&) = default;
};

struct RollDampingInput {
  RollDampingModel model = RollDampingModel::none;  // TOML default; a deck always sets IDAMP
  int option2_method = 0;                  // IPRCNT: 1 user percentages (Set 33), 2 percentages from Option 1
  double kinematic_viscosity = 1.1892e-6;  // m^2/s (VNY), seawater at 15 degC (ITTC 7.5-02-01-03)
  double submerged_length = 0.0;           // m (AMODL), for the Reynolds number
  FlowRegime flow = FlowRegime::turbulent;  // MOD
  std::vector<int> eddy_shape_class;        // ITS, per interior station (1-4)
  std::vector<double> bilge_radius;         // m, RD, per interior station
  bool bilge_keels = false;                 // IBILGE = 1
  double bilge_keel_length = 0.0;           // m, AKELL
  double bilge_keel_width = 0.0;            // m, BEAMKL
  std::vector<BilgeKeelSection> bilge_keel_sections;
  // Set 32, one entry per Froude number of the file; a condition's entry is ConditionInputs's.
  std::vector<RollDampingPair> totals_per_froude;
  // Set 33: [interior station][Froude number] percentages.
  std::vector<std::vector<RollDampingPair>> percentages;
  friend bool operator==(const RollDampingInput&, const RollDampingInput&) = default;
};

}  // namespace seasweep::engine
