#pragma once
// Added resistance in regular head and bow waves by the radiated-energy method of Gerritsma &
// Beukelman (1972) on the strip-theory data of one wavelength (docs/theory/added-resistance.md).
#include <complex>
#include <optional>
#include <vector>

#include "engine/hull/hull.hpp"
#include "engine/strip/strip_integrals.hpp"
#include "engine/strip/strip_model.hpp"
#include "engine/strip/wavelength_state.hpp"

namespace seasweep::engine {

// The vertical velocity of the water relative to a strip, per unit wave amplitude, program frame:
// v(x) = wave exp(-i kappa x) + constant + slope x (docs/theory/added-resistance.md §2).
struct StripRelativeVelocity {
  std::complex<double> wave, constant, slope;
};

// The strips' 2-D heave data at the encounter frequency and the steady speed.
struct SectionalDampingInput {
  std::vector<StripSpan> spans;  // program frame, fore to aft
  std::vector<double> a33, b33;  // per strip: kg/m and kg/(m s), at |omega_e|
  double speed = 0.0;            // m/s, the ship's forward speed V (inflow +V along x)
  double kappa = 0.0;            // k_x of the wave term (rad/m)
  // The strip whose aft end is a transom (IEND = 1): the flow leaves it, a33 does not fall to 0 there.
  std::optional<std::size_t> transom_strip;
};

// Mean power absorbed by the speed-corrected sectional damping b33* = b33 + V da33/dx (x aft):
// P = 1/2 int b33*(x) |v(x)|^2 dx, W per unit wave amplitude squared (W/m^2). a33 is constant on
// each strip, so da33/dx is a jump at each strip end (to and from 0 at the hull's ends, none at a
// transom); the strip integrals are exact. Throws ModelError for mismatched sizes.
double sectional_damping_power(const SectionalDampingInput& input,
                               const std::vector<StripRelativeVelocity>& velocity);

// Per strip, v = i omega_0 zeta* - (i omega_e + V d/dx)(eta3 - x eta5), zeta* the incident wave on
// the centreplane attenuated by the Smith factor exp(-k T*) at the strip's mean draft T* (m).
std::vector<StripRelativeVelocity> relative_vertical_velocity(const WavelengthState& state,
                                                              const StripModel& model,
                                                              const std::vector<double>& mean_drafts);

// The sectional mean draft T* = A / B_wl of each strip's section (m); a submerged section (no
// waterline) takes the depth of its centroid. Same order as Hull::strips() and StripModel::spans.
std::vector<double> sectional_mean_drafts(const Hull& hull);

struct AddedResistance {
  double force = 0.0;           // R_aw per zeta_a^2, N/m^2 (positive: a resistance)
  double coefficient = 0.0;     // R_aw / (rho g zeta_a^2 B^2 / Lpp)
  double radiated_power = 0.0;  // mean power radiated by the relative motion, W/m^2 per zeta_a^2
};

// Gerritsma & Beukelman: R_aw = -k cos(mu) / (2 omega_e) int b33* |v|^2 dx
// (docs/theory/added-resistance.md §3), for head to beam seas (90 <= mu <= 270 deg). NaN (all three fields)
// where the wavelength was not computed, its heave or pitch is NaN, or the heading is outside the method's
// range (following to quartering seas). Needs state.eta solved (solve_vertical).
AddedResistance gerritsma_beukelman(const WavelengthState& state, const StripModel& model,
                                    const std::vector<double>& mean_drafts);

}  // namespace seasweep::engine
