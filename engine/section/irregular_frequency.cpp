#include "engine/section/irregular_frequency.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace seasweep::engine {
namespace {

constexpr double kPi = std::numbers::pi;
// Capytaine's safety factor on the deepest lid (abstract_meshes.py, lowest_lid_position).
constexpr double kLidSafetyFactor = 0.9;
// The rectangle estimate is 6 % low for a semicircle and higher for V shapes; search this window.
constexpr double kSearchLow = 0.85;
constexpr double kSearchHigh = 1.5;
// A conditioning peak counts when it exceeds the median of the window by this factor.
constexpr double kPeakFactor = 3.0;
// Skipped band around K*, chosen from the contamination measured in docs/validation-section.md.
constexpr double kBandBelow = 0.05;
constexpr double kBandAbove = 0.10;

double located(double estimate, const std::vector<double>& k, const std::vector<double>& condition) {
  if (condition.size() != k.size() || k.empty()) return estimate;
  std::vector<double> window;
  std::size_t best = k.size();
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (k[i] < kSearchLow * estimate || k[i] > kSearchHigh * estimate) continue;
    window.push_back(condition[i]);
    if (best == k.size() || condition[i] > condition[best]) best = i;
  }
  if (best == k.size() || window.size() < 3) return estimate;
  std::nth_element(window.begin(), window.begin() + window.size() / 2, window.end());
  const double median = window[window.size() / 2];
  return condition[best] > kPeakFactor * median ? k[best] : estimate;
}

}  // namespace

double rectangle_irregular_wavenumber(double beam, double draft, int n) {
  const double m = n * kPi / beam;
  return m / std::tanh(m * draft);
}

double automatic_lid_depth(double beam, double omega_max, double gravity) {
  const double ratio = kPi * gravity / (beam * omega_max * omega_max);
  if (ratio >= 1.0) return std::numeric_limits<double>::infinity();
  return kLidSafetyFactor * std::atanh(ratio) * beam / kPi;
}

std::vector<IrregularBand> irregular_bands(double beam, double draft, double k_max,
                                           const std::vector<double>& k,
                                           const std::vector<double>& condition_symmetric,
                                           const std::vector<double>& condition_antisymmetric) {
  std::vector<IrregularBand> bands;
  for (int n = 1;; ++n) {
    const double estimate = rectangle_irregular_wavenumber(beam, draft, n);
    if (kSearchLow * estimate > k_max) break;
    const bool symmetric = n % 2 == 1;
    const double centre = located(estimate, k, symmetric ? condition_symmetric : condition_antisymmetric);
    bands.push_back({centre * (1.0 - kBandBelow), centre * (1.0 + kBandAbove), symmetric});
  }
  return bands;
}

}  // namespace seasweep::engine
