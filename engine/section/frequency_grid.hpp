#pragma once
// The encounter-frequency grid on which the SectionTable is computed.
#include <vector>

namespace seasweep::engine {

inline constexpr int kDefaultFrequencyCount = 40;  // SMP allowed NFR <= 40 (Data Card Set 21); the limit is lifted
inline constexpr double kDefaultFrequencyMargin = 1.2;  // grid reaches omega_min/1.2 .. 1.2 omega_max
// Lowest grid frequency as a fraction of the highest when the sweep reaches omega_e -> 0.
inline constexpr double kLowestFrequencyFraction = 0.02;

// Default rule: `count` frequencies spaced geometrically (uniform in ln omega, so that the relative
// resolution is the same at the low-frequency end where a33 grows like ln(1/omega)) from
// max(min_omega / margin, kLowestFrequencyFraction * max_omega * margin) to max_omega * margin (rad/s).
// Throws ModelError unless 0 <= min_omega < max_omega, count >= 4 and margin >= 1.
std::vector<double> default_frequency_grid(double min_omega, double max_omega,
                                           int count = kDefaultFrequencyCount,
                                           double margin = kDefaultFrequencyMargin);

// Data Card Set 21: NFR frequencies uniform in the nondimensional omega' = omega sqrt(Lpp/g) from
// OMIN to OMAX. A field <= 0 means "undefined" (blank card field) and is supplied from the default
// rule for the range [min_omega, max_omega] of encounter frequencies the sweep needs.
std::vector<double> frequency_grid_from_card21(int nfr, double omin, double omax, double lpp, double gravity,
                                               double min_omega, double max_omega);

}  // namespace seasweep::engine
