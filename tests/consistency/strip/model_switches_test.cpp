// The effect of each model switch (docs/theory/model-switches.md) against a closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/loads/sectional_loads.hpp"
#include "engine/strip/strip_model.hpp"
#include "io/config/hull_toml.hpp"
#include "tests/support/focused_grid.hpp"
#include "tests/support/loads_fixture.hpp"
#include "tests/support/strip_fixture.hpp"

namespace seasweep::engine {
namespace {

// Long waves, as in long_wave_limits_test.cpp: lambda/L = 20 leaves O(k T) = 2 % departures from
// wave following; a difference or ratio of two runs at the same wavelength cancels most of them.
constexpr double kLongRatio = 20.0;
constexpr double kWaveFollowing = 0.02;
// The closed forms below are the quasi-static limits; at lambda/L = 20 the dynamic terms
// (omega^2 of the heave-pitch natural frequency squared, about 4 %) remain in the effect itself.
constexpr double kEffectRelative = 0.1;
// At Fn 0.3 the speed terms add O(Fn omega_e sqrt(L/g)) = 0.3 x 0.66, about 20 %, to the effect.
constexpr double kEffectRelativeAtSpeed = 0.25;

double pitch_per_slope(const ConditionResult& r) { return std::abs(r.motion[4]); }

test::SolvedHull wigley(double zg_minus_zb, const ModelOptions& model,
                        const std::vector<double>& froude_numbers) {
  const test::WigleyParticulars w;
  Hull hull = test::wigley_hull(w, 21, 9, 1025.0);
  const Buoyancy b = compute_buoyancy(hull);
  const WholeShipMass mass{1025.0 * b.volume,  0.35 * w.beam, 0.25 * w.lpp, 0.25 * w.lpp, 0.0,
                           b.zb + zg_minus_zb, std::nullopt};
  const std::vector<double> headings{180.0}, ratios{kLongRatio};
  ShipModel ship{"wigley", hull, mass, {}, {headings, froude_numbers, {50.0}, ratios}, {}, model, {}};
  SectionTable table = build_section_table(
      section_table_input(hull, test::focused_frequency_grid(hull, headings, froude_numbers, ratios, 30),
                          IrregularFrequencyMode::lid, {}));
  PreparedHull prepared = make_prepared_hull(ship, std::move(table));
  return {std::move(ship), std::move(prepared)};
}

class SurgePressurePitchMoment : public ::testing::TestWithParam<double> {};

// With zG = zB and M = rho V the restoring term vanishes, and in long head waves the surge
// equation gives -omega^2 M zG eta1 -> M/(M + A11) zG F1 in the pitch equation, F1 -> i k rho g V.
// The Froude-Krylov moment of the surge pressure, int z dF1 -> zB F1, cancels it up to A11/(M + A11);
// without it pitch per wave slope is 1 + M/(M + A11) V |zG| / I_WP.
TEST_P(SurgePressurePitchMoment, IsWhatMakesLongWavePitchFollowTheWave) {
  ModelOptions kept;
  kept.surge_pressure_pitch_moment = true;
  const test::SolvedHull on = wigley(0.0, kept, {GetParam()}), off = wigley(0.0, {}, {GetParam()});
  const Condition head{180.0, GetParam(), 50.0};
  const ConditionResult r_on = solve_condition(on.prepared, head, {kLongRatio});
  const ConditionResult r_off = solve_condition(off.prepared, head, {kLongRatio});
  ASSERT_EQ(r_on.status, ConditionStatus::ok) << r_on.message;
  ASSERT_EQ(r_off.status, ConditionStatus::ok) << r_off.message;
  EXPECT_NEAR(pitch_per_slope(r_on), 1.0, kWaveFollowing);

  const StripModel& m = off.prepared.model;
  const double i_wp = m.hydrostatics.c55 / (m.density * m.gravity);
  const double expected =
      m.mass.mass / (m.mass.mass + m.surge_added_mass) * m.hydrostatics.volume * std::abs(m.mass.zg) / i_wp;
  EXPECT_GT(expected, 0.02) << "a visible effect for Wigley I";
  const double band = GetParam() == 0.0 ? kEffectRelative : kEffectRelativeAtSpeed;
  EXPECT_NEAR(pitch_per_slope(r_off) - pitch_per_slope(r_on), expected, band * expected);
}

INSTANTIATE_TEST_SUITE_P(FroudeNumbers, SurgePressurePitchMoment, ::testing::Values(0.0, 0.3));

// Quasi-statically C55 eta5 equals a moment that does not depend on C55, so the long-wave pitch of
// the two models is in the ratio of their C55: rho g (I_WP + V (zB - zG)) / (rho g I_WP) with M = rho V.
TEST(PitchRestoringVolumeTerm, ScalesLongWavePitchByTheRatioOfTheRestoringCoefficients) {
  const test::WigleyParticulars w;
  const double zg_minus_zb = 1.5 * w.draft;
  ModelOptions with;
  with.pitch_restoring_volume_term = true;
  const test::SolvedHull on = wigley(zg_minus_zb, with, {0.0}), off = wigley(zg_minus_zb, {}, {0.0});
  const Condition head{180.0, 0.0, 50.0};
  const ConditionResult r_on = solve_condition(on.prepared, head, {kLongRatio});
  const ConditionResult r_off = solve_condition(off.prepared, head, {kLongRatio});
  ASSERT_EQ(r_on.status, ConditionStatus::ok) << r_on.message;
  ASSERT_EQ(r_off.status, ConditionStatus::ok) << r_off.message;

  const Hydrostatics& h = off.prepared.model.hydrostatics;
  const double rho_g = off.prepared.model.density * off.prepared.model.gravity;
  const double c55_off = h.c55, c55_on = h.c55 + rho_g * h.volume * (h.zb - h.zg);
  EXPECT_NEAR(on.prepared.model.hydrostatics.c55, c55_on, 1e-12 * c55_on) << "the term is rho g V (zB - zG)";
  const double expected = c55_on / c55_off;
  EXPECT_LT(expected, 0.95) << "a visible effect for zG - zB = 1.5 T";
  EXPECT_NEAR(pitch_per_slope(r_off) / pitch_per_slope(r_on), expected, kEffectRelative * (1.0 - expected));
}

// About the origin the roll inertia loses M zG^2, so the dry roll period sqrt(I44 / C44) falls by
// 1/2 zG^2 / kxx^2 to first order (the added inertia A44 dilutes it by I44 / (I44 + A44)).
TEST(RadiiOfGyrationAxis, ShiftsTheDryRollPeriodByHalfTheSquaredCgHeightOverTheRadius) {
  ShipModel ship = io::read_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml");
  const Buoyancy b = compute_buoyancy(ship.hull);
  const double kxx = 7.0, kyy = 25.0, zg = -0.7;
  ship.mass = WholeShipMass{1025.0 * b.volume, kxx, kyy, kyy, 0.0, zg, std::nullopt};
  const StripModel cg = make_strip_model(ship);
  ship.model.radii_of_gyration_axis = RadiiOfGyrationAxis::origin;
  const StripModel origin = make_strip_model(ship);

  const double q = zg * zg / (kxx * kxx);
  // The next term of sqrt(1 + q) is -q^2/8.
  const double second_order = q * q / 8.0 + 1e-12;
  const double period_ratio = std::sqrt(cg.mass_matrix(3, 3) / origin.mass_matrix(3, 3));
  EXPECT_NEAR(period_ratio - 1.0, 0.5 * q, second_order);
  const double pitch_ratio = std::sqrt(cg.mass_matrix(4, 4) / origin.mass_matrix(4, 4));
  EXPECT_NEAR(pitch_ratio - 1.0, 0.5 * zg * zg / (kyy * kyy), second_order);
  EXPECT_EQ(cg.restoring, origin.restoring) << "the restoring does not depend on the axis";
  EXPECT_NEAR(origin.mass.roll_radius, std::sqrt(kxx * kxx - zg * zg), 1e-12) << "reported about the CG";
}

// The loads carry each switched term exactly where the equations of motion do, so they close at the
// aft end with every combination (docs/theory/sea-loads.md §5); the masses sit 1.5 T above their sections'
// centroids, so that the C55 term is not zero.
TEST(ModelSwitches, LeaveTheSectionalLoadsClosedInEveryCombination) {
  // Round-off, as in tests/consistency/loads/closure_test.cpp.
  constexpr double kClosureTolerance = 1e-9;
  const Hull hull = test::wigley_hull({}, 17, 7, 1025.0);
  std::vector<SectionMass> masses = test::displacement_masses(hull);
  for (SectionMass& m : masses) m.z += 1.5 * test::WigleyParticulars{}.draft;
  for (bool moment : {false, true}) {
    for (bool volume : {false, true}) {
      ModelOptions model;
      model.surge_pressure_pitch_moment = moment;
      model.pitch_restoring_volume_term = volume;
      const test::LoadsCase c = test::loads_case(hull, masses, {135.0}, {0.2}, {1.0, 2.0}, 12, false, model);
      for (const WavelengthState& s : test::solved_states(c.prepared, {135.0, 0.2, 50.0}, {1.0, 2.0})) {
        // STF's V5 leaves the moments of the longitudinal forces at the aft end
        // (docs/theory/sea-loads.md §7).
        const SectionalLoads loads = test::closing(
            sectional_loads(c.prepared.model, c.ship.hull, c.prepared.table, c.masses, s), c, s);
        EXPECT_LT(closure_residual(loads), kClosureTolerance)
            << "moment " << moment << ", volume term " << volume << ", lambda/L = " << s.wavelength_ratio;
      }
    }
  }
}

}  // namespace
}  // namespace seasweep::engine
