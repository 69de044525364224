#pragma once
// Irregular frequencies of the source method: estimates, the automatic lid depth, and the
// band that SMP-style interpolation skips (docs/theory/frank-close-fit.md §6).
#include <vector>

namespace seasweep::engine {

// How the close-fit solver deals with irregular frequencies.
enum class IrregularFrequencyMode {
  lid,          // interior lid panels with zero normal velocity (default; Capytaine's remedy)
  interpolate,  // SMP's remedy: solve without a lid, then the SectionTable skips and interpolates the band
  none,         // no remedy (tests)
};

// n-th irregular wavenumber K_n = omega_n^2/g of a rectangle of beam B and draft T:
// K_n = (n pi / B) coth(n pi T / B). Odd n spoil heave, even n sway and roll
// (docs/theory/frank-close-fit.md §6).
double rectangle_irregular_wavenumber(double beam, double draft, int n);

// Deepest admissible lid below the waterline for a waterline beam B and highest frequency omega_max:
// d = 0.9 artanh(pi g / (B omega_max^2)) B / pi (Capytaine's lowest_lid_position, p = 1/B in 2-D).
// Returns +infinity when pi g / B >= omega_max^2: no irregular frequency below omega_max, no lid needed.
double automatic_lid_depth(double beam, double omega_max, double gravity);

// The interpolate remedy: band of wavenumbers skipped around each irregular frequency.
struct IrregularBand {
  double k_low = 0.0;     // rad/m, K = omega^2/g
  double k_high = 0.0;    // rad/m
  bool symmetric = true;  // true: spoils heave; false: spoils sway and roll
};

// Bands for one surface-piercing section up to wavenumber k_max. Each band is centred on the
// irregular wavenumber K*: the rectangle estimate K_n with the waterline beam and the draft,
// moved to the wavenumber of the largest condition number within [kSearchLow, kSearchHigh] K_n
// when that peak stands out (condition numbers given at the grid wavenumbers, ascending; pass
// empty vectors to use the estimate alone). The band is [K*(1 - kBandBelow), K*(1 + kBandAbove)].
std::vector<IrregularBand> irregular_bands(double beam, double draft, double k_max,
                                           const std::vector<double>& grid_wavenumbers,
                                           const std::vector<double>& condition_symmetric,
                                           const std::vector<double>& condition_antisymmetric);

}  // namespace seasweep::engine
