#pragma once
// Loads the ships of a hull file: an SMP card deck (any number of ships) or a TOML hull (one).
#include <optional>
#include <string>
#include <vector>

#include "engine/ship_model.hpp"
#include "io/report/report_options.hpp"

namespace seasweep::io {

enum class HullFileFormat { deck, toml };

// The unit system a deck was written in (Data Card Set 4), for printing in the deck's own units.
enum class UnitSystem { si, feet_long_tons, meters_newtons, meters_kilonewtons };

// One ship of a hull file: the engine's model and what only io reads of the file.
struct LoadedShip {
  engine::ShipModel model;
  UnitSystem units = UnitSystem::si;
  ReportOptions report;
  // Data Card Set 31 THMD (viscous_roll_damping.roll_amplitude_estimates_rad in TOML), rad: the
  // estimated maximum roll amplitude of each of the file's own conditions (model.conditions), the
  // wave steepness varying fastest, then the Froude number, then the heading; nullopt or missing:
  // none. Given to the engine per condition by io/config/condition_inputs.hpp.
  std::vector<std::optional<double>> roll_amplitude_estimates;
  friend bool operator==(const LoadedShip&, const LoadedShip&) = default;
};

// By extension: .toml is a TOML hull, anything else a card deck. `water_density` (kg/m^3)
// overrides the density of every ship when given (decks carry none: seawater by default).
HullFileFormat hull_file_format(const std::string& path);
std::vector<LoadedShip> load_hull_file(const std::string& path,
                                       std::optional<double> water_density = std::nullopt);

}  // namespace seasweep::io
