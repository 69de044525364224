#pragma once
// A Wigley hull ready for condition solves: ship model, strip model and section table.
#include <vector>

#include "engine/condition/solve_condition.hpp"
#include "engine/section/frequency_grid.hpp"
#include "engine/strip/hull_section_table.hpp"
#include "tests/support/focused_grid.hpp"
#include "tests/support/sample_hulls.hpp"

namespace seasweep::test {

struct SolvedHull {
  engine::ShipModel ship;
  engine::PreparedHull prepared;
};

// Wigley with zG = zB (so that the long-wave pitch and roll limits are exactly 1), kxx = 0.35 B,
// kyy = kzz = 0.25 L; the table covers `headings`, `froude_numbers` and `ratios`.
inline SolvedHull wigley_case(const WigleyParticulars& w, int stations, int offsets,
                              const std::vector<double>& headings, const std::vector<double>& froude_numbers,
                              const std::vector<double>& ratios, int frequencies = 30,
                              engine::CloseFitOptions options = {}, bool end_terms = false,
                              engine::ModelOptions model = {}) {
  engine::Hull hull = wigley_hull(w, stations, offsets, 1025.0);
  const engine::Buoyancy b = engine::compute_buoyancy(hull);
  engine::WholeShipMass mass{1025.0 * b.volume, 0.35 * w.beam, 0.25 * w.lpp, 0.25 * w.lpp, 0.0, b.zb,
                             std::nullopt};
  engine::AnalysisOptions analysis;
  analysis.end_terms = end_terms;
  analysis.transom_section = stations - 2;
  engine::ShipModel ship{"wigley", hull,  mass, {}, {headings, froude_numbers, {50.0}, ratios},
                         analysis, model, {}};
  std::vector<double> grid = focused_frequency_grid(hull, headings, froude_numbers, ratios, frequencies);
  engine::SectionTable table = engine::build_section_table(
      engine::section_table_input(hull, grid, engine::IrregularFrequencyMode::lid, options));
  engine::PreparedHull prepared = engine::make_prepared_hull(ship, std::move(table));
  return {std::move(ship), std::move(prepared)};
}

}  // namespace seasweep::test
