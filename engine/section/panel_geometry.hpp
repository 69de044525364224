#pragma once
// Straight source panels of the close-fit method: the refined hull contour and the interior lid
// (docs/theory/frank-close-fit.md §4 and §6).
#include <vector>

#include "engine/hull/geometry.hpp"

namespace seasweep::engine {

// One straight panel from `start` to `end`. `normal` is the unit normal on the side where the
// panel's boundary condition is imposed: out of the body into the fluid for hull panels,
// (0, -1) for lid panels (docs/theory/frank-close-fit.md §6.3).
struct Panel {
  Point2 start;
  Point2 end;
  Point2 mid;
  double length = 0.0;
  Point2 tangent;  // unit vector from start to end
  Point2 normal;
};

Panel make_panel(Point2 start, Point2 end, Point2 normal);

// Scalar particulars of a half-contour, used for the lid and for irregular-frequency estimates.
struct ContourParticulars {
  double waterline_half_beam = 0.0;  // y of the waterline point; 0 for a submerged section (m)
  double draft = 0.0;                // deepest point below the free surface (m)
  double top_depth = 0.0;            // shallowest point below the free surface (m); 0 if piercing
  double max_half_beam = 0.0;        // largest y of the contour (m)
};

// Validates a starboard half-contour in the manual's order (engine/hull/geometry.hpp) and
// returns its particulars. Throws ModelError naming the first violated rule.
ContourParticulars contour_particulars(const HalfContour& contour, SectionKind kind);

// How an offset segment is split into panels.
enum class PanelSpacing {
  uniform,  // equal panels
  cosine,   // end points at (1 - cos(pi k/n))/2: panels shrink towards the offset points
};

// The hull panels: every offset segment split into `panels_per_segment` panels, segments of
// zero length, on the centreplane or in the free surface dropped, normals pointing into the fluid.
std::vector<Panel> hull_panels(const HalfContour& contour, SectionKind kind, int panels_per_segment,
                               PanelSpacing spacing = PanelSpacing::uniform);

// Panels per offset segment for `total` panels per half section: every wetted segment gets
// max(1, total / segments), the remainder goes to the segments in proportion to their length
// (cumulative rounding, so equal segments alternate); dropped segments (as in hull_panels) get 0.
// The sum is the number of wetted segments when they outnumber `total`.
std::vector<int> panels_per_segment_for_total(const HalfContour& contour, SectionKind kind, int total);

// The hull panels with counts[i] panels on offset segment i (counts[i] = 0 only for dropped segments).
std::vector<Panel> hull_panels(const HalfContour& contour, SectionKind kind, const std::vector<int>& counts,
                               PanelSpacing spacing = PanelSpacing::uniform);

// Gap left between the lid's outer end and the hull, as a fraction of the lid's span.
inline constexpr double kLidGapFraction = 0.05;

// Lid panels on z = -depth from the centreplane towards the first crossing y_c of the contour below
// the waterline point, ending at (1 - kLidGapFraction) y_c; `count` equal panels with normal (0, -1).
// Requires a surface-piercing contour and 0 < depth < draft. Throws ModelError otherwise.
std::vector<Panel> lid_panels(const HalfContour& contour, double depth, int count);

}  // namespace seasweep::engine
