#pragma once
// The (section x frequency) cells of one hull's section table, solved in parallel: what
// `seasweep sections` caches so that the shards of a sweep share one table per hull instead of
// each building it (SweepPlan::section_cells, docs/architecture.md "Shared section tables").
#include <vector>

#include "engine/section/section_table.hpp"
#include "engine/ship_model.hpp"

namespace seasweep::engine {

// cells[section * frequency_count + frequency] of section_table_builder(ship, options), the cells
// the sweep's flow graph solves (bit-identical: each cell is solved alone). threads 0: all cores.
// Throws ModelError / NumericalError as the sweep's hull preparation does.
std::vector<SectionCell> solve_section_cells(const ShipModel& ship, const CloseFitOptions& options,
                                             int threads = 0);

}  // namespace seasweep::engine
