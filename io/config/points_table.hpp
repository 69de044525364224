#pragma once
// The [[points]] tables of hull files and sweep configs: named points fixed in the ship whose
// motions the sweep stores (docs/hull-format.md "Points", docs/sweep-config.md).
#include <string>
#include <vector>

#include "engine/ship_model.hpp"
#include "io/config/toml_fields.hpp"

namespace seasweep::io {

// Reads `[[points]]` of `root`: name, x_from_fp_m, y_m, z_m (the hull file's frame: x aft of the FP,
// y to starboard, z up from the waterline) and roles, a non-empty array of "motion" and
// "relative". Every problem (a missing or non-finite field, an unknown role, a repeated name) is
// added to the table's problems with its line.
std::vector<engine::ShipPointRequest> read_points_table(TomlTable& root);

// The [[points]] tables that read_points_table reads back to `points` (17 significant digits).
std::string write_points_table(const std::vector<engine::ShipPointRequest>& points);

// A hull's points with a sweep's: a sweep point replaces the hull's point of the same name in its
// place, the others follow in the sweep's order.
std::vector<engine::ShipPointRequest> merge_points(std::vector<engine::ShipPointRequest> hull,
                                                   const std::vector<engine::ShipPointRequest>& sweep);

}  // namespace seasweep::io
