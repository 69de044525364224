#pragma once
// Writes an operability evaluation into a store as the group /operability/<name> (docs/store-schema.md
// "Operability"), replacing an earlier one of the same name. Opens the store read-write through
// the same checks and HDF5 file lock as the sweep's writer, so a running sweep makes it fail cleanly.
#include <string>
#include <vector>

namespace seasweep::io {

struct OperabilityTable {
  std::string name;  // the criteria's name: the group's
  std::string criteria_file, criteria_source, spectrum;
  double gamma = 0.0, spreading = 0.0;
  std::vector<std::string> criteria;   // labels, one per criterion
  std::vector<double> limits;          // per criterion
  std::vector<double> hs, tp, weight;  // per sea state
  // Over (hull, heading, froude_number, wave_steepness) in the store's axis order, row-major:
  std::vector<double> index;     // the operability index (NaN: not evaluated)
  std::vector<double> limiting;  // the limiting criterion's position, -1 for none
  // Over (hull, heading, froude_number, wave_steepness, sea_state, criterion):
  std::vector<double> value;
};

void write_operability(const std::string& store_path, const OperabilityTable& table);

}  // namespace seasweep::io
