#pragma once
// The section table of one hull: its interior sections on the hull's frequency grid.
#include <vector>

#include "engine/section/frequency_grid.hpp"
#include "engine/section/section_table.hpp"
#include "engine/ship_model.hpp"

namespace seasweep::engine {

// The smallest and largest |omega_e| (rad/s) over the headings, Froude numbers and wavelength
// ratios (both 0 when every |omega_e| is 0), for grids focused on a test's conditions; the hull grid does
// not depend on them.
struct EncounterRange {
  double min_omega = 0.0;
  double max_omega = 0.0;
};
EncounterRange encounter_range(const Hull& hull, const std::vector<double>& headings_deg,
                               const std::vector<double>& froude_numbers,
                               const std::vector<double>& wavelength_ratios);

// The grid: Data Card Set 21 where given (frequency_grid_from_card21), otherwise the hull grid
// (hull_frequency_grid). It depends on the hull and the request only, never on the conditions.
std::vector<double> section_frequency_grid(const Hull& hull, const FrequencyGridRequest& request);

// The interior sections of `hull` with `options.irregular` set from the treatment.
SectionTableInput section_table_input(const Hull& hull, std::vector<double> omegas,
                                      IrregularFrequencyMode treatment, CloseFitOptions options = {});

}  // namespace seasweep::engine
