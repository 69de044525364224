#include "engine/strip/strip_model.hpp"

#include <cmath>
#include <numbers>

#include "engine/errors.hpp"

namespace seasweep::engine {

double soding_surge_added_mass(double mass, double density, double lpp) {
  const double denominator = std::numbers::pi * std::sqrt(density * lpp * lpp * lpp / mass) - 14.0;
  if (!(denominator > 0.0)) {
    throw ModelError("surge added mass",
                     "Soding's formula M / (pi sqrt(rho L^3/M) - 14) needs rho L^3 / M > 19.9; found " +
                         std::to_string(density * lpp * lpp * lpp / mass));
  }
  return mass / denominator;
}

StripModel make_strip_model(const ShipModel& ship) {
  const Hull& hull = ship.hull;
  StripModel m;
  m.name = hull.name();
  m.options = ship.model;
  m.lpp = hull.lpp();
  m.beam = hull.beam();
  m.density = hull.water_density();
  m.gravity = hull.gravity();
  m.hydrostatics = compute_hydrostatics(hull, ship.mass, ship.model);
  m.mass = mass_properties(ship.mass, compute_buoyancy(hull).lcb_from_fp, ship.model.radii_of_gyration_axis);
  const double origin = m.hydrostatics.origin_from_fp;
  for (const Strip& s : hull.strips()) m.spans.push_back({s.begin_from_fp - origin, s.end_from_fp - origin});

  const MassProperties& p = m.mass;
  Matrix6d& mm = m.mass_matrix;
  mm(0, 0) = mm(1, 1) = mm(2, 2) = p.mass;
  mm(0, 4) = mm(4, 0) = p.mass * p.zg;
  mm(1, 3) = mm(3, 1) = -p.mass * p.zg;
  mm(3, 3) = p.i44;
  mm(4, 4) = p.i55;
  mm(5, 5) = p.i66;
  mm(3, 5) = mm(5, 3) = -p.i46;

  const Hydrostatics& h = m.hydrostatics;
  m.restoring(2, 2) = h.c33;
  m.restoring(2, 4) = m.restoring(4, 2) = h.c35;
  m.restoring(3, 3) = h.c44;
  m.restoring(4, 4) = h.c55;

  m.surge_added_mass = soding_surge_added_mass(p.mass, m.density, m.lpp);

  if (ship.options.end_terms) {
    const int ixast = ship.options.transom_section;
    // SMP manual III-C, Data Card Set 15: IXAST = NST-2; another section would add the transom terms
    // while the strips aft of it are still integrated, counting the stern twice.
    if (ixast < 1 || static_cast<std::size_t>(ixast) != m.spans.size()) {
      throw ModelError("transom_section", "IXAST = " + std::to_string(ixast) + " must be the last section, " +
                                              std::to_string(m.spans.size()) +
                                              ", when the end terms are on (IEND = 1)");
    }
    m.transom_strip = static_cast<std::size_t>(ixast - 1);
    m.transom_x = m.spans[*m.transom_strip].x_end;
  }
  if (ship.model.surge == SurgeModel::strip_pressure)
    m.surge_surface = surge_surface(hull, origin, m.transom_strip.has_value());
  return m;
}

}  // namespace seasweep::engine
