#include "io/config/condition_inputs.hpp"

#include <algorithm>

#include "io/axis_match.hpp"

namespace seasweep::io {
namespace {

bool gives_any(const LoadedShip& ship) {
  return ship.model.roll_damping.model == engine::RollDampingModel::smp_option2 ||
         std::any_of(ship.roll_amplitude_estimates.begin(), ship.roll_amplitude_estimates.end(),
                     [](const std::optional<double>& e) { return e.has_value(); });
}

}  // namespace

engine::ConditionInputs condition_inputs(const LoadedShip& ship, const engine::Condition& c) {
  const engine::ConditionMatrix& own = ship.model.conditions;
  const auto h = axis_position(own.headings_deg, c.heading_deg),
             f = axis_position(own.froude_numbers, c.froude_number),
             s = axis_position(own.wave_steepness, c.wave_steepness);
  engine::ConditionInputs in;
  if (h && f && s) {
    // THMD order (Set 31): the wave steepness varies fastest, then the Froude number, then the heading.
    const std::size_t i = (*h * own.froude_numbers.size() + *f) * own.wave_steepness.size() + *s;
    if (i < ship.roll_amplitude_estimates.size())
      in.roll_amplitude_estimate = ship.roll_amplitude_estimates[i];
  }
  if (ship.model.roll_damping.model == engine::RollDampingModel::smp_option2) in.roll_damping_entry = f;
  return in;
}

engine::HullConditionInputs condition_inputs(const LoadedShip& ship, const engine::ConditionMatrix& sweep) {
  engine::HullConditionInputs out;
  if (!gives_any(ship)) return out;
  for (double heading : sweep.headings_deg) {
    for (double fn : sweep.froude_numbers) {
      for (double steepness : sweep.wave_steepness)
        out.push_back(condition_inputs(ship, {heading, fn, steepness}));
    }
  }
  return out;
}

}  // namespace seasweep::io
