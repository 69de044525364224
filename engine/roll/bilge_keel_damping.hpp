#pragma once
// Bilge-keel roll damping: Ikeda's normal-force and hull-pressure components (Ikeda, Komatsu,
// Himeno & Tanaka 1976/77, as summarised by Himeno 1981 and ITTC 7.5-02-07-04.5). Also used for
// Kato's (1966) bilge-keel correlation, which could not be found (docs/theory/roll-damping.md).
#include "engine/roll/eddy_damping.hpp"

namespace seasweep::engine {

// docs/theory/roll-damping.md §6: Ikeda's distance from the roll axis to a keel at the middle of the
// bilge circle, r = d sqrt((H0 - 0.293 R/d)^2 + (1 - OG/d - 0.293 R/d)^2).
double ikeda_bilge_keel_radius(const RollSectionShape& section, double og);

// docs/theory/roll-damping.md §6: the flow-velocity factor at the bilge, f = 1 + 0.3 exp(-160 (1 - sigma)).
double ikeda_bilge_velocity_factor(double area_coefficient);

// Ikeda's hull-pressure integrals A0 (under the negative pressure C_P-, uniform over the girth
// S0 on either side of the keel) and B0 (under the positive pressure C_P+, falling linearly
// along the girth from the keel to the waterline and to the centreline), per d^2, of the
// lever about the roll axis (docs/theory/roll-damping.md §6 derives both).
struct HullPressureIntegrals {
  double negative = 0.0;  // A0
  double positive = 0.0;  // B0
};
HullPressureIntegrals ikeda_hull_pressure_integrals(double half_beam_to_draft, double bilge_radius_to_draft,
                                                    double og_to_draft, double pressure_length_to_draft);

// One section with bilge keels (both sides), as Ikeda's formulas see it.
struct BilgeKeelSectionParameters {
  RollSectionShape section;
  double og = 0.0;           // m, positive down
  double keel_width = 0.0;   // m, b_BK
  double keel_radius = 0.0;  // m, r: roll axis to the keel (Set 28 RKCD, or ikeda_bilge_keel_radius)
};

// Equivalent linear damping per unit length of keel (both keels), N m s/rad per m.
struct BilgeKeelDampingPerLength {
  double normal_force = 0.0;   // B'_BKN
  double hull_pressure = 0.0;  // B'_BKH
};

// docs/theory/roll-damping.md §6:
//   B'_BKN = (8/(3 pi)) rho r^3 b f^2 omega phi_a C_D,  C_D = 22.5 b/(pi r f phi_a) + 2.4;
//   B'_BKH = (4/(3 pi)) rho r^2 d^2 f^2 omega phi_a (-A0 C_P- + B0 C_P+),
//   C_P+ = 1.2, C_P- = -22.5 b/(pi r f phi_a) - 1.2, S0 = 0.3 pi f r phi_a + 1.95 b.
BilgeKeelDampingPerLength ikeda_bilge_keel_damping_per_length(const BilgeKeelSectionParameters& p,
                                                              double omega, double amplitude, double density);

}  // namespace seasweep::engine
