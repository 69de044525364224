#pragma once
// The manual's coupled surge (its eq. 8: A13, B13, A15, B15; docs/theory/surge.md): the strip-theory
// pressures of heave, pitch and diffraction integrated over the hull with the longitudinal normal n1.
#include <complex>
#include <cstddef>
#include <vector>

#include "engine/hull/hull.hpp"
#include "engine/section/section_table.hpp"
#include "engine/strip/exciting_forces.hpp"

namespace seasweep::engine {

// A surface value as a combination of 2-D values at the stations' offset points: value(strip, offset)
// times `value` gives the value at the point, times `slope` its x-derivative along the hull line of
// constant normalised arc length (docs/theory/surge.md §3).
struct OffsetWeight {
  std::size_t strip = 0;   // index in hull.strips()
  std::size_t offset = 0;  // index in the station's offsets
  double value = 0.0;
  double slope = 0.0;  // 1/m
};

// One quadrature point of the starboard half of the wetted hull (the port half is its mirror).
struct SurgeSurfacePoint {
  double x = 0.0, y = 0.0, z = 0.0;  // program frame (m)
  double n1_area = 0.0;              // n1 dS (m^2), n the normal out of the hull into the fluid
  std::vector<OffsetWeight> weights;
};

// The starboard wetted hull as bilinear patches between neighbouring stations, matched at equal
// normalised arc length, with 2 x 2 Gauss points each (docs/theory/surge.md §3). An extreme station is the
// neighbouring contour flattened onto the centreplane; with `transom` (IEND = 1) the surface ends at
// the last interior station, since the strip model's last strip is a cylinder to the transom and the
// 2-D potentials give no pressure on the transom face.
// The quadrature summed per offset once per hull (docs/theory/surge.md §3): the pressures are linear in
// the offsets' heave potentials, so T13 and T15 need each offset's sums of w = -2 n1 dS times its
// weights (and times x), and the diffraction force, whose wave phase depends on x, the same sums per
// distinct x of the points.
struct SurgeOffsetSums {
  std::size_t strip = 0, offset = 0;
  double value = 0.0, slope = 0.0;      // sum of w value, w slope (m^2, m)
  double x_value = 0.0, x_slope = 0.0;  // sum of w x value, w x slope (m^3, m^2)
};
struct SurgePhaseSums {
  std::size_t strip = 0, offset = 0;
  double value = 0.0, slope = 0.0;
};
struct SurgePhaseGroup {
  double x = 0.0;                  // program frame (m)
  std::size_t begin = 0, end = 0;  // its range of SurgeSurface::phase_sums
};

struct SurgeSurface {
  std::vector<SurgeSurfacePoint> points;
  // From `points`, by surge_surface.
  std::vector<SurgeOffsetSums> offset_sums;
  std::vector<SurgePhaseGroup> phase_groups;
  std::vector<SurgePhaseSums> phase_sums;
};
SurgeSurface surge_surface(const Hull& hull, double origin_from_fp, bool transom);

// Per unit motion in the convention of the radiation matrix (the force Re{T eta e^{i omega t}}, T =
// omega^2 A - i omega B) and per unit wave amplitude for the diffraction force (docs/theory/surge.md §4, §5).
struct SurgeCoupling {
  std::complex<double> heave;        // T_13
  std::complex<double> pitch;        // T_15
  std::complex<double> diffraction;  // F1^D
};

// `sections` are the strips' states at the encounter frequency of `wave` (conjugated where it is
// negative, as in assemble_wavelengths), `table` gives their panels; `inflow_speed` is W_x (+V).
SurgeCoupling surge_coupling(const SurgeSurface& surface, const SectionTable& table,
                             const std::vector<SectionState>& sections, const IncidentWave& wave,
                             double density, double inflow_speed);
// The same with each strip's -i omega_0 E given (`diffraction`, one per strip).
SurgeCoupling surge_coupling(const SurgeSurface& surface, const std::vector<SectionState>& sections,
                             const std::vector<std::complex<double>>& diffraction, const IncidentWave& wave,
                             double density, double inflow_speed);

// The even part of the 2-D diffraction potential of a section, approximated by -i omega_0 E psi_3
// with E = int psi_3 (c n3 - (k_y/k) s n2) e^{kz} dl / int psi_3 n3 dl (c, s = cos, sin k_y y), which
// gives the section's exact heave diffraction force by Green's theorem (docs/theory/surge.md §5). E for one
// section.
std::complex<double> heave_diffraction_factor(const std::vector<Panel>& panels,
                                              const Eigen::VectorXcd& psi_heave, const IncidentWave& wave);
// -i omega_0 E from the section's STF heave diffraction quantity D_3 (SectionalExcitation), which is
// 2 rho omega omega_0 times E's numerator: what remains is the denominator, int psi_3 n3 dl.
std::complex<double> heave_diffraction_potential_factor(const std::vector<Panel>& panels,
                                                        const Eigen::VectorXcd& psi_heave,
                                                        std::complex<double> diffraction_heave,
                                                        const IncidentWave& wave, double density);

}  // namespace seasweep::engine
