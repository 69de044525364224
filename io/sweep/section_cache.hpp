#pragma once
// A hull's section-table cells in a cache folder, so that the shards of a sweep share one table per
// hull instead of each solving it (docs/architecture.md "Shared section tables"). `seasweep sections`
// writes <dir>/<group_name(hull)>.sections; `seasweep sweep --sections-cache DIR` reads it.
#include <string>
#include <vector>

#include "engine/section/section_table.hpp"
#include "engine/ship_model.hpp"

namespace seasweep::io {

// SHA-256 (hex) of everything the cells depend on: the program version, the hull file's content
// hash and the section-table input (the contours, the frequency grid, density, gravity, the
// close-fit options and the irregular-frequency treatment). A cache of another key is refused.
std::string section_cache_key(const engine::ShipModel& ship, const std::string& hull_sha256,
                              const engine::CloseFitOptions& options);

// <dir>/<group_name(hull_name)>.sections
std::string section_cache_path(const std::string& dir, const std::string& hull_name);

// Writes the cells under `key`, atomically (AtomicFile: a kill leaves no half file under the name).
// Throws OutputError.
void write_section_cache(const std::string& path, const std::string& hull_name, const std::string& key,
                         const std::vector<engine::SectionCell>& cells);

// Reads the cells of a cache written for `key` with `count` cells. A missing, damaged or foreign
// file, or one of another key (another hull file, other numerics, another program version), is a
// ConfigError that names the file and says how to rebuild it.
std::vector<engine::SectionCell> read_section_cache(const std::string& path, const std::string& hull_name,
                                                    const std::string& key, std::size_t count);

}  // namespace seasweep::io
