#pragma once
// The hull's 2-D section coefficient table as the store's `sections` table (docs/store-schema.md:
// computed once per hull, stored so that downstream tools need not recompute it).
#include "engine/condition/prepared_hull.hpp"
#include "io/store/schema.hpp"

namespace seasweep::io {

inline constexpr const char* kSectionsTable = "sections";

// Dimensions (section, section_frequency), one section per strip; `section_station` indexes the
// hull group's `station`, `strip_begin_x`/`strip_end_x` bound the strip (store frame). The
// coefficients are per unit length in SI, roll about the section's waterline point O
// (docs/store-schema.md).
HullTable sections_table(const engine::PreparedHull& hull);

}  // namespace seasweep::io
