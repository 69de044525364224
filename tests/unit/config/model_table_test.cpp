// The [model] table of the hull TOML and the sweep config (docs/theory/model-switches.md).
#include "io/config/model_table.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "io/config/hull_toml.hpp"
#include "io/config/sweep_config.hpp"
#include "io/errors.hpp"
#include "io/store/schema.hpp"

namespace seasweep::io {
namespace {

namespace fs = std::filesystem;

std::string box_barge_text() { return read_text_file(SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml"); }

// A TOML hull's ship with no report options or THMD: the model alone.
LoadedShip loaded(const engine::ShipModel& m) { return {m, UnitSystem::si, {}, {}}; }

std::string with_model_table(const std::string& table) { return box_barge_text() + "\n[model]\n" + table; }

std::string error_of(const std::string& text) {
  try {
    read_hull_toml_text(text, "bad.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelTable, AHullWithoutOneGetsTheDefaults) {
  const engine::ShipModel m = read_hull_toml_text(box_barge_text(), "box.toml");
  EXPECT_TRUE(m.model == engine::ModelOptions{});
  EXPECT_FALSE(m.model.surge_pressure_pitch_moment);  // STF70 eq. 19
  EXPECT_FALSE(m.model.pitch_restoring_volume_term);  // STF70 eq. 17
  EXPECT_EQ(m.model.radii_of_gyration_axis, engine::RadiiOfGyrationAxis::centre_of_gravity);
  EXPECT_EQ(m.model.surge, engine::SurgeModel::strip_pressure);  // the manual's eq. 8
}

TEST(ModelTable, TheSurgeSwitchIsReadWrittenAndChecked) {
  const engine::ShipModel m =
      read_hull_toml_text(with_model_table("surge = \"soding_uncoupled\"\n"), "box.toml");
  EXPECT_EQ(m.model.surge, engine::SurgeModel::soding_uncoupled);
  EXPECT_TRUE(read_hull_toml_text(write_hull_toml(loaded(m)), "rewritten") == m);
  const std::string e = error_of(with_model_table("surge = \"manual\"\n"));
  EXPECT_NE(e.find("model.surge: found 'manual'; expected \"strip_pressure\" or \"soding_uncoupled\""),
            std::string::npos)
      << e;
}

TEST(ModelTable, TheRelativeMotionWaveSwitchIsReadWrittenAndChecked) {
  EXPECT_EQ(engine::ModelOptions{}.relative_motion_wave, engine::RelativeMotionWave::incident);
  const engine::ShipModel m = read_hull_toml_text(
      with_model_table("relative_motion_wave = \"incident_radiated_diffracted\"\n"), "box.toml");
  EXPECT_EQ(m.model.relative_motion_wave, engine::RelativeMotionWave::incident_radiated_diffracted);
  EXPECT_TRUE(read_hull_toml_text(write_hull_toml(loaded(m)), "rewritten") == m);
  const std::string e = error_of(with_model_table("relative_motion_wave = \"total\"\n"));
  EXPECT_NE(e.find("model.relative_motion_wave: found 'total'; expected \"incident\" or "
                   "\"incident_radiated_diffracted\""),
            std::string::npos)
      << e;
}

TEST(ModelTable, SetsEverySwitchOfAHullAndSurvivesARoundTrip) {
  const engine::ShipModel m = read_hull_toml_text(
      with_model_table("surge_pressure_pitch_moment = true\npitch_restoring_volume_term = true\n"
                       "radii_of_gyration_axis = \"origin\"\n"),
      "box.toml");
  EXPECT_TRUE(m.model.surge_pressure_pitch_moment);
  EXPECT_TRUE(m.model.pitch_restoring_volume_term);
  EXPECT_EQ(m.model.radii_of_gyration_axis, engine::RadiiOfGyrationAxis::origin);
  EXPECT_TRUE(read_hull_toml_text(write_hull_toml(loaded(m)), "rewritten") == m);
}

TEST(ModelTable, TheStripEndsSwitchShapesTheHullsEndStripsAndTheLoadSwitchIsRead) {
  const engine::ShipModel mid = read_hull_toml_text(box_barge_text(), "box.toml");
  const engine::ShipModel ends = read_hull_toml_text(
      with_model_table("strip_ends = \"extreme_stations\"\ndiffraction_speed_terms = \"none\"\n"),
      "box.toml");
  EXPECT_EQ(mid.hull.strip_ends(), engine::StripEnds::midpoints);
  EXPECT_EQ(ends.model.strip_ends, engine::StripEnds::extreme_stations);
  EXPECT_EQ(ends.model.diffraction_speed_terms, engine::DiffractionSpeedTerms::none);
  // The hull carries the switch, so the strip model and the loads cannot disagree about the ends.
  EXPECT_EQ(ends.hull.strip_ends(), engine::StripEnds::extreme_stations);
  EXPECT_DOUBLE_EQ(ends.hull.strips().front().begin_from_fp, ends.hull.stations().front().x_from_fp);
  EXPECT_GT(mid.hull.strips().front().begin_from_fp, mid.hull.stations().front().x_from_fp);
  EXPECT_TRUE(read_hull_toml_text(write_hull_toml(loaded(ends)), "rewritten") == ends);
  const std::string e =
      error_of(with_model_table("strip_ends = \"ends\"\ndiffraction_speed_terms = \"omega\"\n"));
  EXPECT_NE(e.find("model.strip_ends: found 'ends'; expected \"midpoints\" or \"extreme_stations\""),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("model.diffraction_speed_terms: found 'omega'; expected \"stf\" or \"none\""),
            std::string::npos)
      << e;
}

TEST(ModelTable, NamesTheFileLineKeyValueAndWhatWasExpected) {
  const std::string e = error_of(with_model_table(
      "surge_pressure_pitch_moment = 1\nradii_of_gyration_axis = \"keel\"\npitch_restoring = true\n"));
  EXPECT_NE(e.find("3 problems in bad.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("model.surge_pressure_pitch_moment: found an integer; expected true or false"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("model.radii_of_gyration_axis: found 'keel'; expected \"cg\" or \"origin\""),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("model.pitch_restoring: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.toml:"), std::string::npos) << e;
}

class SweepModelTable : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("seasweep-model-table-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "box.toml") << with_model_table(
        "pitch_restoring_volume_term = true\nradii_of_gyration_axis = \"origin\"\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write_config(const std::string& model_table) {
    const fs::path p = dir_ / "sweep.toml";
    std::ofstream(p)
        << "[sweep]\nhulls = [\"box.toml\"]\n\n[conditions]\nheadings_deg = [180.0]\nfroude_numbers = [0.0]\n"
           "wave_steepness = [50.0]\nwavelength_ratios = [1.0]\n"
        << model_table;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(SweepModelTable, OverridesTheHullFileKeyByKey) {
  const SweepConfig c = read_sweep_config(write_config("\n[model]\npitch_restoring_volume_term = false\n"));
  const std::vector<engine::ShipModel> ships = sweep_ships(c);
  ASSERT_EQ(ships.size(), 1u);
  EXPECT_FALSE(ships[0].model.pitch_restoring_volume_term);  // the sweep's key wins
  EXPECT_EQ(ships[0].model.radii_of_gyration_axis, engine::RadiiOfGyrationAxis::origin);  // the hull's stays
  EXPECT_FALSE(ships[0].model.surge_pressure_pitch_moment);  // neither: the default
}

TEST_F(SweepModelTable, IsOptionalAndValidatedLikeTheHullFile) {
  const SweepConfig c = read_sweep_config(write_config(""));
  EXPECT_TRUE(sweep_ships(c)[0].model.pitch_restoring_volume_term);
  try {
    read_sweep_config(write_config("\n[model]\nradii_of_gyration_axis = 3\n"));
    FAIL() << "a number is not an axis";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.toml:11:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("model.radii_of_gyration_axis: found an integer; expected a string"),
              std::string::npos)
        << e.what();
  }
}

TEST(ModelTable, EverySwitchIsAHullAttributeOfTheStore) {
  engine::ShipModel m = read_hull_toml_text(box_barge_text(), "box.toml");
  m.model.surge_pressure_pitch_moment = true;
  m.model.radii_of_gyration_axis = engine::RadiiOfGyrationAxis::origin;
  const engine::Hydrostatics hs = engine::compute_hydrostatics(m.hull, m.mass, m.model);
  std::map<std::string, double> a;
  for (const NumericAttribute& n : hull_attributes(m.hull, hs, m.model)) a[n.name] = n.value;
  EXPECT_EQ(a.at("model_surge_pressure_pitch_moment"), 1.0);
  EXPECT_EQ(a.at("model_pitch_restoring_volume_term"), 0.0);
  EXPECT_EQ(a.at("model_radii_of_gyration_about_origin"), 1.0);
  EXPECT_EQ(a.at("model_surge_soding_uncoupled"), 0.0);
}

}  // namespace
}  // namespace seasweep::io
