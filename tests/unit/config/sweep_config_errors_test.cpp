// Every ConfigError that read_sweep_config raises (io/config/sweep_config.cpp, docs/sweep-config.md):
// each bad config is refused with the file, the key and what was expected.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "io/config/sweep_config.hpp"
#include "io/errors.hpp"
#include "tests/store_fixture/store_test_support.hpp"

namespace seasweep::io {
namespace {

const std::string kSeries60 =
    SEASWEEP_SOURCE_DIR "/configs/hulls/series60-cb070.toml";  // whole-ship mass, no pressure sections
const std::string kBoxBarge =
    SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml";  // sectional mass, pressure sections

// The parts of a config, each replaceable by a bad one.
struct Parts {
  std::string sweep = "hulls = [\"" + kSeries60 + "\"]\n";
  std::string conditions =
      "headings_deg = [180.0]\nfroude_numbers = [0.0]\nwave_steepness = [50.0]\nwavelength_ratios = [1.0]\n";
  std::string rest;  // further tables, e.g. [numerics]
};

std::string write(const testing::TempDir& dir, const std::string& text) {
  const std::string path = dir.file("sweep.toml");
  std::ofstream(path) << text;
  return path;
}

std::string text_of(const Parts& p) {
  return "[sweep]\n" + p.sweep + "[conditions]\n" + p.conditions + p.rest;
}

// The message of the ConfigError that reading `text` raises; fails the test if none is raised.
std::string error_of(const std::string& text) {
  testing::TempDir dir;
  const std::string path = write(dir, text);
  try {
    read_sweep_config(path);
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << "the message names the file: " << m;
    return m;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

Parts with_sweep(const std::string& s) {
  Parts p;
  p.sweep = s;
  return p;
}
Parts with_conditions(const std::string& c) {
  Parts p;
  p.conditions = c;
  return p;
}
Parts with_rest(const std::string& r) {
  Parts p;
  p.rest = r;
  return p;
}
Parts with_condition(const std::string& key, const std::string& value) {
  Parts p;
  const std::size_t at = p.conditions.find(key + " = ");
  const std::size_t end = p.conditions.find('\n', at);
  p.conditions.replace(at, end - at, key + " = " + value);
  return p;
}

void expect_refused(const Parts& p, const std::string& fragment) {
  const std::string m = error_of(text_of(p));
  EXPECT_NE(m.find(fragment), std::string::npos) << "expected '" << fragment << "' in:\n" << m;
}

TEST(SweepConfigErrors, TheBaseConfigOfTheseTestsIsAccepted) {
  testing::TempDir dir;
  EXPECT_EQ(read_sweep_config(write(dir, text_of(Parts{}))).hulls.size(), 1u);
}

TEST(SweepConfigErrors, AMissingFileIsRefused) {
  EXPECT_THROW(read_sweep_config("/nonexistent/sweep.toml"), ConfigError);
}

TEST(SweepConfigErrors, TomlThatDoesNotParseIsRefused) {
  EXPECT_FALSE(error_of("[sweep\nhulls = 1\n").empty());
}

TEST(SweepConfigErrors, MissingSweepAndConditionsTablesAreRefused) {
  const std::string m = error_of("[outputs]\nmotions = true\n");
  EXPECT_NE(m.find("sweep: missing"), std::string::npos) << m;
  EXPECT_NE(m.find("conditions: missing"), std::string::npos) << m;
}

TEST(SweepConfigErrors, MissingOrEmptyHullsAreRefused) {
  expect_refused(with_sweep("name = \"x\"\n"), "sweep.hulls: missing or empty");
  expect_refused(with_sweep("hulls = []\n"), "sweep.hulls: missing or empty");
}

TEST(SweepConfigErrors, AHullPatternThatMatchesNoFileIsRefused) {
  expect_refused(with_sweep("hulls = [\"no-such-hull-*.toml\"]\n"), "'no-such-hull-*.toml' matches no file");
}

TEST(SweepConfigErrors, AHullFileThatDoesNotReadIsRefusedWithItsError) {
  testing::TempDir dir;
  const std::string bad = dir.file("bad.toml");
  std::ofstream(bad) << "[hull]\nname = 3\n";
  expect_refused(with_sweep("hulls = [\"" + bad + "\"]\n"), "hull file: ");
}

TEST(SweepConfigErrors, TheSameHullNameTwiceIsRefused) {
  expect_refused(with_sweep("hulls = [\"" + kSeries60 + "\", \"" + kSeries60 + "\"]\n"), "appears twice");
}

TEST(SweepConfigErrors, ANonPositiveWaterDensityIsRefused) {
  for (const char* d : {"0.0", "-1025.0"})
    expect_refused(with_sweep("hulls = [\"" + kSeries60 + "\"]\nwater_density_kg_m3 = " + d + "\n"),
                   "sweep.water_density_kg_m3: expected a density > 0");
}

TEST(SweepConfigErrors, UnknownKeysAreRefusedInEveryTable) {
  expect_refused(with_sweep("hulls = [\"" + kSeries60 + "\"]\nhull = 1\n"), "sweep.hull: unknown key");
  expect_refused(with_conditions(Parts{}.conditions + "speeds = [1.0]\n"), "conditions.speeds: unknown key");
  expect_refused(with_rest("[outputs]\nmotion = true\n"), "outputs.motion: unknown key");
  expect_refused(with_rest("[numerics]\nfrequencies = 3\n"), "numerics.frequencies: unknown key");
  expect_refused(with_rest("[extras]\nx = 1\n"), "extras: unknown key");
}

TEST(SweepConfigErrors, AValueOfTheWrongTypeIsRefused) {
  expect_refused(with_condition("headings_deg", "\"head seas\""), "conditions.headings_deg: found");
  expect_refused(with_condition("headings_deg", "[180.0, \"beam\"]"), "expected a number");
  expect_refused(with_rest("[outputs]\nloads = \"yes\"\n"), "outputs.loads: found");
  expect_refused(with_rest("[numerics]\nfrequency_count = 2.5\n"), "numerics.frequency_count: found");
}

TEST(SweepConfigErrors, MissingAndEmptyAxesAreRefused) {
  Parts p;
  p.conditions = "headings_deg = [180.0]\nfroude_numbers = [0.0]\nwave_steepness = [50.0]\n";
  expect_refused(p, "conditions.wavelength_ratios: missing");
  expect_refused(with_condition("headings_deg", "[]"), "conditions.headings_deg: is empty");
}

TEST(SweepConfigErrors, RepeatedAxisValuesAreRefused) {
  expect_refused(with_condition("headings_deg", "[180.0, 90.0, 180.0]"), "repeats 180");
}

TEST(SweepConfigErrors, NegativeFroudeNumbersAndNonPositiveSteepnessOrRatiosAreRefused) {
  expect_refused(with_condition("froude_numbers", "[-0.1]"), "expected Froude numbers >= 0");
  expect_refused(with_condition("wave_steepness", "[0.0]"),
                 "conditions.wave_steepness: found 0.0; expected values > 0");
  expect_refused(with_condition("wavelength_ratios", "[-1.0, 1.0]"),
                 "conditions.wavelength_ratios: found -1.0; expected values > 0");
}

TEST(SweepConfigErrors, BadRangeTablesAreRefused) {
  const std::string axis = "wavelength_ratios";
  expect_refused(with_condition(axis, "{ stop = 3.0, step = 0.5 }"), "start: missing");
  expect_refused(with_condition(axis, "{ start = 0.5, step = 0.5 }"), "stop: missing");
  expect_refused(with_condition(axis, "{ start = 0.5, stop = 3.0 }"), "give exactly one of step and count");
  expect_refused(with_condition(axis, "{ start = 0.5, stop = 3.0, step = 0.5, count = 6 }"),
                 "give exactly one of step and count");
  expect_refused(with_condition(axis, "{ start = 0.5, stop = 3.0, step = 0.0 }"),
                 "expected step > 0 and stop >= start");
  expect_refused(with_condition(axis, "{ start = 3.0, stop = 0.5, step = 0.5 }"),
                 "expected step > 0 and stop >= start");
  expect_refused(with_condition(axis, "{ start = 0.5, stop = 3.0, count = 0 }"), "expected count >= 2");
  expect_refused(with_condition(axis, "{ start = 0.5, stop = 3.0, count = 1 }"), "expected count >= 2");
  expect_refused(with_condition(axis, "{ start = 0.5, stop = 3.0, step = 0.5, by = 1 }"), "by: unknown key");
}

// Series 60 with SMP's Option 2 roll damping: B2, B3 for the file's Froude numbers 0 and 0.2 (Set 32).
std::string option2_hull(const testing::TempDir& dir) {
  std::ifstream in(kSeries60);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string none = "roll_damping = \"none\"";
  text.replace(text.find(none), none.size(), "roll_damping = \"smp-option2\"");
  text += "\n[viscous_roll_damping]\n";
  for (int fn = 0; fn < 2; ++fn)
    text += "[[viscous_roll_damping.totals_per_froude]]\nlinear_N_m_s = 1.0e6\nquadratic_N_m_s2 = 0.0\n";
  const std::string path = dir.file("series60-option2.toml");
  std::ofstream(path) << text;
  return path;
}

TEST(SweepConfigErrors, AnOption2HullAtAFroudeNumberNotInItsFileIsRefused) {
  testing::TempDir dir;
  const std::string hull = option2_hull(dir);
  Parts p;
  p.sweep = "hulls = [\"" + hull + "\"]\n";
  p.conditions =
      "headings_deg = [180.0]\nfroude_numbers = [0.2, 0.25]\nwave_steepness = [50.0]\nwavelength_ratios = "
      "[1.0]\n";
  const std::string m = error_of(text_of(p));
  EXPECT_NE(m.find(hull + ": hull '"), std::string::npos) << m;
  EXPECT_NE(m.find("Option 2"), std::string::npos) << m;
  EXPECT_NE(m.find("Fn = 0.0, 0.2"), std::string::npos) << m;
  EXPECT_NE(m.find("Froude number 0.25 is not one of them"), std::string::npos) << m;
  EXPECT_EQ(m.find("Froude number 0.2 is"), std::string::npos) << m;  // 0.2 is the file's own
  p.conditions =
      "headings_deg = [180.0]\nfroude_numbers = [0.2]\nwave_steepness = [50.0]\nwavelength_ratios = [1.0]\n";
  EXPECT_NO_THROW(read_sweep_config(write(dir, text_of(p))));
}

TEST(SweepConfigErrors, TheStripWavesOfTheRelativeMotionAreRefusedAtSpeed) {
  testing::TempDir dir;
  Parts p;
  p.conditions =
      "headings_deg = [180.0]\nfroude_numbers = [0.0, 0.2]\nwave_steepness = [50.0]\nwavelength_ratios = "
      "[1.0]\n";
  p.rest = "[model]\nrelative_motion_wave = \"incident_radiated_diffracted\"\n";
  const std::string m = error_of(text_of(p));
  EXPECT_NE(m.find("relative_motion_wave = \"incident_radiated_diffracted\" is available at Fn 0 only"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("Froude number 0.2 is not 0"), std::string::npos) << m;
  EXPECT_EQ(m.find("Froude number 0 is"), std::string::npos) << m;
  p.conditions =
      "headings_deg = [180.0]\nfroude_numbers = [0.0]\nwave_steepness = [50.0]\nwavelength_ratios = [1.0]\n";
  EXPECT_NO_THROW(read_sweep_config(write(dir, text_of(p))));
}

TEST(SweepConfigErrors, SwitchingMotionsOffIsRefused) {
  expect_refused(with_rest("[outputs]\nmotions = false\n"), "outputs.motions: motions are always computed");
}

TEST(SweepConfigErrors, LoadsWithoutSectionalMassAndPressuresWithoutSectionsAreRefused) {
  expect_refused(with_rest("[outputs]\nloads = true\n"), "outputs.loads needs sectional mass data");
  expect_refused(with_rest("[outputs]\npressures = true\n"),
                 "outputs.pressures needs the sections to evaluate");
  Parts barge = with_rest("[outputs]\nloads = true\npressures = true\n");
  barge.sweep = "hulls = [\"" + kBoxBarge + "\"]\n";
  testing::TempDir dir;
  EXPECT_NO_THROW(read_sweep_config(write(dir, text_of(barge)))) << "the box barge has both";
}

TEST(SweepConfigErrors, NumericsOutOfRangeAreRefused) {
  const struct {
    const char* line;
    const char* fragment;
  } cases[] = {
      {"panels_per_segment = -1", "expected 0 (automatic) to 64"},
      {"panels_per_segment = 65", "expected 0 (automatic) to 64"},
      {"frequency_count = 3", "numerics.frequency_count: found 3; expected 4 to 1000"},
      {"irregular_frequencies = \"ignore\"", "numerics.irregular_frequencies: found 'ignore'"},
      {"roll_linearisation = \"linear\"", "numerics.roll_linearisation: found 'linear'"},
      {"roll_tolerance_deg = 0.0", "numerics.roll_tolerance_deg: expected a tolerance > 0"},
      {"roll_max_iterations = 0", "numerics.roll_max_iterations: expected at least 1"},
      {"low_encounter_frequency = 0.0", "numerics.low_encounter_frequency: expected a threshold > 0"},
  };
  for (const auto& c : cases)
    expect_refused(with_rest(std::string("[numerics]\n") + c.line + "\n"), c.fragment);
}

TEST(SweepConfigErrors, EveryProblemIsListedInOneError) {
  Parts p = with_rest("[numerics]\nfrequency_count = 3\nroll_max_iterations = 0\n");
  p.conditions =
      "headings_deg = [180.0]\nfroude_numbers = [-0.2]\nwave_steepness = [50.0]\nwavelength_ratios = [1.0]\n";
  const std::string m = error_of(text_of(p));
  EXPECT_NE(m.find("3 problems in "), std::string::npos) << m;
  EXPECT_NE(m.find("frequency_count"), std::string::npos) << m;
  EXPECT_NE(m.find("roll_max_iterations"), std::string::npos) << m;
  EXPECT_NE(m.find("froude_numbers"), std::string::npos) << m;
}

}  // namespace
}  // namespace seasweep::io
