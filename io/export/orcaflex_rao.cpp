#include "io/export/orcaflex_rao.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "io/export/export_support.hpp"

namespace seasweep::io {

std::vector<OrcaFlexRaoRow> orcaflex_rao_rows(const StoredCondition& c, const std::vector<double>& ratios,
                                              std::vector<double>& skipped) {
  constexpr int kModes = engine::kDegreesOfFreedom;
  std::vector<std::size_t> order(ratios.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return c.wave_frequency[a] > c.wave_frequency[b]; });
  std::vector<OrcaFlexRaoRow> rows;
  for (std::size_t w : order) {
    OrcaFlexRaoRow row;
    bool finite = std::isfinite(c.wave_frequency[w]) && c.wave_frequency[w] > 0.0;
    for (int j = 0; j < kModes; ++j) {
      // Rotations are stored per wave slope k zeta_a: times k for per unit amplitude (rad/m).
      const double per_amplitude = j < 3 ? 1.0 : c.wavenumber[w] * 180.0 / std::numbers::pi;
      row.rao[j] = kForwardPortSign[j] * per_amplitude * c.motion[w * kModes + j];
      finite = finite && std::isfinite(row.rao[j].real()) && std::isfinite(row.rao[j].imag());
    }
    if (!finite) {
      skipped.push_back(ratios[w]);
      continue;
    }
    row.period_s = 2.0 * std::numbers::pi / c.wave_frequency[w];
    rows.push_back(row);
  }
  return rows;
}

}  // namespace seasweep::io
