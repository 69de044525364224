#include "engine/condition/point_motion.hpp"

namespace seasweep::engine {

using cd = std::complex<double>;

Vector6cd motions_from_stored(const Vector6cd& stored, double wavenumber) {
  Vector6cd eta = stored;
  for (int j = 3; j < 6; ++j) eta(j) *= wavenumber;  // per k zeta_a -> rad per zeta_a
  return eta;
}

PointMotion point_motion(const Vector6cd& eta, double encounter_frequency, const ShipPoint& p) {
  // Small rotations (eta4, eta5, eta6) about +x, +y, +z: X = xi + theta x r (docs/theory/point-motion.md §1).
  PointMotion m;
  m.displacement << eta(0) + eta(4) * p.z - eta(5) * p.y,  //
      eta(1) + eta(5) * p.x - eta(3) * p.z,                //
      eta(2) + eta(3) * p.y - eta(4) * p.x;
  const double w = encounter_frequency;
  m.velocity = cd(0.0, w) * m.displacement;
  m.acceleration = -w * w * m.displacement;
  return m;
}

cd incident_elevation(const IncidentWave& wave, double x, double y) {
  return std::exp(cd(0.0, -(wave.kx * x + wave.ky * y)));
}

cd relative_motion(const Vector6cd& eta, const IncidentWave& wave, const ShipPoint& p) {
  return incident_elevation(wave, p.x, p.y) - (eta(2) + eta(3) * p.y - eta(4) * p.x);
}

}  // namespace seasweep::engine
