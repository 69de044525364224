#pragma once
// The modelling choices where SeaSweep could depart from SMP, each a named switch (the table of
// docs/theory/model-switches.md). The defaults follow the SMP manual where it prescribes, and
// STF70 where the manual is silent. A card deck has no cards for them, so decks get the defaults;
// the hull TOML and the sweep config set them in a [model] table (docs/hull-format.md,
// docs/sweep-config.md).
#include "engine/hull/hull.hpp"

namespace seasweep::engine {

// The speed terms of the sectional diffraction force in the loads (docs/theory/sea-loads.md §9).
enum class DiffractionSpeedTerms {
  // STF70 eqs. 73-75: the density D + W d/dxi [D/(i omega_e)], the pressure of the strip diffraction
  // potential; the cut-end and distributed terms carry (U / i omega_e) D. The default.
  stf,
  // D alone along the hull (no diffraction part in the cut-end and distributed speed terms; the
  // transom term stays). Loads only: the equations of motion keep STF's F5 and F6, so the aft end
  // then also holds their diffraction speed terms -W int D_3 / (i omega_e) and +W int D_2 / (i omega_e).
  none
};

// The axis the whole-ship radii of gyration (Data Card Set 9, E144, E155) are taken about.
enum class RadiiOfGyrationAxis {
  centre_of_gravity,  // I44 = M (kxx^2 + zG^2), I55 = M (kyy^2 + zG^2) about the origin
  origin,             // I44 = M kxx^2, I55 = M kyy^2: the radii are about the axes through the origin
};

// The surge equation (docs/theory/surge.md).
enum class SurgeModel {
  // The manual's eq. 8: A13, B13, A15, B15 and the diffraction surge force from the strip pressures
  // of heave, pitch and diffraction integrated with the longitudinal normal n1; A11 Soding's, B11 = 0.
  // The default.
  strip_pressure,
  // Soding's A11, B11 = 0, no hydrodynamic coupling and the Froude-Krylov force alone.
  soding_uncoupled,
};

// The wave the relative motion of a point is taken against (docs/theory/point-motion.md §3, §5).
enum class RelativeMotionWave {
  // The incident wave at the point's (x, y). The default: it needs no 2-D solve, and it is what
  // the slamming and deck-wetness criteria of Ochi's method assume.
  incident,
  // Also the radiated and diffracted waves, at the hull's waterline beside the point.
  incident_radiated_diffracted,
};

struct ModelOptions {
  // The pitch moment of the Froude-Krylov surge pressure (the z n1 part of n5 = z n1 - x n3),
  // i k_x rho g int z e^{kz} cos(k_y y) dV. Default false: STF70 eq. 19 has F5 from the heave
  // force densities only (n5 ~ -x n3); the manual is silent. Kept, the long-wave pitch limit is
  // exactly 1 together with the surge-pitch inertia M15 = M zG (docs/theory/strip-theory.md).
  bool surge_pressure_pitch_moment = false;
  // The term rho g V (zB - zG) of C55 (rho g V zB - M g zG with the ship's own mass). Default
  // false: STF70 eq. 17, C55 = rho g I_WP; the manual lists C55 without a formula. Kept, C55 is
  // rho g V GM_L as C44 is rho g V GM_T (docs/theory/hull.md).
  bool pitch_restoring_volume_term = false;
  // Default centre_of_gravity: neither the manual (Set 9) nor STF70 says; the manual's sectional
  // radii (Sets 12, 14) are about the local CG, and Set 9 read the same way gives the sectional
  // path's inertia (docs/conventions.md). Sectional mass data ignore the switch.
  RadiiOfGyrationAxis radii_of_gyration_axis = RadiiOfGyrationAxis::centre_of_gravity;
  // Default midpoints: SMP's layout, the first and last strips end halfway to the extreme stations,
  // so lateral forces converge at first order; extreme_stations is second order (docs/theory/hull.md
  // "The ends"). Applied to the hull where it is read (Hull::with_strip_ends), so motions and loads share it.
  StripEnds strip_ends = StripEnds::midpoints;
  // Default stf (STF70 eqs. 73-75); none is the loads-only alternative of docs/theory/sea-loads.md §9.
  DiffractionSpeedTerms diffraction_speed_terms = DiffractionSpeedTerms::stf;
  // Default strip_pressure: the manual's surge equation (its eq. 8) carries A13, B13, A15, B15; the
  // manual gives no expressions, so they are the strip pressures integrated with n1 (docs/theory/surge.md).
  SurgeModel surge = SurgeModel::strip_pressure;
  // Default incident (docs/theory/point-motion.md §3); incident_radiated_diffracted adds the strip
  // potentials' waves at the waterline beside the point (docs/theory/point-motion.md §5).
  RelativeMotionWave relative_motion_wave = RelativeMotionWave::incident;
  friend bool operator==(const ModelOptions&, const ModelOptions&) = default;
};

}  // namespace seasweep::engine
