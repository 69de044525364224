#pragma once
// The 2-D diffraction potential of one section (docs/theory/pressure.md §2.3, option 2): the close-fit system
// of the section re-assembled from the public engine/section API and solved with the incident wave's normal
// velocity as right-hand side, at the encounter frequency (K = omega_e^2 / g, as STF).
#include <complex>
#include <vector>

#include "engine/hull/geometry.hpp"
#include "engine/section/close_fit.hpp"
#include "engine/strip/exciting_forces.hpp"

namespace seasweep::engine {

// phi_D per unit wave amplitude at `points` (either side; the section's own x is the phase
// reference, so multiply by exp(-i k_x x)), with d phi_D / dn = -d phi_I / dn on the hull,
// phi_I = (i g / omega_0) e^{kz} e^{-i k_y y}. A negative encounter frequency gives the conjugate
// problem at |omega_e|. `options` must be those of the section table (same panels and lid).
// Throws ModelError or NumericalError.
std::vector<std::complex<double>> diffraction_potential(const HalfContour& contour, SectionKind kind,
                                                        const IncidentWave& wave, double density,
                                                        double gravity, const CloseFitOptions& options,
                                                        const std::vector<Point2>& points);

}  // namespace seasweep::engine
