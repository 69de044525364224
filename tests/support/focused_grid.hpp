#pragma once
// A frequency grid focused on a test's own conditions, so that fast tests can use few frequencies.
// Production tables use the hull grid (engine/section/frequency_grid.hpp), which does not depend on
// the conditions; these tests compare against references, not against sweeps.
#include <vector>

#include "engine/section/frequency_grid.hpp"
#include "engine/strip/hull_section_table.hpp"

namespace seasweep::test {

// `count` geometric frequencies from the lowest |omega_e| / 1.2 to 1.2 times the highest (widened
// around a single frequency so that the interpolation has neighbours).
inline std::vector<double> focused_frequency_grid(const engine::Hull& hull,
                                                  const std::vector<double>& headings,
                                                  const std::vector<double>& froude_numbers,
                                                  const std::vector<double>& ratios, int count) {
  engine::EncounterRange range = engine::encounter_range(hull, headings, froude_numbers, ratios);
  if (range.max_omega <= range.min_omega) {
    range.min_omega *= 0.8;
    range.max_omega *= 1.25;
  }
  return engine::default_frequency_grid(range.min_omega, range.max_omega, count);
}

}  // namespace seasweep::test
