// Closure checks of the Gerritsma-Beukelman added resistance (docs/theory/added-resistance.md §4): the power
// the speed-corrected sectional damping absorbs from the ship's own motion equals the power of the
// strip-theory radiation forces of the equations of motion, and R_aw vanishes in long waves.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/strip/added_resistance.hpp"
#include "tests/support/loads_fixture.hpp"
#include "tests/support/strip_fixture.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// Both sides are exact integrals of the same piecewise-constant 2-D data: round-off.
constexpr double kPowerTolerance = 1e-9;
constexpr double kLongRatio = 20.0;

const test::SolvedHull& hull(bool transom) {
  static const test::SolvedHull plain =
      test::wigley_case({}, 21, 9, {180.0, 150.0}, {0.0, 0.3}, {0.6, 1.2, kLongRatio, 2 * kLongRatio});
  static const test::SolvedHull with_transom = test::wigley_case(
      {}, 21, 9, {180.0, 150.0}, {0.0, 0.3}, {0.6, 1.2, kLongRatio, 2 * kLongRatio}, 30, {}, true);
  return transom ? with_transom : plain;
}

SectionalDampingInput damping_input(const WavelengthState& st, const StripModel& model, double speed) {
  SectionalDampingInput in{model.spans, {}, {}, speed, st.wave.kx, model.transom_strip};
  for (const SectionState& sec : st.sections) {
    in.a33.push_back(sec.coefficients.a33);
    in.b33.push_back(sec.coefficients.b33);
  }
  return in;
}

class RadiatedPower : public ::testing::TestWithParam<std::tuple<bool, double, double>> {};

// STF's sectional force -(i w + V d/dx)[(a33 + b33/(i w)) W], W the relative velocity, does the
// mean work 1/2 int b33 |W|^2 dx on the fluid plus an end term at a transom
// (docs/theory/added-resistance.md §4): the speed enters through W only, not through b33.
TEST_P(RadiatedPower, OfTheShipsOwnMotionInTheSectionalDampingEqualsTheWorkOfTheStripTheoryRadiationForces) {
  const auto [transom, fn, ratio] = GetParam();
  const test::SolvedHull& h = hull(transom);
  const StripModel& model = h.prepared.model;
  std::vector<WavelengthState> states = test::solved_states(h.prepared, {180.0, fn, 50.0}, {ratio});
  const WavelengthState& st = states.at(0);
  ASSERT_TRUE(st.computed);
  // The motion part of the relative velocity only (no incident wave).
  std::vector<StripRelativeVelocity> v =
      relative_vertical_velocity(st, model, sectional_mean_drafts(h.ship.hull));
  for (StripRelativeVelocity& s : v) s.wave = 0.0;
  double sectional = sectional_damping_power(damping_input(st, model, 0.0), v);
  const double w = st.wave.encounter_frequency;
  if (transom) {
    // 1/2 V Re{(a33 + b33/(i w)) W conj(i w z)} at x_A, z = eta3 - x eta5 the section's heave and
    // W = (i w + V d/dx) z = -v its velocity relative to the water.
    const std::size_t s = *model.transom_strip;
    const SectionCoefficients& c = st.sections[s].coefficients;
    const double xa = model.transom_x;
    const cd big_w = -(v[s].constant + v[s].slope * xa), z = st.eta(2) - xa * st.eta(4);
    sectional += 0.5 * st.speed * std::real((c.a33 + c.b33 / cd(0.0, w)) * big_w * std::conj(cd(0.0, w) * z));
  }
  // Mean power the ship gives the fluid through the radiation force T eta (heave and pitch only):
  // -1/2 Re{(T eta)^H (i omega eta)}.
  Vector6cd eta = Vector6cd::Zero();
  eta(2) = st.eta(2);
  eta(4) = st.eta(4);
  const Vector6cd force = st.radiation * eta;
  const double global = -0.5 * std::real(force.dot(cd(0.0, w) * eta));
  EXPECT_GT(global, 0.0);
  EXPECT_NEAR(sectional, global, kPowerTolerance * std::abs(global));
}

INSTANTIATE_TEST_SUITE_P(TransomSpeedWavelength, RadiatedPower,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(0.0, 0.3),
                                            ::testing::Values(0.6, 1.2)));

