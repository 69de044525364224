#pragma once
// Rigid-body motion of a point fixed in the ship and its vertical motion relative to the local
// incident wave, from the six motion amplitudes of one wavelength (docs/theory/point-motion.md).
// Complex amplitudes per unit wave amplitude, time factor exp(+i omega_e t) (docs/conventions.md).
#include <Eigen/Core>
#include <complex>

#include "engine/strip/exciting_forces.hpp"

namespace seasweep::engine {

using Vector3cd = Eigen::Matrix<std::complex<double>, 3, 1>;

// A point fixed in the ship, program frame (docs/conventions.md): x aft of the origin, y to
// starboard, z up from the undisturbed waterline, metres. A position x_from_fp in an input file is
// x = x_from_fp - origin_from_fp.
struct ShipPoint {
  double x = 0.0, y = 0.0, z = 0.0;
};

// Displacement, velocity and acceleration (x, y, z components, program frame) per unit wave
// amplitude: m/m, (m/s)/m and (m/s^2)/m.
struct PointMotion {
  Vector3cd displacement = Vector3cd::Zero();
  Vector3cd velocity = Vector3cd::Zero();
  Vector3cd acceleration = Vector3cd::Zero();
};

// The engine's motions (WavelengthState::eta: rotations in rad per unit wave amplitude) from the
// stored form (ConditionResult::motion: rotations per wave slope k zeta_a), k the wavenumber (rad/m).
Vector6cd motions_from_stored(const Vector6cd& stored, double wavenumber);

// X = xi + theta x r (docs/theory/point-motion.md §1), V = i omega_e X, A = -omega_e^2 X with the signed
// encounter frequency (rad/s). `eta` in the engine's form (rotations in rad).
PointMotion point_motion(const Vector6cd& eta, double encounter_frequency, const ShipPoint& point);

// The incident wave's elevation at (x, y) of the frame moving with the ship, per unit amplitude:
// exp(-i (k_x x + k_y y)) (the crest is at the origin at t = 0; docs/theory/point-motion.md §2).
std::complex<double> incident_elevation(const IncidentWave& wave, double x, double y);

// Vertical motion of the local incident wave relative to the point, zeta(x, y) - X_z, per unit wave
// amplitude (positive when the water rises past the point). The radiated and diffracted waves are
// not included (docs/theory/point-motion.md §3 says why).
std::complex<double> relative_motion(const Vector6cd& eta, const IncidentWave& wave, const ShipPoint& point);

}  // namespace seasweep::engine
