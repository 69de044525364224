#pragma once
// Hydrostatics of the strip model and the restoring coefficients of the equations of motion.
#include <string>
#include <vector>

#include "engine/hull/hull.hpp"
#include "engine/hull/mass.hpp"
#include "engine/model_options.hpp"

namespace seasweep::engine {

// Positions along the ship are in the program frame (x aft) measured from the origin, which
// lies in the waterplane vertically below (or above) the CG. Heights are above the waterline.
struct Hydrostatics {
  double origin_from_fp = 0.0;        // m: x of the origin aft of the FP (= LCG)
  double volume = 0.0;                // m^3
  double displacement_mass = 0.0;     // kg, rho * volume
  double lcb = 0.0;                   // m
  double zb = 0.0;                    // m, centre of buoyancy above the waterline (negative)
  double keel_z = 0.0;                // m, the deepest offset point
  double draft = 0.0;                 // m, -keel_z
  double kb = 0.0;                    // m, zb - keel_z
  double waterplane_area = 0.0;       // m^2
  double lcf = 0.0;                   // m
  double bm_t = 0.0, bm_l = 0.0;      // m
  double gm_t = 0.0, gm_l = 0.0;      // m
  double c33 = 0.0;                   // N/m
  double c35 = 0.0;                   // N (= C53)
  double c44 = 0.0, c55 = 0.0;        // N m
  double mass = 0.0;                  // kg
  double lcg = 0.0;                   // m (0: the origin is at the LCG)
  double zg = 0.0;                    // m
  std::vector<std::string> warnings;  // mass/displacement, LCG/LCB and beam mismatches, negative GM_T
};

// Warn when the mass differs from the displacement by more than this fraction (issue #2).
inline constexpr double kMassMismatchWarning = 0.01;
// Warn when LCG and LCB differ by more than this fraction of Lpp (issue #2).
inline constexpr double kLcgMismatchWarning = 0.005;
// BEAM (the midship beam) against the largest breadth of the offsets (issue #13). Sampling alone
// explains a few per cent: with N stations the one nearest the widest point of a parabolic waterline
// is (N - 1)^-2 narrower, 1 % at 11 stations, 4 % at 6. Beyond kBeamMismatchWarning it is a warning;
// beyond kBeamContradiction it is an error (a wrong column, unit or decimal point), because BEAM
// normalises the loads and enters the viscous roll damping.
inline constexpr double kBeamMismatchWarning = 0.05;
inline constexpr double kBeamContradiction = 0.25;
// |GM_T| beyond this multiple of the beam is refused: a box of beam B and draft T has
// GM_T < KM = T/2 + B^2/(12 T), which reaches 10 B only at B/T = 120, flatter than any hull strip
// theory applies to; a larger |GM| is a misplaced CG (ZG) or a unit error. A negative GM_T (the ship
// capsizes statically) is a warning.
inline constexpr double kMaxMetacentricHeightToBeam = 10.0;

// Integrals over the strips (uniform cylinders, hull.hpp), the same ones the strip theory uses:
//   volume = int A dx; LCB, zB its first moments; A_wp = int 2b dx; BM_T = int (2b)^3/12 dx / V;
//   BM_L = (int x^2 2b dx - A_wp LCF^2) / V; GM = zB + BM - zG;
//   C33 = rho g A_wp, C35 = -rho g int x 2b dx (docs/theory/strip-theory.md §5),
//   C55 = rho g int x^2 2b dx, plus rho g V zB - M g zG with model.pitch_restoring_volume_term
//         (STF70 eq. 17 has no such term; docs/theory/model-switches.md, docs/theory/hull.md),
//   C44 = rho g (int (2b)^3/12 dx + V zB) - M g zG, which is rho g V GM_T when M = rho V.
// `model` also selects the axis of the whole-ship radii of gyration (mass_properties). Throws
// ModelError for a BEAM that contradicts the offsets or a GM_T beyond the bound above.
Hydrostatics compute_hydrostatics(const Hull& hull, const MassModel& mass, const ModelOptions& model = {});

// The volume, LCB (from the FP) and zB of the strip model alone, needed before the mass
// properties (the LCG defaults to the LCB).
struct Buoyancy {
  double volume = 0.0;
  double lcb_from_fp = 0.0;
  double zb = 0.0;
};
Buoyancy compute_buoyancy(const Hull& hull);

}  // namespace seasweep::engine
