#pragma once
// The TOML hull format: everything an SMP deck holds, in SI units with the unit in every key
// name (docs/hull-format.md).
#include <string>
#include <string_view>

#include "engine/ship_model.hpp"
#include "io/hull_file.hpp"

namespace seasweep::io {

// Reads a hull file: the ship with what only io reads of it (the report options, THMD). Every
// problem found is listed in one ConfigError, each line starting with "FILE:LINE:COLUMN: key".
LoadedShip load_hull_toml(const std::string& path);
LoadedShip load_hull_toml_text(std::string_view text, const std::string& file_name);
// The engine's part only.
engine::ShipModel read_hull_toml(const std::string& path);
engine::ShipModel read_hull_toml_text(std::string_view text, const std::string& file_name);

// Writes a hull file that load_hull_toml reads back to an equal ship (17 significant digits).
std::string write_hull_toml(const LoadedShip& ship);

}  // namespace seasweep::io
