#pragma once
// The wave exciting force per unit length of each strip: Froude-Krylov and the STF diffraction
// quantity D_J (docs/theory/strip-theory.md §4), by the same quadrature as engine/strip/exciting_forces,
// so that the sectional loads integrate to exactly the forces of the equations of motion.
#include <complex>
#include <vector>

#include "engine/section/section_table.hpp"
#include "engine/strip/exciting_forces.hpp"

namespace seasweep::engine {

// SectionalExcitation (engine/strip/exciting_forces.hpp): per unit wave amplitude and unit length
// at the phase reference x = 0. A WavelengthState holds them already (state.excitation.sections).
// One entry per strip of the state (its sections' panels from `table`).
std::vector<SectionalExcitation> sectional_excitation(const SectionTable& table,
                                                      const std::vector<SectionState>& sections,
                                                      const IncidentWave& wave, double density,
                                                      double gravity);

}  // namespace seasweep::engine
