#pragma once
// Linear hydrodynamic pressure at the offset points of chosen sections (docs/theory/pressure.md): incident
// wave, radiation with the speed terms, diffraction and the hydrostatic part due to the motion.
#include <complex>
#include <cstddef>
#include <vector>

#include "engine/hull/hull.hpp"
#include "engine/section/close_fit.hpp"
#include "engine/section/section_table.hpp"
#include "engine/strip/strip_model.hpp"
#include "engine/strip/wavelength_state.hpp"

namespace seasweep::engine {

// uniform: SMP's uniform sectional pressure that integrates to the sectional diffraction force
// (manual Section I; docs/theory/pressure.md §2.3, option 1). strip: the 2-D diffraction problem of the
// section at the encounter frequency (option 2), which also gives the lateral diffraction pressures.
enum class DiffractionPressure { uniform, strip };

struct PressureOptions {
  DiffractionPressure diffraction = DiffractionPressure::uniform;
  CloseFitOptions close_fit;  // for strip: the options the section table was built with
};

// An offset point of a pressure section, program frame (m). The points of a section are its
// starboard offsets in the manual's order, then the port mirror images of those off the
// centreplane (y > 0), in the same order (docs/conventions.md).
struct PressurePoint {
  std::size_t strip = 0;   // index in hull.strips() (section number - 1)
  std::size_t offset = 0;  // index in the station's offsets
  bool port = false;
  double x = 0.0, y = 0.0, z = 0.0;
};

// The points of the 1-based sections (Data Card Set 29; no limit on their number). Throws
// ModelError for a section number outside 1..NST-2 or given twice.
std::vector<PressurePoint> pressure_points(const StripModel& model, const Hull& hull,
                                           const std::vector<int>& sections);

// The components of the pressure per unit wave amplitude at one point (Pa per m), e^{i omega_e t}.
struct PointPressure {
  std::complex<double> incident, diffraction, radiation, hydrostatic;
  std::complex<double> total() const { return incident + diffraction + radiation + hydrostatic; }
};

// docs/theory/pressure.md §2: p = p_I + p_D + sum_k p_k eta_k + p_S with p_S = -rho g (eta3 + y eta4 - x
// eta5) and p_k = -rho [(i w p_k + W p_k') phi0_J + W p_k d(phi0_J)/dx]. The potentials are those at the
// offset points (SectionState::offset_potentials); d/dx is the central difference between the neighbouring
// stations along the point of the same relative position (the n-th offset, pdstrip's streamline). A strip at
// a free end takes the whole jump to zero at its end (the value beyond it is minus its own, as the strip
// model's dG/dx); across the transom the section continues (no jump). For the heave potential d/dx also
// carries the change of the contour, so that the pressure integrated along the offset polygon is the central
// difference of the section integral, as in the sectional vertical force f^H_3 = i w G_3 + W dG_3/dx
// (docs/theory/pressure.md §5). A wavelength that was not computed gives NaN. The uniform diffraction
// pressure is f^D_3 / B with f^D_3 = D_3 + W d(D_3 / i w)/dx by the same differences (zero for a submerged
// section). Throws ModelError or NumericalError.
std::vector<PointPressure> hull_pressures(const StripModel& model, const Hull& hull,
                                          const SectionTable& table, const WavelengthState& state,
                                          const std::vector<PressurePoint>& points,
                                          const PressureOptions& options = {});

}  // namespace seasweep::engine
