#pragma once
// One hull made ready for its condition solves: the strip model, the section table on the hull's
// frequency grid (the same whatever conditions are solved with it), and the viscous roll-damping model.
#include <optional>

#include "engine/condition/point_motion.hpp"
#include "engine/roll/viscous_roll_damping.hpp"
#include "engine/section/section_table.hpp"
#include "engine/ship_model.hpp"
#include "engine/strip/strip_model.hpp"

namespace seasweep::engine {

// A requested point in the program frame (x = x_from_fp - origin_from_fp) with its roles.
struct PreparedPoint {
  ShipPoint at;
  bool motion = true, relative = false;
};

// The one conversion of the input files' points to the program frame (docs/conventions.md).
std::vector<PreparedPoint> prepared_points(const std::vector<ShipPointRequest>& points,
                                           double origin_from_fp);

struct PreparedHull {
  StripModel model;
  SectionTable table;
  std::optional<ViscousRollDampingModel> roll_damping;  // absent for roll_damping = "none"
  // For the loads and pressures (engine/loads): the geometry, the sectional masses (empty for
  // whole-ship mass data) and the Set 29 sections; the pressures' 2-D diffraction solves use the
  // table's own options (SectionTable::solve_options).
  Hull hull;
  std::vector<SectionMass> section_masses;
  std::vector<int> pressure_sections;
  // The ship's [[points]] (ShipModel::points, same order) and the strips' mean drafts for the added
  // resistance (sectional_mean_drafts).
  std::vector<PreparedPoint> points;
  std::vector<double> mean_drafts;
};

// The section-table builder for `ship` (the grid from Data Card Set 21 or the hull grid, the
// irregular-frequency treatment from the ship's options). A task graph solves its cells in parallel.
SectionTableBuilder section_table_builder(const ShipModel& ship, const CloseFitOptions& options = {});

// Everything else of the prepared hull around a built table. Throws ModelError.
PreparedHull make_prepared_hull(const ShipModel& ship, SectionTable table);

// Serial convenience for single runs and tests.
PreparedHull prepare_hull(const ShipModel& ship, const CloseFitOptions& options = {});

}  // namespace seasweep::engine
