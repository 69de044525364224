#pragma once
// The TOML hull format: everything an SMP deck holds, in SI units with the unit in every key
// name (docs/hull-format.md).
#include <string>
#include <string_view>

#include "engine/ship_model.hpp"

namespace seasweep::io {

// Reads a hull file. Every problem found is listed in one ConfigError, each line starting
// with "FILE:LINE:COLUMN: key".
engine::ShipModel read_hull_toml(const std::string& path);
engine::ShipModel read_hull_toml_text(std::string_view text, const std::string& file_name);

// Writes a hull file that read_hull_toml reads back to an equal model (17 significant digits).
std::string write_hull_toml(const engine::ShipModel& model);

}  // namespace seasweep::io
