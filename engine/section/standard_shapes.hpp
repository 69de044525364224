#pragma once
// Half-contours of the standard 2-D test sections (manual order: waterline point to keel).
#include "engine/hull/geometry.hpp"

namespace seasweep::engine {

// Semicircle of radius R: `segments` chords with vertices on the circle at equal angles, so that every
// panel normal passes through O (the roll moment vanishes exactly).
HalfContour semicircle_contour(double radius, int segments = 32);

// Rectangle of beam B and draft T: (B/2, 0), (B/2, -T), (0, -T).
HalfContour rectangle_contour(double beam, double draft);

// Symmetric triangle (V section) of waterline beam B and draft T: (B/2, 0), (0, -T).
HalfContour triangle_contour(double beam, double draft);

// Fully submerged circle of radius R with its centre at depth h > R: vertices at equal angles from
// the top centreline point clockwise round to the bottom one.
HalfContour submerged_circle_contour(double radius, double centre_depth, int segments = 32);

}  // namespace seasweep::engine
