#include "engine/hull/section_shape.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

// Coordinates closer than this to a reference line count as on it (offsets are tabulated
// to about 1e-4 of the unit, far coarser than this).
constexpr double kOnLineTolerance = 1e-9;

std::string point_text(const HalfContour& c, std::size_t i) {
  std::ostringstream s;
  s << "point " << i + 1 << " (y=" << c[i].y << ", z=" << c[i].z << ")";
  return s.str();
}

double cross(Point2 o, Point2 a, Point2 b) { return (a.y - o.y) * (b.z - o.z) - (a.z - o.z) * (b.y - o.y); }

bool segments_cross(Point2 a, Point2 b, Point2 c, Point2 d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// The closed half-polygon: the contour plus the centreplane (and, if surface-piercing, the
// waterline) back to the first point.
HalfContour closed_polygon(const HalfContour& c, SectionKind kind) {
  HalfContour p = c;
  if (kind == SectionKind::surface_piercing) p.push_back({0.0, 0.0});
  return p;
}

}  // namespace

SectionKind classify_contour(const HalfContour& contour) {
  if (!contour.empty() && std::abs(contour.front().z) <= kOnLineTolerance &&
      contour.front().y > kOnLineTolerance) {
    return SectionKind::surface_piercing;
  }
  return SectionKind::submerged;
}

void validate_contour(const HalfContour& c, SectionKind kind) {
  if (c.size() < 2)
    throw ModelError("offsets",
                     "a section needs at least 2 offset points, found " + std::to_string(c.size()));
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!std::isfinite(c[i].y) || !std::isfinite(c[i].z))
      throw ModelError("offsets", point_text(c, i) + " is not finite");
    if (c[i].y < -kOnLineTolerance)
      throw ModelError("offsets", point_text(c, i) + " has y < 0; offsets are the starboard half (y >= 0)");
    if (c[i].z > kOnLineTolerance)
      throw ModelError("offsets",
                       point_text(c, i) + " has z > 0; offsets lie at or below the waterline (z <= 0)");
  }
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    if (std::hypot(c[i + 1].y - c[i].y, c[i + 1].z - c[i].z) <= kOnLineTolerance) {
      throw ModelError("offsets", point_text(c, i + 1) + " repeats the previous point (zero-length segment)");
    }
  }
  const std::size_t last = c.size() - 1;
  if (std::abs(c[last].y) > kOnLineTolerance) {
    throw ModelError("offsets", point_text(c, last) +
                                    " must lie on the centreplane (y = 0): the contour ends at the keel");
  }
  if (kind == SectionKind::surface_piercing) {
    if (std::abs(c[0].z) > kOnLineTolerance || c[0].y <= kOnLineTolerance) {
      throw ModelError(
          "offsets",
          point_text(c, 0) + " must be the waterline point (y > 0, z = 0) of a surface-piercing section");
    }
    if (c[last].z >= -kOnLineTolerance)
      throw ModelError("offsets", point_text(c, last) + " must lie below the waterline");
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
      if (c[i + 1].z > c[i].z + kOnLineTolerance) {
        throw ModelError(
            "offsets",
            point_text(c, i + 1) +
                " rises above the previous point; a surface-piercing contour runs "
                "from the waterline down to the keel with y single-valued in z (manual Appendix B.2)");
      }
    }
  } else {
    if (std::abs(c[0].y) > kOnLineTolerance) {
      throw ModelError(
          "offsets",
          point_text(c, 0) + " must lie on the centreplane (y = 0): a submerged contour starts at its top");
    }
    if (c[0].z >= -kOnLineTolerance)
      throw ModelError("offsets",
                       point_text(c, 0) + " must lie below the waterline (z < 0) for a submerged section");
    if (c[last].z >= c[0].z)
      throw ModelError(
          "offsets",
          point_text(c, last) +
              " must lie below the first point: a submerged contour runs from its top to its bottom");
  }
  const HalfContour p = closed_polygon(c, kind);
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segments_cross(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) {
        throw ModelError("offsets", "the contour crosses itself between " + point_text(c, std::min(i, last)) +
                                        " and " + point_text(c, std::min(j, last)));
      }
    }
  }
}

SectionProperties section_properties(const HalfContour& c, SectionKind kind) {
  SectionProperties s;
  if (c.empty()) return s;
  const HalfContour p = closed_polygon(c, kind);
  double twice_area = 0.0, moment_z = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2 a = p[i], b = p[(i + 1) % p.size()];
    const double w = a.y * b.z - b.y * a.z;
    twice_area += w;
    moment_z += (a.z + b.z) * w;
  }
  // The contour runs clockwise (y to the right, z up), so the shoelace sum is negative.
  const double half_area = -0.5 * twice_area;
  s.area = 2.0 * half_area;
  s.centroid_z = half_area > 0.0 ? -moment_z / (6.0 * half_area) : 0.0;
  s.half_beam = kind == SectionKind::surface_piercing ? c.front().y : 0.0;
  s.lowest_z = std::min_element(c.begin(), c.end(), [](Point2 a, Point2 b) { return a.z < b.z; })->z;
  return s;
}

}  // namespace seasweep::engine
