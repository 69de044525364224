#include "engine/section/frequency_grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

std::vector<double> geometric(double lo, double hi, int count) {
  std::vector<double> grid(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
    grid[static_cast<std::size_t>(i)] = lo * std::pow(hi / lo, static_cast<double>(i) / (count - 1));
  return grid;
}

double frequency_scale(double lpp, double gravity) {
  if (!(lpp > 0.0 && gravity > 0.0)) throw ModelError("Lpp", "Lpp and g must be > 0");
  return std::sqrt(gravity / lpp);  // omega = omega' sqrt(g/Lpp)
}

}  // namespace

std::vector<double> hull_frequency_grid(double lpp, double gravity, int count) {
  const double scale = frequency_scale(lpp, gravity);
  if (count < 4) throw ModelError("frequency count", "must be >= 4, got " + std::to_string(count));
  return geometric(kLowestNondimensionalFrequency * scale, kHighestNondimensionalFrequency * scale, count);
}

std::vector<double> default_frequency_grid(double min_omega, double max_omega, int count, double margin) {
  if (!(min_omega >= 0.0 && max_omega > min_omega && std::isfinite(max_omega))) {
    throw ModelError("frequency range", "needs 0 <= min_omega < max_omega, got " + std::to_string(min_omega) +
                                            ", " + std::to_string(max_omega));
  }
  if (count < 4) throw ModelError("frequency count", "must be >= 4, got " + std::to_string(count));
  if (!(margin >= 1.0)) throw ModelError("frequency margin", "must be >= 1");
  const double hi = max_omega * margin;
  const double lo = std::max(min_omega / margin, kLowestFrequencyFraction * hi);
  return geometric(lo, hi, count);
}

std::vector<double> frequency_grid_from_card21(int nfr, double omin, double omax, double lpp,
                                               double gravity) {
  const double scale = frequency_scale(lpp, gravity);
  const int count = nfr > 0 ? nfr : kDefaultFrequencyCount;
  if (!(omin > 0.0) && !(omax > 0.0)) return hull_frequency_grid(lpp, gravity, count);
  const double lo = (omin > 0.0 ? omin : kLowestNondimensionalFrequency) * scale;
  const double hi = (omax > 0.0 ? omax : kHighestNondimensionalFrequency) * scale;
  if (!(hi > lo)) throw ModelError("OMAX", "must exceed OMIN");
  if (count < 2) throw ModelError("NFR", "must be >= 2");
  std::vector<double> grid(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) grid[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / (count - 1);
  return grid;
}

}  // namespace seasweep::engine
