#include "engine/hull/mass.hpp"

#include <cmath>
#include <string>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

MassProperties from_whole_ship(const WholeShipMass& w, double lcb_from_fp, RadiiOfGyrationAxis axis) {
  if (!(w.mass > 0.0) || !std::isfinite(w.mass))
    throw ModelError("mass", "total mass must be positive, found " + std::to_string(w.mass));
  for (double r : {w.roll_radius, w.pitch_radius, w.yaw_radius}) {
    if (!(r >= 0.0) || !std::isfinite(r))
      throw ModelError("radius of gyration", "must be a non-negative number, found " + std::to_string(r));
  }
  MassProperties p;
  p.mass = w.mass;
  p.lcg_from_fp = w.lcg_from_fp.value_or(lcb_from_fp);
  p.zg = w.zg;
  p.yaw_radius = w.yaw_radius;
  p.i66 = w.mass * w.yaw_radius * w.yaw_radius;
  if (axis == RadiiOfGyrationAxis::origin) {
    // The radii are about the axes through the origin; about the CG they are sqrt(k^2 - zG^2).
    for (double r : {w.roll_radius, w.pitch_radius}) {
      if (r < std::abs(w.zg)) {
        throw ModelError(
            "radius of gyration",
            "about the origin (model radii_of_gyration_axis = \"origin\") it must be at least |ZG| = " +
                std::to_string(std::abs(w.zg)) + ", found " + std::to_string(r));
      }
    }
    p.i44 = w.mass * w.roll_radius * w.roll_radius;
    p.i55 = w.mass * w.pitch_radius * w.pitch_radius;
    p.roll_radius = std::sqrt(w.roll_radius * w.roll_radius - w.zg * w.zg);
    p.pitch_radius = std::sqrt(w.pitch_radius * w.pitch_radius - w.zg * w.zg);
    return p;
  }
  p.roll_radius = w.roll_radius;
  p.pitch_radius = w.pitch_radius;
  // Parallel-axis shift from the CG to the origin in the waterplane (docs/conventions.md).
  p.i44 = w.mass * (w.roll_radius * w.roll_radius + w.zg * w.zg);
  p.i55 = w.mass * (w.pitch_radius * w.pitch_radius + w.zg * w.zg);
  p.i46 = w.product_xz;
  return p;
}

MassProperties from_sections(const std::vector<SectionMass>& sections) {
  MassProperties p;
  double mx = 0.0, mz = 0.0;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const SectionMass& s = sections[i];
    const std::string which = "mass point " + std::to_string(i + 1);
    if (!(s.mass >= 0.0) || !std::isfinite(s.mass))
      throw ModelError("sectional mass", which + " must be non-negative, found " + std::to_string(s.mass));
    if (!(s.roll_radius >= 0.0) || !(s.yaw_radius >= 0.0))
      throw ModelError("sectional radius of gyration", which + " must be non-negative");
    if (s.yaw_radius > s.roll_radius) {
      throw ModelError("sectional radius of gyration",
                       which + ": the yaw radius " + std::to_string(s.yaw_radius) +
                           " exceeds the roll radius " + std::to_string(s.roll_radius) +
                           "; for mass in the station plane r_roll^2 = <y^2> + <z^2> >= r_yaw^2 = <y^2>");
    }
    p.mass += s.mass;
    mx += s.mass * s.x_from_fp;
    mz += s.mass * s.z;
  }
  if (!(p.mass > 0.0))
    throw ModelError("sectional mass", "the total of the sectional masses must be positive");
  p.lcg_from_fp = mx / p.mass;
  p.zg = mz / p.mass;
  for (const SectionMass& s : sections) {
    const double x = s.x_from_fp - p.lcg_from_fp;
    const double r_roll2 = s.roll_radius * s.roll_radius, r_yaw2 = s.yaw_radius * s.yaw_radius;
    p.i44 += s.mass * (r_roll2 + s.z * s.z);
    p.i55 += s.mass * (x * x + s.z * s.z + (r_roll2 - r_yaw2));
    p.i66 += s.mass * (x * x + r_yaw2);
    p.i46 += s.mass * x * s.z;
  }
  p.roll_radius = std::sqrt(std::max(0.0, p.i44 / p.mass - p.zg * p.zg));
  p.pitch_radius = std::sqrt(std::max(0.0, p.i55 / p.mass - p.zg * p.zg));
  p.yaw_radius = std::sqrt(p.i66 / p.mass);
  return p;
}

}  // namespace

MassProperties mass_properties(const MassModel& mass, double lcb_from_fp, RadiiOfGyrationAxis axis) {
  if (const auto* w = std::get_if<WholeShipMass>(&mass)) return from_whole_ship(*w, lcb_from_fp, axis);
  return from_sections(std::get<std::vector<SectionMass>>(mass));
}

}  // namespace seasweep::engine
