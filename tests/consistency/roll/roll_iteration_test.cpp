// The quasi-linear roll iteration in beam seas on the Series 60 CB 0.70 parent (issue #5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "engine/condition/solve_condition.hpp"
#include "io/config/hull_toml.hpp"

namespace seasweep::engine {
namespace {

// Each run's maximum lies within the default tolerance of the unique fixed point
// (docs/theory/roll-damping.md §11), so two runs agree to twice that.
constexpr double kRollTolerance = 2.0 * kRollToleranceRad;

std::vector<double> ratios() {
  std::vector<double> r;
  for (double x = 0.8; x <= 3.61; x += 0.1) r.push_back(x);
  return r;
}

ShipModel series60(RollDampingModel model, bool bilge_keels) {
  ShipModel m = io::read_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/series60-cb070.toml");
  // Set 21: 20 frequencies over omega' 1.1-3.4 (lambda/L 0.8-3.6 at Fn 0); accuracy of the 2-D data is not
  // under test.
  m.options.frequency_grid = {20, 1.1, 3.4};
  m.roll_damping.model = model;
  m.roll_damping.submerged_length = m.hull.lpp();
  m.roll_damping.bilge_keels = bilge_keels;
  m.roll_damping.bilge_keel_length = 0.25 * m.hull.lpp();
  m.roll_damping.bilge_keel_width = 0.4;
  m.roll_damping.totals_per_froude = {{2.0e7, 0.0}};
  return m;
}

const PreparedHull& prepared(RollDampingModel model, bool keels = false) {
  static std::map<std::pair<int, bool>, PreparedHull> cache;
  const auto key = std::make_pair(static_cast<int>(model), keels);
  if (!cache.count(key)) {
    const ShipModel ship = series60(model, keels);
    cache.emplace(key, prepare_hull(ship));
  }
  return cache.at(key);
}

double peak_roll_per_slope(const ConditionResult& r) {
  double peak = 0.0;
  for (std::size_t w = 0; w < r.wavenumber.size(); ++w) peak = std::max(peak, std::abs(r.motion[w * 6 + 3]));
  return peak;
}

TEST(RollIteration, ConvergesToTheSameMaximumFromThreeStartingEstimates) {
  std::vector<double> maxima;
  for (double start : {0.01, 0.2, 1.0}) {
    ConditionInputs in;
    in.roll_amplitude_estimate = start;
    const ConditionResult r =
        solve_condition(prepared(RollDampingModel::ikeda), {90.0, 0.0, 50.0}, ratios(), {}, in);
    ASSERT_TRUE(r.roll.converged) << r.message;
    EXPECT_LE(r.roll.iterations, 15);
    std::printf("start %.2f rad: %d evaluations, max roll %.2f deg, B44eq %.3g N m s\n", start,
                r.roll.iterations, r.roll.max_roll_amplitude * 180 / std::numbers::pi, r.roll.b44_equivalent);
    maxima.push_back(r.roll.max_roll_amplitude);
  }
  for (double m : maxima) EXPECT_NEAR(m, maxima[0], kRollTolerance);
}

TEST(RollIteration, ViscousDampingLowersThePotentialPeakSeveralTimes) {
  const ConditionResult potential =
      solve_condition(prepared(RollDampingModel::none), {90.0, 0.0, 50.0}, ratios());
  const ConditionResult viscous =
      solve_condition(prepared(RollDampingModel::ikeda), {90.0, 0.0, 50.0}, ratios());
  const double p = peak_roll_per_slope(potential), v = peak_roll_per_slope(viscous);
  std::printf("peak roll per wave slope: potential only %.2f, with Ikeda damping %.2f (ratio %.2f)\n", p, v,
              p / v);
  EXPECT_TRUE(std::isfinite(v));
  EXPECT_GT(p / v, 2.0);
}

TEST(RollIteration, ASteeperWaveGivesALowerPeakRollPerWaveSlope) {
  const PreparedHull& h = prepared(RollDampingModel::ikeda);
  const double gentle = peak_roll_per_slope(solve_condition(h, {90.0, 0.0, 50.0}, ratios()));
  const double steep = peak_roll_per_slope(solve_condition(h, {90.0, 0.0, 20.0}, ratios()));
  EXPECT_LT(steep, gentle);
}

TEST(RollIteration, BilgeKeelsLowerThePeakRoll) {
  const double bare =
      peak_roll_per_slope(solve_condition(prepared(RollDampingModel::ikeda), {90.0, 0.0, 50.0}, ratios()));
  const double keels = peak_roll_per_slope(
      solve_condition(prepared(RollDampingModel::ikeda, true), {90.0, 0.0, 50.0}, ratios()));
  std::printf("peak roll per wave slope: bare hull %.2f, with bilge keels %.2f\n", bare, keels);
  EXPECT_LT(keels, bare);
}

TEST(RollIteration, OptionTwoWithoutQuadraticDampingReproducesTheLinearSolveExactly) {
  const PreparedHull& h = prepared(RollDampingModel::smp_option2);
  ConditionInputs only_entry;  // the one Set 32 pair
  only_entry.roll_damping_entry = 0;
  const ConditionResult r = solve_condition(h, {90.0, 0.0, 50.0}, ratios(), {}, only_entry);
  std::vector<std::string> warnings;
  std::vector<WavelengthState> states =
      assemble_wavelengths(h.model, h.table, {90.0, 0.0, 50.0}, ratios(), {}, warnings);
  // The total is the sum of its sectional spread: equal to B2 up to the round-off of that sum.
  EXPECT_NEAR(r.roll.b44_equivalent, 2.0e7, 1e-12 * 2.0e7);
  for (std::size_t w = 0; w < states.size(); ++w) {
    solve_lateral(states[w], r.roll.b44_equivalent);
    EXPECT_EQ(r.motion[w * 6 + 3], states[w].eta(3) / states[w].wave.wavenumber)
        << "lambda/L " << ratios()[w];
  }
}

TEST(RollIteration, VerticalMotionsAreBitIdenticalWithAndWithoutViscousDamping) {
  const std::vector<double> r = ratios();
  const ConditionResult a = solve_condition(prepared(RollDampingModel::none), {120.0, 0.0, 50.0}, r);
  const ConditionResult b = solve_condition(prepared(RollDampingModel::ikeda), {120.0, 0.0, 50.0}, r);
  for (std::size_t w = 0; w < r.size(); ++w) {
    for (int j : {0, 2, 4})
      EXPECT_EQ(std::memcmp(&a.motion[w * 6 + j], &b.motion[w * 6 + j], sizeof(a.motion[0])), 0);
  }
  EXPECT_NE(a.motion[10 * 6 + 3], b.motion[10 * 6 + 3]) << "the lateral motions must feel the damping";
}

TEST(RollIteration, PerFrequencyLinearisationSolvesEachWavelengthAtItsOwnAmplitude) {
  const PreparedHull& h = prepared(RollDampingModel::ikeda);
  SolveOptions options;
  options.roll_linearisation = RollLinearisation::per_frequency;
  const ConditionResult r = solve_condition(h, {90.0, 0.0, 50.0}, ratios(), options);
  ASSERT_TRUE(r.roll.converged) << r.message;
  const ConditionResult smp = solve_condition(h, {90.0, 0.0, 50.0}, ratios());
  // Away from the peak each wavelength rolls less, so it sees less quadratic damping than SMP's
  // rule gives it: its roll per wave slope is at least as large.
  for (std::size_t w = 0; w < ratios().size(); ++w) {
    EXPECT_GE(std::abs(r.motion[w * 6 + 3]), std::abs(smp.motion[w * 6 + 3]) * (1.0 - 1e-6)) << ratios()[w];
  }
}

}  // namespace
}  // namespace seasweep::engine
