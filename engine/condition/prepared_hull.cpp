#include "engine/condition/prepared_hull.hpp"

#include "engine/strip/hull_section_table.hpp"

namespace seasweep::engine {

SectionTableBuilder section_table_builder(const ShipModel& ship, const ConditionMatrix& conditions, const CloseFitOptions& options) {
  const EncounterRange range =
      encounter_range(ship.hull, conditions.headings_deg, conditions.froude_numbers, conditions.wavelength_ratios);
  std::vector<double> grid = section_frequency_grid(ship.hull, ship.options.frequency_grid, range);
  return SectionTableBuilder(section_table_input(ship.hull, std::move(grid), ship.options.irregular_frequencies, options));
}

PreparedHull make_prepared_hull(const ShipModel& ship, SectionTable table) {
  StripModel model = make_strip_model(ship);
  std::optional<ViscousRollDampingModel> roll;
  if (ship.roll_damping.model != RollDampingModel::none) roll.emplace(ship.hull, ship.roll_damping, model.mass.zg);
  return {std::move(model), std::move(table), std::move(roll), ship.conditions, ship.roll_damping};
}

PreparedHull prepare_hull(const ShipModel& ship, const ConditionMatrix& conditions, const CloseFitOptions& options) {
  const SectionTableBuilder builder = section_table_builder(ship, conditions, options);
  std::vector<SectionCell> cells;
  cells.reserve(builder.section_count() * builder.frequency_count());
  for (std::size_t s = 0; s < builder.section_count(); ++s) {
    for (std::size_t f = 0; f < builder.frequency_count(); ++f) cells.push_back(builder.solve_cell(s, f));
  }
  return make_prepared_hull(ship, builder.assemble(std::move(cells)));
}

}  // namespace seasweep::engine
