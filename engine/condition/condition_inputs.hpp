#pragma once
// What a hull's input file gives for single conditions rather than for the hull: io looks it up for
// each condition of a sweep (io/config/condition_inputs.hpp), so the engine never maps a condition back
// to a file's own condition axes (docs/architecture.md, "From deck to store").
#include <cstddef>
#include <optional>
#include <vector>

namespace seasweep::engine {

struct ConditionInputs {
  // rad: the roll iteration's first amplitude; absent: SolveOptions::roll_initial_estimate or the
  // wave slope (engine/roll/roll_iteration.hpp).
  std::optional<double> roll_amplitude_estimate;
  // With Option 2 viscous roll damping: the entry of RollDampingInput::totals_per_froude (and of each
  // row of its percentages) that holds this condition's B2, B3; absent: none does, and the condition
  // is refused (invalid_input).
  std::optional<std::size_t> roll_damping_entry;
  friend bool operator==(const ConditionInputs&, const ConditionInputs&) = default;
};

// One hull's inputs over a sweep's conditions, by the condition's position within the hull
// (ConditionGrid::id % per_hull: the steepness varies fastest, then the Froude number, then the
// heading); empty: none for any condition.
using HullConditionInputs = std::vector<ConditionInputs>;

}  // namespace seasweep::engine
