#pragma once
// Wave-induced sectional loads V2..V6 of Salvesen, Tuck & Faltinsen (1970), eqs. 64-74, in the
// program frame, for the part of the hull forward of each cut (docs/theory/sea-loads.md,
// docs/conventions.md). Computed once per wavelength, after the motions are solved.
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "engine/hull/hull.hpp"
#include "engine/hull/mass.hpp"
#include "engine/section/section_table.hpp"
#include "engine/ship_model.hpp"
#include "engine/strip/strip_model.hpp"
#include "engine/strip/wavelength_state.hpp"

namespace seasweep::engine {

// V2 horizontal shear, V3 vertical shear (N), V4 torsion, V5 vertical bending, V6 horizontal
// bending (N m), complex amplitudes per unit wave amplitude, e^{i omega_e t}.
using LoadVector = Eigen::Matrix<std::complex<double>, kLoadComponents, 1>;
enum LoadComponent : int {
  kHorizontalShear = 0,
  kVerticalShear = 1,
  kTorsion = 2,
  kVerticalBending = 3,
  kHorizontalBending = 4
};

// Above this |omega_0 / omega_e| the diffraction speed terms multiply the sectional diffraction force
// by more than 2 (docs/theory/sea-loads.md §9): the loads get a warning (following and quartering seas at
// speed).
inline constexpr double kDiffractionSpeedFactorWarning = 2.0;

// |omega_0 / omega_e| = |1 - W k_x / omega_e|: the factor the STF speed terms give the wave-phase part of
// the sectional diffraction force (docs/theory/sea-loads.md §9).
double diffraction_speed_factor(const IncidentWave& wave);

struct LoadOptions {
  // Height (m above the waterline) of the longitudinal axis the torsion V4 is taken about:
  // V4(z_r) = V4(0) + z_r V2 (docs/theory/sea-loads.md §4). 0: the waterline, the axis of the roll equation.
  double torsion_axis_z = 0.0;
};

struct SectionalLoads {
  std::vector<double> cut_x;     // m, program frame (x aft of the origin), fore to aft
  std::vector<LoadVector> cuts;  // the loads on the part forward of each cut
  // The whole ship taken as the forward part of a cut at its aft end, with the transom end term
  // exactly when the equations of motion have it: minus the residuals of the equations of motion
  // (zero for mass data consistent with the mass matrix), except that V5, as STF70 eq. 68 defines it,
  // also lacks the moments about the waterline of the longitudinal forces the equations carry
  // (docs/theory/sea-loads.md §6-7).
  LoadVector aft_end = LoadVector::Zero();
};

// The sectional mass data the loads need (Data Card Sets 10-14, IT = 0). Throws ModelError when
// the ship's mass is given for the whole ship only (Set 9), since the loads need its distribution.
const std::vector<SectionMass>& require_sectional_mass(const ShipModel& ship);

// STF eqs. 64-74: V_j = I_j - R_j - E_j - D_j at every cut of hull.cuts_from_fp(), with the
// cut-end term (W_x / i omega) Q at the cut, the transom end term where model.transom_strip is set,
// the speed terms, the sectional viscous roll damping in V4 and the restoring terms that sum to
// model.restoring. `masses` are point masses in their station planes (their sum must be the mass
// matrix of `model` for closure). A wavelength that was not computed gives NaN. Throws ModelError.
SectionalLoads sectional_loads(const StripModel& model, const Hull& hull, const SectionTable& table,
                               const std::vector<SectionMass>& masses, const WavelengthState& state,
                               const LoadOptions& options = {});

// max over the components of |aft_end_v| / max over the cuts of |V_v|: the closure residual (V5 with
// the whole-ship longitudinal-force moments removed from aft_end first, docs/theory/sea-loads.md §7).
double closure_residual(const SectionalLoads& loads);

}  // namespace seasweep::engine
