#include "io/hull_file.hpp"

#include <algorithm>
#include <cctype>

#include "io/config/hull_toml.hpp"
#include "io/deck/deck_convert.hpp"

namespace seasweep::io {

HullFileFormat hull_file_format(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.size() >= 5 && lower.compare(lower.size() - 5, 5, ".toml") == 0 ? HullFileFormat::toml
                                                                               : HullFileFormat::deck;
}

std::vector<LoadedShip> load_hull_file(const std::string& path, std::optional<double> water_density) {
  std::vector<LoadedShip> ships;
  if (hull_file_format(path) == HullFileFormat::toml) {
    ships.push_back(load_hull_toml(path));
  } else {
    ships = load_deck_ships(path, water_density.value_or(engine::kSeawaterDensity));
  }
  if (water_density) {
    for (LoadedShip& s : ships) s.model.hull = s.model.hull.with_water_density(*water_density);
  }
  return ships;
}

}  // namespace seasweep::io
