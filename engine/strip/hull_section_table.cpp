#include "engine/strip/hull_section_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/section/frequency_grid.hpp"

namespace seasweep::engine {

EncounterRange encounter_range(const Hull& hull, const std::vector<double>& headings_deg,
                               const std::vector<double>& froude_numbers,
                               const std::vector<double>& wavelength_ratios) {
  EncounterRange r{std::numeric_limits<double>::infinity(), 0.0};
  const double g = hull.gravity();
  for (double heading : headings_deg) {
    for (double fn : froude_numbers) {
      const double speed = fn * std::sqrt(g * hull.lpp());
      for (double ratio : wavelength_ratios) {
        const double k = 2.0 * std::numbers::pi / (ratio * hull.lpp());
        const double omega =
            std::abs(std::sqrt(g * k) - k * speed * std::cos(heading * std::numbers::pi / 180.0));
        r.min_omega = std::min(r.min_omega, omega);
        r.max_omega = std::max(r.max_omega, omega);
      }
    }
  }
  if (!(r.max_omega > 0.0)) r = {0.0, 0.0};
  return r;
}

std::vector<double> section_frequency_grid(const Hull& hull, const FrequencyGridRequest& request) {
  if (request.count || request.min_nondimensional || request.max_nondimensional) {
    return frequency_grid_from_card21(request.count.value_or(0), request.min_nondimensional.value_or(0.0),
                                      request.max_nondimensional.value_or(0.0), hull.lpp(), hull.gravity());
  }
  return hull_frequency_grid(hull.lpp(), hull.gravity());
}

SectionTableInput section_table_input(const Hull& hull, std::vector<double> omegas,
                                      IrregularFrequencyMode treatment, CloseFitOptions options) {
  SectionTableInput in;
  for (const Strip& s : hull.strips()) {
    in.contours.push_back(hull.stations()[s.station].offsets);
    in.kinds.push_back(hull.stations()[s.station].kind);
  }
  in.omegas = std::move(omegas);
  in.density = hull.water_density();
  in.gravity = hull.gravity();
  options.irregular = treatment;
  in.options = options;
  return in;
}

}  // namespace seasweep::engine
