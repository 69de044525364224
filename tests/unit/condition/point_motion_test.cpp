// Rigid-body kinematics of points fixed in the ship against closed forms (docs/theory/point-motion.md §1-2).
#include "engine/condition/point_motion.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// The formulas are a few products: agreement to round-off.
constexpr double kRoundOff = 1e-12;
// Finite rotation by eps: the small-angle form differs by O(eps) relative.
constexpr double kRotationStep = 1e-7;
constexpr double kRotationTolerance = 1e-6;

Vector6cd mode(int j, cd value) {
  Vector6cd eta = Vector6cd::Zero();
  eta(j) = value;
  return eta;
}

void expect_near(const Vector3cd& a, const Vector3cd& b, double tol) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a(i).real(), b(i).real(), tol) << "component " << i;
    EXPECT_NEAR(a(i).imag(), b(i).imag(), tol) << "component " << i;
  }
}

TEST(PointMotion, PureHeaveMovesEveryPointVerticallyByTheHeave) {
  const cd h(0.8, -0.3);
  for (const ShipPoint p : {ShipPoint{-40.0, 5.0, 8.0}, ShipPoint{30.0, -6.0, -2.0}}) {
    expect_near(point_motion(mode(2, h), 1.1, p).displacement, Vector3cd(0.0, 0.0, h), kRoundOff);
  }
}

TEST(PointMotion, BowUpPitchLiftsAPointForwardOfTheOriginAndMovesAPointAboveItForward) {
  // x aft: a point at x = -50 (forward) rises by 50 theta; at z = 10 it moves by 10 theta along +x (aft)
  // for bow-up pitch about +y, i.e. the top of the ship leans aft.
  const cd theta(0.01, 0.02);
  const PointMotion m = point_motion(mode(4, theta), 0.7, {-50.0, 3.0, 10.0});
  expect_near(m.displacement, Vector3cd(10.0 * theta, 0.0, 50.0 * theta), kRoundOff);
}

TEST(PointMotion, StarboardUpRollLiftsAStarboardPointAndMovesAPointAboveTheWaterlineToPort) {
  const cd phi(0.0, 0.05);
  const PointMotion m = point_motion(mode(3, phi), 0.7, {12.0, 4.0, 6.0});
  expect_near(m.displacement, Vector3cd(0.0, -6.0 * phi, 4.0 * phi), kRoundOff);
}

TEST(PointMotion, BowToPortYawMovesAForwardPointToPort) {
  const cd psi(0.02, 0.0);
  const PointMotion m = point_motion(mode(5, psi), 0.7, {-30.0, 2.0, 0.0});
  expect_near(m.displacement, Vector3cd(-2.0 * psi, -30.0 * psi, 0.0), kRoundOff);
}

TEST(PointMotion, CombinedRotationsAgreeWithAFiniteRotationMatrixInTheSmallAngleLimit) {
  // Real amplitudes: the displacement at phase 0 is that of the rotation vector (eta4, eta5, eta6).
  const Eigen::Vector3d theta(0.3, -0.5, 0.7), r(-35.0, 4.0, 7.5), xi(0.2, -0.1, 0.4);
  Vector6cd eta;
  eta << xi(0), xi(1), xi(2), theta(0), theta(1), theta(2);
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(kRotationStep * theta.norm(), theta.normalized()).toRotationMatrix();
  const Eigen::Vector3d reference = xi + (rotation * r - r) / kRotationStep;
  const PointMotion m = point_motion(eta, 0.9, {r(0), r(1), r(2)});
  expect_near(m.displacement, reference.cast<cd>(), kRotationTolerance * r.norm());
}

