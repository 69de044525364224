#pragma once
// What a ship's file gives per condition (engine/condition/condition_inputs.hpp), looked up by the
// file's own condition axes (ShipModel::conditions, Data Card Sets 16-19) with io's axis rule
// (io/axis_match.hpp):
// - the THMD estimate (Set 31) of the own condition with the same heading, Froude number and wave
//   steepness; none for a condition that is not one of the file's own;
// - with Option 2 viscous roll damping, the Set 32 entry of the condition's Froude number; none for
//   another Froude number (the sweep config refuses it before any work: read_sweep_config).
#include "engine/condition/condition_inputs.hpp"
#include "engine/ship_model.hpp"
#include "engine/strip/condition_result.hpp"
#include "io/hull_file.hpp"

namespace seasweep::io {

engine::ConditionInputs condition_inputs(const LoadedShip& ship, const engine::Condition& condition);

// Over a sweep's conditions, in ConditionGrid order within a hull (the steepness fastest, then the
// Froude number, then the heading); empty when the file gives nothing per condition.
engine::HullConditionInputs condition_inputs(const LoadedShip& ship, const engine::ConditionMatrix& sweep);

}  // namespace seasweep::io
