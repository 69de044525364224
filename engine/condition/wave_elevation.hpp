#pragma once
// The radiated and diffracted free-surface elevation beside points of the ship, for the relative
// motion's `[model] relative_motion_wave = "incident_radiated_diffracted"` (docs/theory/point-motion.md §5).
#include <complex>
#include <vector>

#include "engine/condition/point_motion.hpp"
#include "engine/hull/hull.hpp"
#include "engine/section/section_table.hpp"
#include "engine/strip/strip_model.hpp"
#include "engine/strip/wavelength_state.hpp"

namespace seasweep::engine {

// (p_D + p_R) / (rho g) at the hull's waterline on each point's side (starboard for y >= 0), per unit
// wave amplitude, e^{i omega_e t}: the 2-D diffraction solve of the strip and the radiation pressure
// of the motions `state.eta` with the speed terms (engine/loads/hull_pressure), linear in x between
// the two surface-piercing strips whose stations bracket the point, the end strip's value beyond
// them. Throws ModelError for a hull without a surface-piercing section, NumericalError as the
// pressures do.
std::vector<std::complex<double>> radiated_diffracted_elevation(const StripModel& model, const Hull& hull,
                                                                const SectionTable& table,
                                                                const WavelengthState& state,
                                                                const std::vector<ShipPoint>& points);

}  // namespace seasweep::engine
