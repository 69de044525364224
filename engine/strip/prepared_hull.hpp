#pragma once
// One hull made ready for its condition solves: the strip model and the section table on a
// grid that covers the encounter frequencies of the given conditions.
#include "engine/section/section_table.hpp"
#include "engine/ship_model.hpp"
#include "engine/strip/strip_model.hpp"

namespace seasweep::engine {

struct PreparedHull {
  StripModel model;
  SectionTable table;
};

// The section-table builder for `ship` and `conditions` (the grid from Data Card Set 21 or the
// default rule, the irregular-frequency treatment from the ship's options). A task graph solves
// its cells in parallel; build_section_table solves them serially.
SectionTableBuilder section_table_builder(const ShipModel& ship, const ConditionMatrix& conditions,
                                          const CloseFitOptions& options = {});

// Serial convenience for single runs and tests.
PreparedHull prepare_hull(const ShipModel& ship, const ConditionMatrix& conditions, const CloseFitOptions& options = {});

}  // namespace seasweep::engine
