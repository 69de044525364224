// Regression: the roll iteration on the made-up frigate of tests/data/frigate-150 (issue #12,
// item 0). At heading 120, Fn 0.15, lambda/H 30 the first fixed-point step from the wave slope
// jumps far above any credible roll amplitude; the old solver gave up after 2 evaluations and
// stored roll/(k zeta_a) = 49.6 where the converged answer is about 4.3.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/condition/solve_condition.hpp"
#include "io/config/hull_toml.hpp"

namespace seasweep::engine {
namespace {

const Condition kCase{120.0, 0.15, 30.0};
const double kWaveSlope = std::numbers::pi / kCase.wave_steepness;

std::vector<double> ratios() {  // tests/data/frigate-150/frigate-issue12.toml: 0.25 to 3.175, 40 values
  std::vector<double> r;
  for (int i = 0; i < 40; ++i) r.push_back(0.25 + 0.075 * i);
  return r;
}

const PreparedHull& frigate() {
  static const PreparedHull h = [] {
    const ShipModel ship = io::read_hull_toml(SEASWEEP_SOURCE_DIR "/tests/data/frigate-150/frigate-150.toml");
    return prepare_hull(ship);
  }();
  return h;
}

ConditionResult solve_from(std::optional<double> start) {
  SolveOptions o;
  o.roll_initial_estimate = start;
  return solve_condition(frigate(), kCase, ratios(), o);
}

double peak_roll_per_slope(const ConditionResult& r) {
  double peak = 0.0;
  for (std::size_t w = 0; w < r.wavenumber.size(); ++w) peak = std::max(peak, std::abs(r.motion[w * 6 + 3]));
  return peak;
}

// Both runs stop with |f(x) - x| < tolerance, and g(x) = f(x) - x falls with slope <= -1, so each
// stored maximum f(x) lies within the tolerance of the unique fixed point (docs/theory/roll-damping.md §11).
constexpr double kSameFixedPoint = 2.0 * kRollToleranceRad;

TEST(FrigateRoll, ConvergesBelowTheBoundFromTheWaveSlope) {
  const ConditionResult r = solve_from(std::nullopt);
  std::printf("from the wave slope: %d evaluations, maximum %.4f deg, peak roll/(k zeta_a) %.4f\n",
              r.roll.iterations, r.roll.max_roll_amplitude * 180 / std::numbers::pi, peak_roll_per_slope(r));
  ASSERT_TRUE(r.roll.converged) << r.message;
  EXPECT_NE(r.status, ConditionStatus::roll_not_converged);
  EXPECT_GT(r.status, ConditionStatus::not_computed) << r.message;
  EXPECT_LT(r.roll.max_roll_amplitude, kMaxRollAmplitudeRad);
  EXPECT_LE(r.roll.iterations, kRollMaxIterations);
}

TEST(FrigateRoll, StoresTheRollOfAStartFromHalfARadian) {
  const ConditionResult a = solve_from(std::nullopt), b = solve_from(0.5);
  ASSERT_TRUE(a.roll.converged && b.roll.converged) << a.message << " / " << b.message;
  EXPECT_NEAR(a.roll.max_roll_amplitude, b.roll.max_roll_amplitude, kSameFixedPoint);
  EXPECT_NEAR(peak_roll_per_slope(a), peak_roll_per_slope(b), kSameFixedPoint / kWaveSlope);
  // The linearisation amplitudes differ by < 2 tolerance, a relative 2 tolerance / phi; the
  // equivalent damping grows no faster than phi_a (every component is B1 + B2 phi_a^p, p <= 1) and
  // |roll| falls no faster than the damping grows, so each wavelength's roll agrees to that.
  const double relative = kSameFixedPoint / a.roll.max_roll_amplitude;
  for (std::size_t w = 0; w < ratios().size(); ++w) {
    const double ra = std::abs(a.motion[w * 6 + 3]), rb = std::abs(b.motion[w * 6 + 3]);
    EXPECT_NEAR(ra, rb, relative * std::max(ra, rb)) << "lambda/L " << ratios()[w];
  }
}

TEST(FrigateRoll, ReachesTheSameMaximumFromFiveStartingEstimates) {
  std::vector<double> maxima;
  for (double start : {0.01, 0.1, 0.3, 0.5, 0.52}) {
    const ConditionResult r = solve_from(start);
    ASSERT_TRUE(r.roll.converged) << "start " << start << " rad: " << r.message;
    std::printf("start %.2f rad: %d evaluations, maximum %.4f deg\n", start, r.roll.iterations,
                r.roll.max_roll_amplitude * 180 / std::numbers::pi);
    maxima.push_back(r.roll.max_roll_amplitude);
  }
  for (double m : maxima) EXPECT_NEAR(m, maxima[0], kSameFixedPoint);
}

TEST(FrigateRoll, AConditionOutOfEvaluationsKeepsOnlyItsVerticalPlaneResults) {
  SolveOptions o;
  o.roll_max_iterations = 2;  // the old solver's count
  o.loads = true;
  const ConditionResult r = solve_condition(frigate(), kCase, ratios(), o);
  EXPECT_EQ(r.status, ConditionStatus::roll_not_converged);
  EXPECT_FALSE(r.roll.converged);
  EXPECT_NE(r.message.find("did not converge in 2 evaluations"), std::string::npos) << r.message;
  EXPECT_TRUE(std::isnan(r.roll.max_roll_amplitude));
  for (std::size_t w = 0; w < ratios().size(); ++w) {
    for (int j : {1, 3, 5}) EXPECT_TRUE(std::isnan(r.motion[w * 6 + j].real())) << w << " mode " << j;
    for (int j : {0, 2, 4}) EXPECT_TRUE(std::isfinite(std::abs(r.motion[w * 6 + j]))) << w << " mode " << j;
    for (std::size_t c = 0; c < r.n_cuts; ++c) {
      for (int v = 0; v < kLoadComponents; ++v) {
        const bool vertical = v == kVerticalShear || v == kVerticalBending;
        EXPECT_EQ(std::isfinite(std::abs(r.load[(w * r.n_cuts + c) * kLoadComponents + v])), vertical)
            << w << " cut " << c << " V" << v + 2;
      }
    }
  }
}

TEST(FrigateRoll, NeverEvaluatesAboveTheBoundAndSaysWhenTheFixedPointLiesAbove) {
  std::vector<std::string> warnings;
  std::vector<WavelengthState> states =
      assemble_wavelengths(frigate().model, frigate().table, kCase, ratios(), {}, warnings);
  for (WavelengthState& s : states) {
    if (s.computed) solve_vertical(s);
  }
  RollIterationOptions o;
  o.upper_bound = 10.0 * std::numbers::pi / 180.0;  // below the 25.9 deg fixed point
  const RollIterationRecord r = iterate_roll(states, &*frigate().roll_damping, kWaveSlope, 0, o, warnings);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 2);  // the wave slope, then the bound
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings.back().find("exceeds 10 deg"), std::string::npos) << warnings.back();
}

}  // namespace
}  // namespace seasweep::engine
