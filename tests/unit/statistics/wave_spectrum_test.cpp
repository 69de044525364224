// Wave spectra and response moments against closed forms (docs/theory/operability.md §1-2).
#include "engine/statistics/wave_spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace seasweep::engine {
namespace {

constexpr double kGravity = 9.80665;
// The normalisation integral is Simpson's rule with 2 x 40000 intervals: far below this.
constexpr double kNormalisationTolerance = 1e-10;
// A unit |H|^2 over 0.05..200 rad/s for Tp 10 s misses about 1e-12 of m0 and, for m2 (tail ~ omega^-2),
// 1.2e-5 relative; the trapezoids on omega_p/400 add less than 1e-6.
constexpr double kM0Tolerance = 1e-6;
constexpr double kM2Tolerance = 3e-5;
constexpr double kRoundOff = 1e-12;
// Trapezoids of step omega_p/400 against Simpson's rule: the JONSWAP kink at omega_p limits them to O(h^2).
constexpr double kTrapezoidTolerance = 1e-4;

std::vector<double> frequencies(double lo, double hi, int n) {
  std::vector<double> w;
  for (int i = 0; i < n; ++i) w.push_back(lo + (hi - lo) * i / (n - 1));
  return w;
}

TEST(WaveSpectrum, JonswapWithGammaOneIsBretschneider) {
  EXPECT_NEAR(jonswap_normalisation(1.0), 1.0, kNormalisationTolerance);
  const SeaState b{SpectrumKind::bretschneider, 3.0, 9.0, 1.0}, j{SpectrumKind::jonswap, 3.0, 9.0, 1.0};
  for (double w : {0.3, 0.7, 1.2, 2.5}) EXPECT_NEAR(wave_spectrum(j, w), wave_spectrum(b, w), kRoundOff);
}

TEST(WaveSpectrum, BothSpectraHaveTheVarianceOfTheirSignificantHeight) {
  const auto omega = frequencies(0.05, 200.0, 400);
  for (SpectrumKind kind : {SpectrumKind::bretschneider, SpectrumKind::jonswap}) {
    const SeaState sea{kind, 4.0, 10.0, 3.3};
    const ResponseMoments m =
        response_moments({{omega, std::vector<double>(omega.size(), 1.0), 180.0, 1.0}}, sea, 0.0, kGravity);
    EXPECT_NEAR(m.m0 / (sea.hs * sea.hs / 16.0), 1.0, kM0Tolerance);
    EXPECT_NEAR(m.significant_amplitude(), sea.hs / 2.0, kM0Tolerance * sea.hs);
  }
}

TEST(WaveSpectrum, TheSecondMomentAtZeroSpeedIsTheBretschneiderClosedForm) {
  // m2 = Hs^2/16 wp^2 sqrt(5 pi / 4): int x^2 5 x^-5 exp(-5/4 x^-4) dx = (5/4)^(1/2) Gamma(1/2).
  const auto omega = frequencies(0.05, 200.0, 400);
  const SeaState sea{SpectrumKind::bretschneider, 4.0, 10.0, 1.0};
  const double wp = 2.0 * std::numbers::pi / sea.tp;
  const ResponseMoments m =
      response_moments({{omega, std::vector<double>(omega.size(), 1.0), 90.0, 1.0}}, sea, 5.0, kGravity);
  EXPECT_NEAR(m.m2e / (sea.hs * sea.hs / 16.0 * wp * wp * std::sqrt(5.0 * std::numbers::pi / 4.0)), 1.0,
              kM2Tolerance);
}

TEST(WaveSpectrum, FollowingSeasIntegrateThroughZeroEncounterFrequency) {
  // omega_e = omega - omega^2 V / g vanishes at the peak frequency, inside the range: m2_e is the
  // integral of omega_e^2 S over the absolute frequency, here against Simpson's rule on 2e5 intervals.
  const auto omega = frequencies(0.2, 3.0, 60);
  const SeaState sea{SpectrumKind::jonswap, 2.0, 6.0, 3.3};
  const double wp = 2.0 * std::numbers::pi / sea.tp, speed = kGravity / wp;
  const std::vector<DirectionalTransfer> unit{{omega, std::vector<double>(omega.size(), 1.0), 0.0, 1.0}};
  const ResponseMoments still = response_moments(unit, sea, 0.0, kGravity);
  const ResponseMoments moving = response_moments(unit, sea, speed, kGravity);
  EXPECT_NEAR(moving.m0, still.m0, kRoundOff);
  const int n = 200000;
  const double h = (3.0 - 0.2) / n;
  double simpson = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = 0.2 + i * h, we = w - w * w * speed / kGravity;
    simpson += (i == 0 || i == n ? 1.0 : i % 2 ? 4.0 : 2.0) * we * we * wave_spectrum(sea, w);
  }
  simpson *= h / 3.0;
  EXPECT_NEAR(moving.m2e / simpson, 1.0, kTrapezoidTolerance);
}

TEST(WaveSpectrum, SpreadingWeightsAreSymmetricAndSumToOne) {
  const auto dirs = spreading_directions(180.0, {0.0, 45.0, 90.0, 135.0, 180.0}, 1.0);
  ASSERT_EQ(dirs.size(), 5u);  // 90, 135, 180 and the images 225, 270
  double sum = 0.0;
  for (const auto& d : dirs) sum += d.weight;
  EXPECT_NEAR(sum, 1.0, kRoundOff);
  // cos^2 at 0 and 45 deg with equal cells: the weights are 1 : 1/2, and 0 at 90 deg.
  EXPECT_NEAR(dirs[2].weight, 0.5, kRoundOff);
  EXPECT_NEAR(dirs[1].weight, 0.25, kRoundOff);
  EXPECT_NEAR(dirs[3].weight, 0.25, kRoundOff);
  EXPECT_TRUE(dirs[3].mirrored);
  EXPECT_EQ(dirs[3].source_heading_deg, 135.0);
}

TEST(WaveSpectrum, LongCrestedSeasUseTheMeanHeadingAloneAndNeedItStored) {
  const auto one = spreading_directions(135.0, {90.0, 135.0, 180.0}, 0.0);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].weight, 1.0);
  EXPECT_TRUE(spreading_directions(150.0, {90.0, 135.0, 180.0}, 0.0).empty());
}

}  // namespace
}  // namespace seasweep::engine

namespace seasweep::engine {
namespace {

TEST(WaveSpectrum, MissingWavelengthsAreInterpolatedAcross) {
  // |H|^2 linear in omega: dropping an interior point changes nothing.
  const auto omega = frequencies(0.3, 2.0, 18);
  std::vector<double> line;
  for (double w : omega) line.push_back(0.5 + w);
  DirectionalTransfer gap{omega, line, 180.0, 1.0};
  gap.rao2[7] = std::nan("");
  EXPECT_EQ(drop_missing(gap), 1u);
  const SeaState sea{SpectrumKind::bretschneider, 2.0, 7.0, 1.0};
  const ResponseMoments full = response_moments({{omega, line, 180.0, 1.0}}, sea, 0.0, kGravity);
  const ResponseMoments dropped = response_moments({gap}, sea, 0.0, kGravity);
  EXPECT_NEAR(dropped.m0 / full.m0, 1.0, kTrapezoidTolerance);
}

}  // namespace
}  // namespace seasweep::engine
