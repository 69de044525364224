#pragma once
// The wave exciting force per unit length of each strip: Froude-Krylov and the STF diffraction
// quantity D_J (docs/theory/strip-theory.md §4), by the same quadrature as engine/strip/exciting_forces,
// so that the sectional loads integrate to exactly the forces of the equations of motion.
#include <complex>
#include <vector>

#include "engine/section/section_table.hpp"
#include "engine/strip/exciting_forces.hpp"

namespace seasweep::engine {

// Per unit wave amplitude and unit length, at the phase reference x = 0: the value at x is the
// value times exp(-i k_x x). Roll moments are about O (the waterline point on the centreplane).
struct SectionalExcitation {
  std::complex<double> froude_krylov_surge;  // x force of the incident pressure (Gauss's theorem)
  std::complex<double> froude_krylov_sway, froude_krylov_heave, froude_krylov_roll;
  std::complex<double> froude_krylov_pitch_surge;  // moment about y of that x force, int z dF_x
  std::complex<double> diffraction_sway, diffraction_heave, diffraction_roll;  // D_2, D_3, D_4
};

// One entry per strip of the state (its sections' panels from `table`).
std::vector<SectionalExcitation> sectional_excitation(const SectionTable& table,
                                                      const std::vector<SectionState>& sections,
                                                      const IncidentWave& wave, double density,
                                                      double gravity);

}  // namespace seasweep::engine
