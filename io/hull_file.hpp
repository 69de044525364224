#pragma once
// Loads the ships of a hull file: an SMP card deck (any number of ships) or a TOML hull (one).
#include <string>
#include <vector>

#include "engine/ship_model.hpp"

namespace seasweep::io {

enum class HullFileFormat { deck, toml };

// The unit system a deck was written in (Data Card Set 4), for printing in the deck's own units.
enum class UnitSystem { si, feet_long_tons, meters_newtons, meters_kilonewtons };

struct LoadedShip {
  engine::ShipModel model;
  UnitSystem units = UnitSystem::si;
};

// By extension: .toml is a TOML hull, anything else a card deck. `water_density` (kg/m^3)
// overrides the density of every ship when given (decks carry none: seawater by default).
HullFileFormat hull_file_format(const std::string& path);
std::vector<LoadedShip> load_hull_file(const std::string& path,
                                       std::optional<double> water_density = std::nullopt);

}  // namespace seasweep::io
