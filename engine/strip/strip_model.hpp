#pragma once
// Everything about one hull that the condition solves share and that does not depend on the
// frequency: strips in the program frame, mass and restoring matrices, surge added mass, the transom.
#include <optional>
#include <string>
#include <vector>

#include "engine/hull/hydrostatics.hpp"
#include "engine/ship_model.hpp"
#include "engine/strip/radiation_coefficients.hpp"
#include "engine/strip/strip_integrals.hpp"
#include "engine/strip/surge_coefficients.hpp"

namespace seasweep::engine {

struct StripModel {
  std::string name;
  ModelOptions options;  // the ship's model switches (docs/theory/model-switches.md)
  double lpp = 0.0, beam = 0.0, density = 0.0, gravity = 0.0;
  Hydrostatics hydrostatics;
  MassProperties mass;
  std::vector<StripSpan> spans;             // program frame (x aft of the origin), one per interior station
  Matrix6d mass_matrix = Matrix6d::Zero();  // docs/theory/strip-theory.md §6, about the origin
  Matrix6d restoring = Matrix6d::Zero();    // docs/theory/strip-theory.md §5; V (zB - zG) in C55 per options
  double surge_added_mass = 0.0;            // docs/theory/strip-theory.md §7, Soding's formula
  SurgeSurface surge_surface;  // the n1 quadrature of the coupled surge (options.surge = strip_pressure)
  // IEND = 1: the strip of section IXAST carries the transom end terms at its aft end x_A.
  std::optional<std::size_t> transom_strip;
  double transom_x = 0.0;
};

// Soding's empirical surge added mass A11 = M / (pi sqrt(rho L^3 / M) - 14) (pdstrip
// documentation eq. 54, docs/theory/strip-theory.md §7). Throws ModelError where the denominator is not
// positive (a ship far fuller than the formula was fitted to).
double soding_surge_added_mass(double mass, double density, double lpp);

// Throws ModelError for an invalid transom section or mass data.
StripModel make_strip_model(const ShipModel& ship);

}  // namespace seasweep::engine