// For a uniform relative velocity the speed correction V da33/dx integrates to V a33 at a transom
// and to 0 on a hull whose a33 falls to 0 at both ends: G&B's damping then sums to STF's B33.
TEST_P(RadiatedPower, OfAUniformRelativeVelocityIsHalfTheStripTheoryHeaveDamping) {
  const auto [transom, fn, ratio] = GetParam();
  const test::SolvedHull& h = hull(transom);
  const StripModel& model = h.prepared.model;
  std::vector<WavelengthState> states = test::solved_states(h.prepared, {180.0, fn, 50.0}, {ratio});
  const WavelengthState& st = states.at(0);
  const std::vector<StripRelativeVelocity> unit(model.spans.size(), {0.0, 1.0, 0.0});
  const double b33 = damping(st.radiation, st.wave.encounter_frequency)(2, 2);
  EXPECT_NEAR(sectional_damping_power(damping_input(st, model, st.speed), unit), 0.5 * b33,
              kPowerTolerance * b33);
}

TEST(AddedResistance, VanishesInLongWavesAtZeroSpeed) {
  const test::SolvedHull& h = hull(false);
  const std::vector<double> drafts = sectional_mean_drafts(h.ship.hull);
  const std::vector<WavelengthState> states =
      test::solved_states(h.prepared, {180.0, 0.0, 50.0}, {1.2, kLongRatio, 2 * kLongRatio});
  const double near_peak = gerritsma_beukelman(states[0], h.prepared.model, drafts).coefficient;
  const double r20 = gerritsma_beukelman(states[1], h.prepared.model, drafts).coefficient;
  const double r40 = gerritsma_beukelman(states[2], h.prepared.model, drafts).coefficient;
  EXPECT_GT(near_peak, 0.0);
  // R_aw ~ k b33 |v|^2 / omega with |v| = O(omega k T) and b33 -> 0: far below 1 % of the peak value.
  EXPECT_GE(r20, 0.0);
  EXPECT_LT(r20, 1e-2 * near_peak);
  EXPECT_LT(r40, 0.5 * r20) << "it keeps falling as the wave lengthens";
}

TEST(AddedResistance, IsTheRadiatedEnergyPerEncounterPeriodOverTheDistanceTheWavesTravelPastTheShip) {
  const test::SolvedHull& h = hull(false);
  const std::vector<WavelengthState> states = test::solved_states(h.prepared, {150.0, 0.3, 50.0}, {1.2});
  const WavelengthState& st = states[0];
  const AddedResistance r = gerritsma_beukelman(st, h.prepared.model, sectional_mean_drafts(h.ship.hull));
  const double period = 2.0 * std::numbers::pi / st.wave.encounter_frequency;
  const double lambda = 2.0 * std::numbers::pi / st.wave.wavenumber,
               cos_mu = std::cos(150.0 * std::numbers::pi / 180.0);
  EXPECT_GT(r.radiated_power, 0.0);
  EXPECT_NEAR(r.force * lambda / -cos_mu, r.radiated_power * period,
              kPowerTolerance * r.radiated_power * period);
  const StripModel& m = h.prepared.model;
  EXPECT_NEAR(r.coefficient, r.force / (m.density * m.gravity * m.beam * m.beam / m.lpp), 1e-12 * r.force);
}

TEST(AddedResistance, IsZeroInBeamSeasAndNotGivenInFollowingSeas) {
  const test::SolvedHull& h = hull(false);
  const std::vector<double> drafts = sectional_mean_drafts(h.ship.hull);
  const std::vector<WavelengthState> beam = test::solved_states(h.prepared, {90.0, 0.3, 50.0}, {1.2});
  EXPECT_EQ(gerritsma_beukelman(beam[0], h.prepared.model, drafts).force, 0.0);
  const std::vector<WavelengthState> following = test::solved_states(h.prepared, {30.0, 0.3, 50.0}, {1.2});
  EXPECT_TRUE(std::isnan(gerritsma_beukelman(following[0], h.prepared.model, drafts).force));
}

TEST(SectionalMeanDraft, OfAWigleySectionIsItsAreaOverItsWaterlineBreadth) {
  // Wigley I amidships: 2y/B = 1 - zeta^10. The 9 offsets make the section a polygon whose area is
  // the trapezoidal rule of that profile: T* = d h sum'(1 - zeta_j^10), h = 1/8.
  const test::SolvedHull& h = hull(false);
  const std::vector<double> drafts = sectional_mean_drafts(h.ship.hull);
  ASSERT_EQ(drafts.size(), 19u);
  double trapezoid = 0.0;
  for (int j = 0; j <= 8; ++j)
    trapezoid += (j == 0 || j == 8 ? 0.5 : 1.0) * (1.0 - std::pow(j / 8.0, 10)) / 8.0;
  EXPECT_NEAR(drafts[9], trapezoid * 0.1875, 1e-12);
}

}  // namespace
}  // namespace seasweep::engine
