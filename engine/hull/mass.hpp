#pragma once
// Mass data (whole-ship or sectional) and the mass properties derived from it.
#include <optional>
#include <variant>
#include <vector>

#include "engine/model_options.hpp"

namespace seasweep::engine {

// Data Card Set 9: the ship as a whole. Radii of gyration are about the ship's own CG
// (docs/conventions.md), or about the origin with ModelOptions::radii_of_gyration_axis.
struct WholeShipMass {
  double mass = 0.0;                  // kg
  double roll_radius = 0.0;           // m, kxx about the CG
  double pitch_radius = 0.0;          // m, kyy
  double yaw_radius = 0.0;            // m, kzz
  double product_xz = 0.0;            // kg m^2, I46 = integral of x z dm
  double zg = 0.0;                    // m, CG height above the waterline (negative below)
  std::optional<double> lcg_from_fp;  // m; SMP's Set 9 has none: then LCG = LCB (equilibrium)
  friend bool operator==(const WholeShipMass&, const WholeShipMass&) = default;
};

// Data Card Sets 10-14: one mass point per station, concentrated in the station's plane.
struct SectionMass {
  double mass = 0.0;         // kg
  double x_from_fp = 0.0;    // m, position of the section's CG
  double yaw_radius = 0.0;   // m, about the vertical axis through the section's CG
  double z = 0.0;            // m, CG height above the waterline
  double roll_radius = 0.0;  // m, about the longitudinal axis through the section's CG
  friend bool operator==(const SectionMass&, const SectionMass&) = default;
};

using MassModel = std::variant<WholeShipMass, std::vector<SectionMass>>;

// Whole-ship mass properties. Inertias are about axes through the origin (in the waterplane,
// vertically above or below the CG), as the equations of motion use them.
struct MassProperties {
  double mass = 0.0;         // kg
  double lcg_from_fp = 0.0;  // m
  double zg = 0.0;           // m, above the waterline
  double roll_radius = 0.0;  // m, about the CG
  double pitch_radius = 0.0;
  double yaw_radius = 0.0;
  double i44 = 0.0;  // kg m^2 about the origin: M (kxx^2 + zg^2)
  double i55 = 0.0;  // M (kyy^2 + zg^2)
  double i66 = 0.0;  // M kzz^2
  double i46 = 0.0;  // integral of x z dm, x from the origin
};

// `lcb_from_fp` supplies the LCG when the data do not (SMP's Data Card Set 9).
// Sectional data: a section's mass lies in its station plane, so its own pitch inertia is
// m (r_roll^2 - r_yaw^2) (the z-spread) and its yaw inertia m r_yaw^2 (the y-spread); see
// docs/theory/hull.md. `axis` says which axis the whole-ship radii are about
// (docs/theory/model-switches.md); about the origin, a radius below |zG| is a ModelError, since the
// radius about the CG would be imaginary. Throws ModelError for non-positive total mass or r_yaw > r_roll.
MassProperties mass_properties(const MassModel& mass, double lcb_from_fp,
                               RadiiOfGyrationAxis axis = RadiiOfGyrationAxis::centre_of_gravity);

}  // namespace seasweep::engine
