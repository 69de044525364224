#pragma once
// Validation and geometric properties of one station's offset contour.
#include "engine/hull/geometry.hpp"

namespace seasweep::engine {

// Properties of the full (port + starboard) section below the waterline.
struct SectionProperties {
  double area = 0.0;        // m^2, both sides
  double centroid_z = 0.0;  // m, height of the centre of area (negative below the waterline)
  double half_beam = 0.0;   // m, waterline half-breadth b (0 for a submerged section)
  double lowest_z = 0.0;    // m, the deepest offset point
};

// The kind the manual's ordering implies: a first point on the waterline away from the
// centreplane is surface-piercing (Fig. 4); a first point on the centreplane below the
// surface is fully submerged (Fig. 5).
SectionKind classify_contour(const HalfContour& contour);

// Checks the manual's rules (Section III-A.1, Appendix B.2) and throws ModelError naming
// the offending point: at least 2 points, y >= 0, z <= 0, the first and last points where
// the kind requires them, z non-increasing along a surface-piercing contour (y single-valued
// in z), no zero-length segments, and no self-intersection.
void validate_contour(const HalfContour& contour, SectionKind kind);

// Area and centroid by the exact polygon (shoelace) integrals of the contour closed along the
// centreplane and the waterline; exact for the polygon, so flat bottoms need no modification.
SectionProperties section_properties(const HalfContour& contour, SectionKind kind);

}  // namespace seasweep::engine
