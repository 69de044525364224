#include "engine/hull/hydrostatics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/errors.hpp"
#include "engine/hull/section_shape.hpp"

namespace seasweep::engine {

Buoyancy compute_buoyancy(const Hull& hull) {
  Buoyancy b;
  double mx = 0.0, mz = 0.0;
  for (const Strip& s : hull.strips()) {
    const Station& st = hull.stations()[s.station];
    const SectionProperties p = section_properties(st.offsets, st.kind);
    const double dv = p.area * s.length();
    b.volume += dv;
    mx += p.area * s.first_moment(0.0);
    mz += dv * p.centroid_z;
  }
  if (!(b.volume > 0.0)) throw ModelError("offsets", "the hull has no displaced volume");
  b.lcb_from_fp = mx / b.volume;
  b.zb = mz / b.volume;
  return b;
}

Hydrostatics compute_hydrostatics(const Hull& hull, const MassModel& mass, const ModelOptions& model) {
  const Buoyancy buoyancy = compute_buoyancy(hull);
  const MassProperties m = mass_properties(mass, buoyancy.lcb_from_fp, model.radii_of_gyration_axis);
  const double rho = hull.water_density(), g = hull.gravity();

  Hydrostatics h;
  h.origin_from_fp = m.lcg_from_fp;
  h.volume = buoyancy.volume;
  h.displacement_mass = rho * h.volume;
  h.lcb = buoyancy.lcb_from_fp - h.origin_from_fp;
  h.zb = buoyancy.zb;

  double awp = 0.0, awp_x = 0.0, awp_x2 = 0.0, i_t = 0.0;
  h.keel_z = 0.0;
  double largest_half_breadth = 0.0;
  for (const Station& st : hull.stations()) {
    for (const Point2& p : st.offsets) largest_half_breadth = std::max(largest_half_breadth, p.y);
  }
  for (const Strip& s : hull.strips()) {
    const Station& st = hull.stations()[s.station];
    const SectionProperties p = section_properties(st.offsets, st.kind);
    const double l = s.length(), beam = 2.0 * p.half_beam;
    awp += beam * l;
    awp_x += beam * s.first_moment(h.origin_from_fp);
    awp_x2 += beam * s.second_moment(h.origin_from_fp);
    i_t += beam * beam * beam / 12.0 * l;
    h.keel_z = std::min(h.keel_z, p.lowest_z);
  }
  h.draft = -h.keel_z;
  h.kb = h.zb - h.keel_z;
  h.waterplane_area = awp;
  h.lcf = awp > 0.0 ? awp_x / awp : 0.0;
  h.bm_t = i_t / h.volume;
  h.bm_l = (awp_x2 - awp * h.lcf * h.lcf) / h.volume;
  h.mass = m.mass;
  h.lcg = 0.0;
  h.zg = m.zg;
  h.gm_t = h.zb + h.bm_t - h.zg;
  h.gm_l = h.zb + h.bm_l - h.zg;
  h.c33 = rho * g * awp;
  h.c35 = -rho * g * awp_x;
  // The weight acts through the CG with the ship's own mass, so that these equal the sums of the
  // sectional restoring moments of the loads when the mass differs from the displacement.
  h.c55 = rho * g * awp_x2;
  if (model.pitch_restoring_volume_term) h.c55 += rho * g * h.volume * h.zb - h.mass * g * h.zg;
  h.c44 = rho * g * (i_t + h.volume * h.zb) - h.mass * g * h.zg;

  const double breadth = 2.0 * largest_half_breadth, beam_error = hull.beam() / breadth - 1.0;
  if (std::abs(beam_error) > kBeamContradiction) {
    std::ostringstream w;
    w << "BEAM " << hull.beam() << " m contradicts the offsets, whose largest breadth is " << breadth
      << " m (" << 100.0 * beam_error << " %, more than " << 100.0 * kBeamContradiction << " %)";
    throw ModelError("beam", w.str());
  }
  if (std::abs(beam_error) > kBeamMismatchWarning) {
    std::ostringstream w;
    w << "BEAM " << hull.beam() << " m differs from the largest breadth of the offsets " << breadth
      << " m by " << 100.0 * beam_error << " % (more than " << 100.0 * kBeamMismatchWarning << " %)";
    h.warnings.push_back(w.str());
  }
  if (!(std::abs(h.gm_t) <= kMaxMetacentricHeightToBeam * hull.beam())) {
    std::ostringstream w;
    w << "the transverse metacentric height GM " << h.gm_t << " m (zG " << h.zg << " m) is beyond "
      << kMaxMetacentricHeightToBeam << " beams (" << kMaxMetacentricHeightToBeam * hull.beam()
      << " m); check the CG height and its sign (above the waterline is positive) and the units";
    throw ModelError("mass (metacentric height)", w.str());
  }
  if (h.gm_t < 0.0) {
    std::ostringstream w;
    w << "the transverse metacentric height GM " << h.gm_t
      << " m is negative: the ship is statically unstable in roll";
    h.warnings.push_back(w.str());
  }
  if (std::abs(h.mass - h.displacement_mass) > kMassMismatchWarning * h.displacement_mass) {
    std::ostringstream w;
    w << "mass " << h.mass << " kg differs from the displacement " << h.displacement_mass << " kg by "
      << 100.0 * (h.mass / h.displacement_mass - 1.0) << " % (more than " << 100.0 * kMassMismatchWarning
      << " %)";
    h.warnings.push_back(w.str());
  }
  if (std::abs(h.lcb) > kLcgMismatchWarning * hull.lpp()) {
    std::ostringstream w;
    w << "LCG differs from LCB by " << h.lcb << " m (" << 100.0 * h.lcb / hull.lpp() << " % Lpp, more than "
      << 100.0 * kLcgMismatchWarning << " %): the ship is not in longitudinal equilibrium";
    h.warnings.push_back(w.str());
  }
  return h;
}

}  // namespace seasweep::engine
