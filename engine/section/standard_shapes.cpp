#include "engine/section/standard_shapes.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

void require_positive(const char* field, double value) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw ModelError(field, "must be > 0, got " + std::to_string(value));
}

void require_segments(int segments) {
  if (segments < 1) throw ModelError("segments", "must be >= 1, got " + std::to_string(segments));
}

}  // namespace

HalfContour semicircle_contour(double radius, int segments) {
  require_positive("radius", radius);
  require_segments(segments);
  HalfContour c;
  for (int i = 0; i <= segments; ++i) {
    const double angle = 0.5 * std::numbers::pi * i / segments;
    c.push_back({radius * std::cos(angle), -radius * std::sin(angle)});
  }
  c.front().z = 0.0;
  c.back().y = 0.0;
  return c;
}

HalfContour rectangle_contour(double beam, double draft) {
  require_positive("beam", beam);
  require_positive("draft", draft);
  return {{0.5 * beam, 0.0}, {0.5 * beam, -draft}, {0.0, -draft}};
}

HalfContour triangle_contour(double beam, double draft) {
  require_positive("beam", beam);
  require_positive("draft", draft);
  return {{0.5 * beam, 0.0}, {0.0, -draft}};
}

HalfContour submerged_circle_contour(double radius, double centre_depth, int segments) {
  require_positive("radius", radius);
  require_segments(segments);
  if (!(centre_depth > radius))
    throw ModelError("centre depth", "must exceed the radius for a submerged circle");
  HalfContour c;
  for (int i = 0; i <= segments; ++i) {
    const double angle = std::numbers::pi * i / segments;  // from the top (0) to the bottom (pi)
    c.push_back({radius * std::sin(angle), -centre_depth + radius * std::cos(angle)});
  }
  c.front().y = 0.0;
  c.back().y = 0.0;
  return c;
}

}  // namespace seasweep::engine
