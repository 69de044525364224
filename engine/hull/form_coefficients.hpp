#pragma once
// The hull form coefficients of the strip model (docs/theory/hull.md §5).
#include "engine/hull/hull.hpp"

namespace seasweep::engine {

// With L = Lpp, B the largest waterline breadth of the stations, T the draft (keel below the
// waterline), V the displaced volume, A_M the largest station section area and A_WP the
// waterplane area, all from the same strip integrals as compute_hydrostatics:
//   CB = V / (L B T), CM = A_M / (B T), CP = V / (A_M L) = CB / CM, CWP = A_WP / (L B).
struct FormCoefficients {
  double block = 0.0;         // CB
  double prismatic = 0.0;     // CP
  double midship = 0.0;       // CM (of the largest section)
  double waterplane = 0.0;    // CWP
  double beam = 0.0;          // m, B used above
  double draft = 0.0;         // m, T used above
  double section_area = 0.0;  // m^2, A_M used above
};

// Throws ModelError when the hull has no displaced volume or no waterline breadth.
FormCoefficients compute_form_coefficients(const Hull& hull);

}  // namespace seasweep::engine
