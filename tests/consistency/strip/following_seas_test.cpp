// Following seas: omega_e passes through zero and changes sign (docs/theory/strip-theory.md §1).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/strip/exciting_forces.hpp"
#include "engine/strip/radiation_coefficients.hpp"
#include "tests/support/strip_fixture.hpp"

namespace seasweep::engine {
namespace {

constexpr double kFroude = 0.3;
// omega_e = omega_0 (1 - omega_0 V / g) vanishes at lambda/L = 2 pi Fn^2.
const double kZeroCrossing = 2.0 * std::numbers::pi * kFroude * kFroude;

TEST(FollowingSeas, FlagLowEncounterFrequenciesAndNeverReturnAnUnexplainedNan) {
  std::vector<double> ratios;
  for (double r = 0.3; r < 1.2; r += 0.05) ratios.push_back(r);
  ratios.push_back(kZeroCrossing);
  const test::SolvedHull h = test::wigley_case({}, 15, 9, {0.0, 30.0}, {kFroude}, ratios, 16);
  for (double mu : {0.0, 30.0}) {
    const ConditionResult r = solve_condition(h.prepared, {mu, kFroude, 50.0}, ratios);
    ASSERT_EQ(r.status, ConditionStatus::ok_with_warnings) << r.message;
    const double scale = std::sqrt(h.prepared.model.lpp / h.prepared.model.gravity);
    bool negative = false;
    for (std::size_t w = 0; w < ratios.size(); ++w) {
      const double omega_nd = std::abs(r.encounter_frequency[w]) * scale;
      negative = negative || r.encounter_frequency[w] < 0.0;
      EXPECT_EQ(r.low_encounter_frequency[w], omega_nd < kLowEncounterFrequency ? 1 : 0) << ratios[w];
      const bool nan = std::isnan(r.motion[w * 6 + 2].real());
      EXPECT_EQ(nan, omega_nd < kMinimumEncounterFrequency) << "lambda/L " << ratios[w];
      if (nan) {
        EXPECT_NE(r.message.find("is not computed (NaN)"), std::string::npos);
      } else {
        for (int j = 0; j < 6; ++j) EXPECT_TRUE(std::isfinite(std::abs(r.motion[w * 6 + j]))) << ratios[w];
      }
    }
    EXPECT_TRUE(negative) << "the matrix must reach omega_e < 0";
  }
}

// A motion Re{X e^{i w t}} at w < 0 is Re{conj(X) e^{i |w| t}}: the problem at omega_e < 0 (2-D
// potentials conjugated) must be the conjugate of the problem at |omega_e| with the incident wave
// conjugated (omega_0 -> -omega_0, k -> -k), term by term.
TEST(FollowingSeas, NegativeEncounterFrequencyIsTheConjugateOfThePositiveProblem) {
  const test::SolvedHull h = test::wigley_case({}, 15, 9, {0.0}, {kFroude}, {0.4}, 16);
  const double g = h.prepared.model.gravity, speed = kFroude * std::sqrt(g * h.prepared.model.lpp);
  IncidentWave wave;
  wave.wavenumber = 2.0 * std::numbers::pi / (0.4 * h.prepared.model.lpp);
  wave.wave_frequency = std::sqrt(g * wave.wavenumber);
  wave.kx = -wave.wavenumber * std::cos(0.5);
  wave.ky = -wave.wavenumber * std::sin(0.5);
  wave.encounter_frequency = wave.wave_frequency + wave.kx * speed;
  ASSERT_LT(wave.encounter_frequency, 0.0);
  const double omega = std::abs(wave.encounter_frequency);

  std::vector<SectionState> direct, conjugate;
  std::vector<SectionCoefficients> coefficients;
  for (std::size_t s = 0; s < h.prepared.table.section_count(); ++s) {
    direct.push_back(h.prepared.table.at(s, omega));
    conjugate.push_back(direct.back());
    conjugate.back().psi_sway = direct.back().psi_sway.conjugate();
    conjugate.back().psi_heave = direct.back().psi_heave.conjugate();
    conjugate.back().psi_roll = direct.back().psi_roll.conjugate();
    coefficients.push_back(direct.back().coefficients);
  }
  auto sections = [&](std::vector<SectionState>& states) {
    std::vector<StripWaveSection> out;
    for (std::size_t s = 0; s < states.size(); ++s) {
      out.push_back({h.prepared.model.spans[s], &h.prepared.table.panels(s), &states[s].psi_sway,
                     &states[s].psi_heave, &states[s].psi_roll});
    }
    return out;
  };
  const Matrix6cd t_negative =
      radiation_matrix({h.prepared.model.spans, coefficients, -omega, speed, std::nullopt, 0.0});
  const Matrix6cd t_positive =
      radiation_matrix({h.prepared.model.spans, coefficients, omega, speed, std::nullopt, 0.0});
  EXPECT_LT((t_negative - t_positive.conjugate()).norm(), 1e-12 * t_positive.norm());

  IncidentWave mirrored = wave;
  mirrored.wave_frequency = -wave.wave_frequency;
  mirrored.kx = -wave.kx;
  mirrored.ky = -wave.ky;
  mirrored.encounter_frequency = omega;
  const Vector6cd f_negative =
      wave_excitation({sections(conjugate), wave, 1025.0, g, speed, std::nullopt, 0.0}).total();
  const Vector6cd f_positive =
      wave_excitation({sections(direct), mirrored, 1025.0, g, speed, std::nullopt, 0.0}).total();
  EXPECT_LT((f_negative - f_positive.conjugate()).norm(), 1e-12 * f_positive.norm());
}

}  // namespace
}  // namespace seasweep::engine