TEST(PointMotion, VelocityAndAccelerationAreTheTimeDerivativesWithTheSignedEncounterFrequency) {
  Vector6cd eta;
  eta << cd(0.1, 0.2), cd(-0.3, 0.1), cd(0.9, -0.2), cd(0.0, 0.04), cd(0.02, 0.01), cd(-0.01, 0.0);
  for (double w : {0.8, -0.35}) {
    const PointMotion m = point_motion(eta, w, {-20.0, 3.0, 5.0});
    // x(t) = Re{X e^{i w t}}: a central difference in time of the real signal at t0 checks i w X and -w^2 X.
    const double t0 = 0.37, dt = 1e-5;
    for (int i = 0; i < 3; ++i) {
      auto x = [&](double t) { return std::real(m.displacement(i) * std::exp(cd(0.0, w * t))); };
      auto v = [&](double t) { return std::real(m.velocity(i) * std::exp(cd(0.0, w * t))); };
      EXPECT_NEAR((x(t0 + dt) - x(t0 - dt)) / (2 * dt), v(t0), 1e-8) << "w = " << w;
      EXPECT_NEAR((x(t0 + dt) - 2 * x(t0) + x(t0 - dt)) / (dt * dt),
                  std::real(m.acceleration(i) * std::exp(cd(0.0, w * t0))), 1e-3)
          << "w = " << w;
    }
    expect_near(m.acceleration, cd(0.0, w) * m.velocity, kRoundOff);
  }
}

TEST(PointMotion, StoredRotationsPerWaveSlopeBecomeRadiansPerWaveAmplitude) {
  Vector6cd stored;
  stored << 1.0, 2.0, 3.0, cd(0.0, 1.0), 4.0, 5.0;
  const Vector6cd eta = motions_from_stored(stored, 0.25);
  EXPECT_EQ(eta.head<3>(), stored.head<3>());
  EXPECT_EQ(eta(3), cd(0.0, 0.25));
  EXPECT_EQ(eta(4), cd(1.0, 0.0));
  EXPECT_EQ(eta(5), cd(1.25, 0.0));
}

TEST(IncidentElevation, InHeadSeasTheCrestReachesTheBowBeforeTheOrigin) {
  IncidentWave wave;
  wave.wavenumber = 0.05;
  wave.kx = 0.05;  // head seas: k_x = -k cos(180 deg)
  // At x = -10 (forward) the phase lag is -k |x| = -0.5 rad: it leads the origin.
  const cd z = incident_elevation(wave, -10.0, 0.0);
  EXPECT_NEAR(std::abs(z), 1.0, kRoundOff);
  EXPECT_NEAR(-std::arg(z), -0.5, kRoundOff);
  // Beam seas from starboard (k_y = -k): the starboard side leads.
  wave.kx = 0.0;
  wave.ky = -0.05;
  EXPECT_NEAR(-std::arg(incident_elevation(wave, 0.0, 10.0)), -0.5, kRoundOff);
}

TEST(RelativeMotion, IsTheIncidentWaveMinusTheVerticalDisplacementOfThePoint) {
  IncidentWave wave;
  wave.wavenumber = 0.02;
  wave.kx = 0.02;
  // A ship that follows a long head wave: heave 1, pitch i k (docs/conventions.md). The relative motion
  // at x is exp(-i k x) - 1 + i k x = -(k x)^2 / 2 + O((k x)^3).
  Vector6cd eta = Vector6cd::Zero();
  eta(2) = 1.0;
  eta(4) = cd(0.0, wave.wavenumber);
  const ShipPoint bow{-60.0, 4.0, 9.0};
  const double kx = wave.kx * bow.x;
  EXPECT_NEAR(std::abs(relative_motion(eta, wave, bow) - (std::exp(cd(0.0, -kx)) - 1.0 + cd(0.0, kx))), 0.0,
              kRoundOff);
  EXPECT_NEAR(std::real(relative_motion(eta, wave, bow)), -0.5 * kx * kx, std::pow(std::abs(kx), 4));
  // A point that does not move sees the wave itself.
  EXPECT_NEAR(
      std::abs(relative_motion(Vector6cd::Zero(), wave, bow) - incident_elevation(wave, bow.x, bow.y)), 0.0,
      kRoundOff);
}

}  // namespace
}  // namespace seasweep::engine
