// Wigley I and III in head seas against Journee's (1992) tank measurements (tests/data/wigley/).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/csv_table.hpp"
#include "tests/support/strip_fixture.hpp"

namespace seasweep::engine {
namespace {

// Acceptance bands (docs/validation.md): strip theory's heave is good to ~10 % away from
// resonance; near it (Fn 0.3, lambda/L <= 1.5) the damping, which strip theory gets least well
// at speed, sets the peak, and ~15 % is the accepted agreement for these hulls.
constexpr double kHeaveBand = 0.10;
constexpr double kHeaveResonanceBand = 0.15;
constexpr double kPitchBand = 0.15;

struct Measurement {
  std::string model;
  double fn, ratio, value;
  std::string quantity;
};

std::vector<Measurement> measurements() {
  const test::CsvTable table(SEASWEEP_SOURCE_DIR "/tests/data/wigley/wigley_journee1992_measured_values.csv");
  std::vector<Measurement> out;
  for (const auto& row : table.rows()) {
    const std::string& quantity = row.text("quantity");
    if (row.text("x_name") != "lambda_over_L" || (quantity != "heave_rao" && quantity != "pitch_rao_2pi"))
      continue;
    out.push_back({row.text("model"), row.number("Fn"), row.number("x"), row.number("value"), quantity});
  }
  return out;
}

// Wigley I and III (L/B = 10) as issue #4 asks; the beamier IV (L/B = 5) is reported in
// docs/validation.md, where its pitch falls 18-25 % below the tank, outside strip theory's
// slender-body range.
TEST(WigleyHeadSeas, HeaveAndPitchOfWigleyIAndIIIAgreeWithJourneesMeasurements) {
  const auto data = measurements();
  ASSERT_GE(data.size(), 14u);
  for (const std::string model : {"I", "III"}) {
    std::vector<double> ratios, fns;
    for (const Measurement& m : data) {
      if (m.model != model) continue;
      ratios.push_back(m.ratio);
      if (std::find(fns.begin(), fns.end(), m.fn) == fns.end()) fns.push_back(m.fn);
    }
    if (ratios.empty()) continue;
    test::WigleyParticulars w;
    w.alpha = (model == "I" || model == "II") ? 1.0 : 0.0;
    w.beam = (model == "II" || model == "IV") ? 0.6 : 0.3;
    const test::SolvedHull h = test::wigley_case(w, 41, 17, {180.0}, fns, ratios, 30);
    for (const Measurement& m : data) {
      if (m.model != model) continue;
      const ConditionResult r = solve_condition(h.prepared, {180.0, m.fn, 50.0}, {m.ratio});
      ASSERT_EQ(r.status, ConditionStatus::ok) << r.message;
      const bool heave = m.quantity == "heave_rao";
      const double computed = std::abs(r.motion[heave ? 2 : 4]);
      const double measured = heave ? m.value : m.value * m.ratio;  // 2 pi zeta_a / L -> k zeta_a
      const double band =
          heave ? (m.fn >= 0.3 && m.ratio <= 1.5 ? kHeaveResonanceBand : kHeaveBand) : kPitchBand;
      std::printf("Wigley %-3s Fn %.1f lambda/L %.3f %-5s computed %.3f measured %.3f (%+.1f %%)\n",
                  model.c_str(), m.fn, m.ratio, heave ? "heave" : "pitch", computed, measured,
                  100.0 * (computed / measured - 1.0));
      EXPECT_NEAR(computed, measured, band * measured)
          << "Wigley " << model << " Fn " << m.fn << " lambda/L " << m.ratio;
    }
  }
}

}  // namespace
}  // namespace seasweep::engine
