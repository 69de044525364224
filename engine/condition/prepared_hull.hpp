#pragma once
// One hull made ready for its condition solves: the strip model, the section table on the hull's
// frequency grid (the same whatever conditions are solved with it), and the viscous roll-damping model.
#include <optional>

#include "engine/roll/viscous_roll_damping.hpp"
#include "engine/section/section_table.hpp"
#include "engine/ship_model.hpp"
#include "engine/strip/strip_model.hpp"

namespace seasweep::engine {

struct PreparedHull {
  StripModel model;
  SectionTable table;
  std::optional<ViscousRollDampingModel> roll_damping;  // absent for roll_damping = "none"
  // The file's own conditions and roll inputs: THMD (Set 31) and the Set 32 columns are indexed by them.
  ConditionMatrix own_conditions;
  RollDampingInput roll_input;
  // For the loads and pressures (engine/loads): the geometry, the sectional masses (empty for
  // whole-ship mass data) and the Set 29 sections; the pressures' 2-D diffraction solves use the
  // table's own options (SectionTable::solve_options).
  Hull hull;
  std::vector<SectionMass> section_masses;
  std::vector<int> pressure_sections;
};

// The section-table builder for `ship` (the grid from Data Card Set 21 or the hull grid, the
// irregular-frequency treatment from the ship's options). A task graph solves its cells in parallel.
SectionTableBuilder section_table_builder(const ShipModel& ship, const CloseFitOptions& options = {});

// Everything else of the prepared hull around a built table. Throws ModelError.
PreparedHull make_prepared_hull(const ShipModel& ship, SectionTable table);

// Serial convenience for single runs and tests.
PreparedHull prepare_hull(const ShipModel& ship, const CloseFitOptions& options = {});

}  // namespace seasweep::engine
