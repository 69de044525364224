#pragma once
// The encounter-frequency grid on which the SectionTable is computed: a property of the hull and
// the numerics only, never of the conditions of a sweep (docs/validation-section.md §3).
#include <vector>

namespace seasweep::engine {

// 50 points keep the cubic Hermite interpolation in ln omega within 0.1 % of each coefficient's
// largest value over the default range (measured 0.085 %, docs/validation-section.md §3). SMP allowed NFR
// <= 40.
inline constexpr int kDefaultFrequencyCount = 50;
// The default range of omega' = omega sqrt(Lpp/g). The top is head seas at lambda/L = 0.2 and
// Fn = 0.45 (omega' + Fn omega'^2 = 19.7); above it everything is held. The bottom is the
// low-encounter-frequency flag (engine/strip/wavelength_state.hpp): K b <= 0.004 there for B/L <= 0.2,
// where the 2-D asymptotics the table extrapolates with below the grid hold to about 1 %.
inline constexpr double kLowestNondimensionalFrequency = 0.2;
inline constexpr double kHighestNondimensionalFrequency = 20.0;
inline constexpr double kDefaultFrequencyMargin =
    1.2;  // default_frequency_grid: omega_min/1.2 .. 1.2 omega_max
// default_frequency_grid: lowest frequency as a fraction of the highest when min_omega -> 0.
inline constexpr double kLowestFrequencyFraction = 0.02;

// The hull's grid: `count` frequencies spaced geometrically (uniform in ln omega, the variable the
// table interpolates in) from kLowestNondimensionalFrequency to kHighestNondimensionalFrequency in
// omega sqrt(Lpp/g). Throws ModelError unless lpp, gravity > 0 and count >= 4.
std::vector<double> hull_frequency_grid(double lpp, double gravity, int count = kDefaultFrequencyCount);

// A geometric grid around a given band (for the `section` command and focused tests): `count`
// frequencies from max(min_omega / margin, kLowestFrequencyFraction * max_omega * margin) to
// max_omega * margin (rad/s). Throws ModelError unless 0 <= min_omega < max_omega, count >= 4 and margin
// >= 1.
std::vector<double> default_frequency_grid(double min_omega, double max_omega,
                                           int count = kDefaultFrequencyCount,
                                           double margin = kDefaultFrequencyMargin);

// Data Card Set 21 (NFR, OMIN, OMAX; a field <= 0 is undefined, a blank card field). With OMIN or OMAX
// defined: NFR frequencies uniform in omega' = omega sqrt(Lpp/g) from OMIN to OMAX, as punched, the
// undefined one from the default range. With only NFR: the hull grid with NFR frequencies. NFR
// undefined: kDefaultFrequencyCount. Throws ModelError for OMAX <= OMIN or fewer than 2 (4) points.
std::vector<double> frequency_grid_from_card21(int nfr, double omin, double omax, double lpp, double gravity);

}  // namespace seasweep::engine
