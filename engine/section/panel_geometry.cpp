#include "engine/section/panel_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

// Offsets are given to about 1e-4 m; 1e-9 of the section size is exact zero for geometry tests.
constexpr double kRelativeGeometryTolerance = 1e-9;

double contour_scale(const HalfContour& contour) {
  double scale = 0.0;
  for (const Point2& p : contour) scale = std::max({scale, std::abs(p.y), std::abs(p.z)});
  return scale;
}

std::string point_text(std::size_t index, Point2 p) {
  return "point " + std::to_string(index + 1) + " (y=" + std::to_string(p.y) + ", z=" + std::to_string(p.z) +
         ")";
}

// Twice the signed area of the half-contour closed along the centreplane (through the origin for
// a surface-piercing section): negative for clockwise traversal in the (y, z) plane.
double closed_signed_area(const HalfContour& contour, SectionKind kind) {
  std::vector<Point2> polygon(contour);
  if (kind == SectionKind::surface_piercing) polygon.push_back({0.0, 0.0});
  double twice_area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    twice_area += a.y * b.z - b.y * a.z;
  }
  return twice_area;
}

double split_fraction(int k, int n, PanelSpacing spacing) {
  const double uniform = static_cast<double>(k) / n;
  return spacing == PanelSpacing::uniform ? uniform : 0.5 * (1.0 - std::cos(std::numbers::pi * uniform));
}

}  // namespace

Panel make_panel(Point2 start, Point2 end, Point2 normal) {
  Panel panel;
  panel.start = start;
  panel.end = end;
  panel.mid = {0.5 * (start.y + end.y), 0.5 * (start.z + end.z)};
  panel.length = std::hypot(end.y - start.y, end.z - start.z);
  panel.tangent = {(end.y - start.y) / panel.length, (end.z - start.z) / panel.length};
  panel.normal = normal;
  return panel;
}

ContourParticulars contour_particulars(const HalfContour& contour, SectionKind kind) {
  const std::string field = "section contour";
  if (contour.size() < 2)
    throw ModelError(field, "needs at least 2 points, got " + std::to_string(contour.size()));
  const double scale = contour_scale(contour);
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw ModelError(field, "all points are at the origin or not finite");
  const double tol = kRelativeGeometryTolerance * scale;
  ContourParticulars out;
  out.top_depth = scale;
  for (std::size_t i = 0; i < contour.size(); ++i) {
    const Point2& p = contour[i];
    if (!std::isfinite(p.y) || !std::isfinite(p.z))
      throw ModelError(field, point_text(i, p) + " is not finite");
    if (p.z > tol) throw ModelError(field, point_text(i, p) + " lies above the free surface z = 0");
    if (p.y < -tol)
      throw ModelError(field, point_text(i, p) + " has y < 0; give the starboard half (y >= 0)");
    out.draft = std::max(out.draft, -p.z);
    out.top_depth = std::min(out.top_depth, -p.z);
    out.max_half_beam = std::max(out.max_half_beam, p.y);
  }
  const Point2& first = contour.front();
  const Point2& last = contour.back();
  if (std::abs(last.y) > tol)
    throw ModelError(
        field, "the last " + point_text(contour.size() - 1, last) + " must lie on the centreplane y = 0");
  if (kind == SectionKind::surface_piercing) {
    if (std::abs(first.z) > tol)
      throw ModelError(field, "a surface-piercing section must start on the waterline z = 0; first " +
                                  point_text(0, first));
    if (first.y <= tol)
      throw ModelError(
          field, "a surface-piercing section must start at the waterline point (b, 0) with b > 0; first " +
                     point_text(0, first));
    out.waterline_half_beam = first.y;
    out.top_depth = 0.0;
  } else {
    if (std::abs(first.y) > tol)
      throw ModelError(
          field, "a submerged section must start on the centreplane y = 0; first " + point_text(0, first));
    if (out.top_depth <= tol) throw ModelError(field, "a submerged section must lie entirely below z = 0");
  }
  if (out.draft <= tol || out.max_half_beam <= tol)
    throw ModelError(field, "the section has no beam or no draft");
  return out;
}

namespace {

// Whether offset segment i is wetted hull (not of zero length, on the centreplane or in the free surface).
bool is_wetted_segment(Point2 a, Point2 b, double tol) {
  const double length = std::hypot(b.y - a.y, b.z - a.z);
  const bool on_centreplane = std::abs(a.y) <= tol && std::abs(b.y) <= tol;
  const bool in_free_surface = std::abs(a.z) <= tol && std::abs(b.z) <= tol;
  return length > tol && !on_centreplane && !in_free_surface;
}

}  // namespace

std::vector<Panel> hull_panels(const HalfContour& contour, SectionKind kind, int panels_per_segment,
                               PanelSpacing spacing) {
  if (panels_per_segment < 1)
    throw ModelError("panels_per_segment", "must be >= 1, got " + std::to_string(panels_per_segment));
  contour_particulars(contour, kind);
  return hull_panels(contour, kind, std::vector<int>(contour.size() - 1, panels_per_segment), spacing);
}

