#include "engine/condition/prepared_hull.hpp"

#include "engine/strip/added_resistance.hpp"
#include "engine/strip/hull_section_table.hpp"

namespace seasweep::engine {

SectionTableBuilder section_table_builder(const ShipModel& ship, const CloseFitOptions& options) {
  std::vector<double> grid = section_frequency_grid(ship.hull, ship.options.frequency_grid);
  return SectionTableBuilder(
      section_table_input(ship.hull, std::move(grid), ship.options.irregular_frequencies, options));
}

std::vector<PreparedPoint> prepared_points(const std::vector<ShipPointRequest>& points,
                                           double origin_from_fp) {
  std::vector<PreparedPoint> out;
  for (const ShipPointRequest& p : points)
    out.push_back({{p.x_from_fp - origin_from_fp, p.y, p.z}, p.motion, p.relative});
  return out;
}

PreparedHull make_prepared_hull(const ShipModel& ship, SectionTable table) {
  StripModel model = make_strip_model(ship);
  std::optional<ViscousRollDampingModel> roll;
  if (ship.roll_damping.model != RollDampingModel::none)
    roll.emplace(ship.hull, ship.roll_damping, model.mass.zg);
  std::vector<SectionMass> masses;
  if (const auto* s = std::get_if<std::vector<SectionMass>>(&ship.mass)) masses = *s;
  std::vector<PreparedPoint> points = prepared_points(ship.points, model.hydrostatics.origin_from_fp);
  return {std::move(model),  std::move(table),
          std::move(roll),   ship.hull,
          std::move(masses), ship.options.pressure_sections,
          std::move(points), sectional_mean_drafts(ship.hull)};
}

PreparedHull prepare_hull(const ShipModel& ship, const CloseFitOptions& options) {
  const SectionTableBuilder builder = section_table_builder(ship, options);
  std::vector<SectionCell> cells;
  cells.reserve(builder.section_count() * builder.frequency_count());
  for (std::size_t s = 0; s < builder.section_count(); ++s) {
    for (std::size_t f = 0; f < builder.frequency_count(); ++f) cells.push_back(builder.solve_cell(s, f));
  }
  return make_prepared_hull(ship, builder.assemble(std::move(cells)));
}

}  // namespace seasweep::engine
