#pragma once
// Plain geometric values shared by the hull and the 2-D section solver.
#include <vector>

namespace seasweep::engine {

// A point of a section contour: y positive to starboard, z positive up, origin in the
// undisturbed free surface on the centreplane (docs/conventions.md). Metres.
struct Point2 {
  double y = 0.0;
  double z = 0.0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

enum class SectionKind {
  surface_piercing,  // first point (y, 0) on the waterline, last point (0, z) on the centreplane (manual Fig.
                     // 4)
  submerged,         // first and last points on the centreplane, all below the surface (manual Fig. 5)
};

// Starboard half-contour of one station in the manual's order (Section III-A.1).
using HalfContour = std::vector<Point2>;

}  // namespace seasweep::engine
