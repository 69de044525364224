// Added resistance of Journee's Wigley hulls in head waves against the measured peaks
// (tests/data/wigley/README.md; docs/validation.md, "Added resistance").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "engine/strip/added_resistance.hpp"
#include "tests/support/csv_table.hpp"
#include "tests/support/loads_fixture.hpp"
#include "tests/support/strip_fixture.hpp"

namespace seasweep::engine {
namespace {

struct Peak {
  std::string model;
  double fn = 0.0, measured = 0.0;
};

std::vector<Peak> measured_peaks() {
  const test::CsvTable table(SEASWEEP_SOURCE_DIR "/tests/data/wigley/wigley_journee1992_measured_values.csv");
  std::vector<Peak> out;
  for (const auto& row : table.rows()) {
    if (row.text("quantity") == "Raw_peak")
      out.push_back({row.text("model"), row.number("Fn"), row.number("value")});
  }
  return out;
}

test::WigleyParticulars particulars(const std::string& model) {
  test::WigleyParticulars w;
  w.alpha = (model == "I" || model == "II") ? 1.0 : 0.0;
  w.beam = (model == "II" || model == "IV") ? 0.6 : 0.3;
  return w;
}

// Strom-Tejsen, Yeh & Moran (1973) and Journee (1992) found the radiated-energy methods within
// about 20 % of measured peaks for slender hulls at moderate speed; the band applies there (B/L = 0.1,
// Fn 0.2). The wide hulls and Fn >= 0.3 are outside it (docs/validation.md, "Added resistance").
constexpr double kPeakTolerance = 0.20;

bool in_band(const Peak& p) { return (p.model == "I" || p.model == "III") && p.fn == 0.2; }

// At Fn 0.3 the radiated-energy method on strip-theory motions over-predicts these slender hulls: an
// independent Gerritsma-Beukelman implementation on the same hulls gives 1.9 (I) and 2.4 (III) times
// the measured peak (docs/validation.md, "Added resistance"). The band is that known accuracy: above
// the measurement and below 2.5 times it. Fn 0.4 is not asserted (the measured peaks fall with speed
// on Wigley I, a record the source calls noisy, where the method's rise).
constexpr double kHighSpeedOverPrediction = 2.5;

bool in_high_speed_band(const Peak& p) { return (p.model == "I" || p.model == "III") && p.fn == 0.3; }

std::vector<double> ratios() {
  std::vector<double> r;
  for (int i = 0; i <= 40; ++i) r.push_back(0.5 + 0.05 * i);
  return r;
}

TEST(WigleyAddedResistance, PeaksInHeadWavesOfTheSlenderHullsAtModerateSpeedAgreeWithJourneesMeasurements) {
  const std::vector<Peak> peaks = measured_peaks();
  ASSERT_EQ(peaks.size(), 9u) << "the Raw_peak rows of the data file";
  std::map<std::string, test::SolvedHull> hulls;
  std::map<std::pair<std::string, double>, double> computed;  // (model, Fn) -> peak
  for (const Peak& p : peaks) {
    if (!hulls.count(p.model))
      hulls.emplace(p.model,
                    test::wigley_case(particulars(p.model), 21, 9, {180.0}, {0.0, 0.2, 0.3, 0.4}, ratios()));
    const test::SolvedHull& h = hulls.at(p.model);
    const std::vector<double> drafts = sectional_mean_drafts(h.ship.hull);
    const std::vector<WavelengthState> states =
        test::solved_states(h.prepared, {180.0, p.fn, 50.0}, ratios());
    double peak = 0.0, at = 0.0;
    for (const WavelengthState& st : states) {
      const double r = gerritsma_beukelman(st, h.prepared.model, drafts).coefficient;
      if (r > peak) peak = r, at = st.wavelength_ratio;
    }
    std::printf("Wigley %s Fn %.1f: computed %.2f at lambda/L %.2f, measured %.1f, ratio %.2f\n",
                p.model.c_str(), p.fn, peak, at, p.measured, peak / p.measured);
    if (in_band(p)) {
      EXPECT_NEAR(peak / p.measured, 1.0, kPeakTolerance) << "Wigley " << p.model << " Fn " << p.fn;
    }
    if (in_high_speed_band(p)) {
      EXPECT_GT(peak / p.measured, 1.0) << "Wigley " << p.model << " Fn " << p.fn;
      EXPECT_LT(peak / p.measured, kHighSpeedOverPrediction) << "Wigley " << p.model << " Fn " << p.fn;
    }
    computed[{p.model, p.fn}] = peak;
  }
  // The method ranks the slender hulls as the tank does at Fn 0.2 and 0.3: Wigley I (U-shaped
  // sections, alpha = 1) above III.
  for (double fn : {0.2, 0.3}) EXPECT_GT(computed.at({"I", fn}), computed.at({"III", fn})) << "Fn " << fn;
  for (const Peak& p : peaks) {
    if (p.model == "I" && (p.fn == 0.2 || p.fn == 0.3)) {
      const auto iii = std::find_if(peaks.begin(), peaks.end(),
                                    [&](const Peak& q) { return q.model == "III" && q.fn == p.fn; });
      ASSERT_NE(iii, peaks.end());
      EXPECT_GT(p.measured, iii->measured) << "the measured ranking at Fn " << p.fn;
    }
  }
}

}  // namespace
}  // namespace seasweep::engine
