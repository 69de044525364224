#pragma once
// The per-strip section particulars the viscous roll-damping models use, taken from the hull
// offsets and the roll-damping inputs (docs/theory/roll-damping.md §3).
#include <cstddef>
#include <vector>

#include "engine/hull/hull.hpp"
#include "engine/roll/eddy_damping.hpp"
#include "engine/roll/roll_damping_input.hpp"

namespace seasweep::engine {

struct RollSection {
  std::size_t station = 0;    // index into Hull::stations()
  double x_from_fp = 0.0;     // m, the station
  double strip_length = 0.0;  // m
  double area = 0.0;          // m^2, both sides
  double wetted_girth = 0.0;  // m, both sides
  bool surface_piercing = true;
  RollSectionShape shape;    // B, d, sigma and the bilge radius chosen by the rule below
  double keel_length = 0.0;  // m of bilge keel (each side) within the strip; 0: none
  double keel_width = 0.0;   // m, b_BK
  double keel_radius = 0.0;  // m, roll axis to the keel; 0: Ikeda's estimate is used
};

// One RollSection per strip, fore to aft (strip k is interior station k + 1). Rules:
// * bilge radius: RD of Set 26 where it is meaningful (a station with a bilge keel or ITS = 2,
//   or every station when no ITS classes are given), limited to min(d, B/2); otherwise, and where
//   RD <= 0, Ikeda's estimate from the section fullness;
// * bilge keels (IBILGE = 1): with Set 28 rows, the keel occupies the strips whose DELTAD > 0,
//   with width DELTAD, radius RKCD, and the total length AKELL shared in proportion to the
//   strip lengths (each strip's own length if AKELL = 0); without Set 28 rows, a keel of
//   width BEAMKL and length AKELL centred on the fullest section.
// Throws ModelError when a per-station input has the wrong count or an ITS outside 1-4.
std::vector<RollSection> roll_sections(const Hull& hull, const RollDampingInput& input);

}  // namespace seasweep::engine