std::vector<int> panels_per_segment_for_total(const HalfContour& contour, SectionKind kind, int total) {
  if (total < 1) throw ModelError("hull panels", "must be >= 1, got " + std::to_string(total));
  contour_particulars(contour, kind);
  const double tol = kRelativeGeometryTolerance * contour_scale(contour);
  std::vector<double> length(contour.size() - 1, 0.0);
  double perimeter = 0.0;
  for (std::size_t i = 0; i + 1 < contour.size(); ++i) {
    const Point2 a = contour[i];
    const Point2 b = contour[i + 1];
    if (is_wetted_segment(a, b, tol)) length[i] = std::hypot(b.y - a.y, b.z - a.z);
    perimeter += length[i];
  }
  if (!(perimeter > 0.0)) throw ModelError("section contour", "has no wetted segment off the centreplane");
  int segments = 0;
  for (double l : length) segments += l > 0.0 ? 1 : 0;
  // Every wetted segment gets the same base count, and the rest of the total goes to the segments in
  // proportion to their length by cumulative rounding (equal segments alternate): a segment count
  // that divides the total gives equal panels per segment, as the rule before issue #17 did.
  const int base = std::max(1, total / segments);
  const int extra = std::max(0, total - base * segments);
  std::vector<int> counts(length.size(), 0);
  double cumulative = 0.0;
  long previous = 0;
  for (std::size_t i = 0; i < length.size(); ++i) {
    if (length[i] == 0.0) continue;
    cumulative += length[i];
    const long next = std::lround(extra * cumulative / perimeter);
    counts[i] = base + static_cast<int>(next - previous);
    previous = next;
  }
  return counts;
}

std::vector<Panel> hull_panels(const HalfContour& contour, SectionKind kind, const std::vector<int>& counts,
                               PanelSpacing spacing) {
  contour_particulars(contour, kind);
  if (counts.size() + 1 != contour.size())
    throw ModelError("panels_per_segment", "needs one count per offset segment");
  const double tol = kRelativeGeometryTolerance * contour_scale(contour);
  // Clockwise traversal (the manual's order) has the fluid on the left of the tangent rotated
  // by +90 degrees: n = (-t_z, t_y); counter-clockwise order flips it (docs/theory/frank-close-fit.md §4).
  const double orientation = closed_signed_area(contour, kind) < 0.0 ? 1.0 : -1.0;
  std::vector<Panel> panels;
  for (std::size_t i = 0; i + 1 < contour.size(); ++i) {
    const Point2 a = contour[i];
    const Point2 b = contour[i + 1];
    if (!is_wetted_segment(a, b, tol)) continue;
    const int n = counts[i];
    if (n < 1) throw ModelError("panels_per_segment", "must be >= 1, got " + std::to_string(n));
    const double length = std::hypot(b.y - a.y, b.z - a.z);
    const Point2 t{(b.y - a.y) / length, (b.z - a.z) / length};
    const Point2 normal{-orientation * t.z, orientation * t.y};
    for (int k = 0; k < n; ++k) {
      const double s0 = split_fraction(k, n, spacing);
      const double s1 = split_fraction(k + 1, n, spacing);
      panels.push_back(make_panel({a.y + s0 * (b.y - a.y), a.z + s0 * (b.z - a.z)},
                                  {a.y + s1 * (b.y - a.y), a.z + s1 * (b.z - a.z)}, normal));
    }
  }
  if (panels.empty()) throw ModelError("section contour", "has no wetted segment off the centreplane");
  return panels;
}

std::vector<Panel> lid_panels(const HalfContour& contour, double depth, int count) {
  const ContourParticulars particulars = contour_particulars(contour, SectionKind::surface_piercing);
  if (!(depth > 0.0 && depth < particulars.draft))
    throw ModelError("lid depth", "must lie in (0, draft), got " + std::to_string(depth));
  if (count < 1) throw ModelError("lid panels", "must be >= 1, got " + std::to_string(count));
  double crossing = -1.0;
  for (std::size_t i = 0; i + 1 < contour.size() && crossing < 0.0; ++i) {
    const Point2 a = contour[i];
    const Point2 b = contour[i + 1];
    if ((a.z + depth) * (b.z + depth) <= 0.0 && a.z != b.z) {
      const double s = (-depth - a.z) / (b.z - a.z);
      crossing = a.y + s * (b.y - a.y);
    }
  }
  if (!(crossing > 0.0))
    throw ModelError("lid depth", "the line z = -depth does not cross the contour off the centreplane");
  // The lid stops short of the hull by kLidGapFraction of its span: a lid end on the hull puts a
  // log-singular velocity next to the hull collocation points and costs up to 1 % in a22, b22
  // (docs/validation-section.md); the gap leaves the suppression of the interior mode intact.
  const double span = crossing * (1.0 - kLidGapFraction);
  std::vector<Panel> panels;
  panels.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double y0 = span * k / count;
    const double y1 = span * (k + 1) / count;
    panels.push_back(make_panel({y0, -depth}, {y1, -depth}, {0.0, -1.0}));
  }
  return panels;
}

}  // namespace seasweep::engine
