#pragma once
// Motions of solved conditions as a readable table and as tidy CSV (one row per value).
#include <ostream>
#include <string>
#include <vector>

#include "engine/strip/condition_result.hpp"

namespace seasweep::io {

// Heading, Fn, lambda/L, omega_e, then amplitude and phase lag (deg) of the six modes
// (translations per wave amplitude, rotations per wave slope).
void print_motion_table(std::ostream& out, const std::string& hull, const engine::ConditionResult& result,
                        const std::vector<double>& wavelength_ratios);

// Columns: hull,heading_deg,froude_number,wave_steepness,wavelength_ratio,encounter_frequency,dof,
// amplitude,phase_lag_deg,real,imag,status. `header` writes the column line first.
void write_motion_csv(std::ostream& out, const std::string& hull, const engine::ConditionResult& result,
                      const std::vector<double>& wavelength_ratios, bool header);

}  // namespace seasweep::io
