#include "io/config/hull_toml.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "io/errors.hpp"

namespace seasweep::io {
namespace {

const char* kMinimal = R"(schema = "seasweep-hull-1"
name = "tiny"
lpp_m = 10.0
beam_m = 2.0

[mass]
kind = "whole-ship"
mass_kg = 10250.0
zg_m = -0.2
roll_radius_m = 0.7
pitch_radius_m = 2.5
yaw_radius_m = 2.5

[[stations]]
x_from_fp_m = 0.0
[[stations]]
x_from_fp_m = 5.0
y_m = [1.0, 1.0, 0.0]
z_m = [0.0, -1.0, -1.0]
[[stations]]
x_from_fp_m = 10.0
)";

TEST(HullToml, ReadsAMinimalHullWithDefaults) {
  const engine::ShipModel m = read_hull_toml_text(kMinimal, "tiny.toml");
  EXPECT_EQ(m.hull.name(), "tiny");
  EXPECT_EQ(m.hull.water_density(), engine::kSeawaterDensity);
  EXPECT_EQ(m.hull.stations().size(), 3u);
  EXPECT_EQ(m.hull.stations()[1].kind, engine::SectionKind::surface_piercing);
  EXPECT_EQ(m.roll_damping.model, engine::RollDampingModel::none);
}

TEST(HullToml, EverySampleHullSurvivesAWriteReadRoundTrip) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SEASWEEP_SOURCE_DIR "/configs/hulls")) {
    if (entry.path().extension() != ".toml") continue;
    const LoadedShip a = load_hull_toml(entry.path().string());
    const LoadedShip b = load_hull_toml_text(write_hull_toml(a), "rewritten");
    EXPECT_TRUE(a == b) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 6);
}

std::string error_of(const std::string& text) {
  try {
    read_hull_toml_text(text, "bad.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(HullToml, ListsEveryProblemAtOnceWithLineNumbers) {
  std::string text = kMinimal;
  text.replace(text.find("beam_m = 2.0"), 12, "beam_m = \"wide\"");
  text.replace(text.find("mass_kg = 10250.0"), 17, "mass_kilo = 1.0");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("3 problems in bad.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.toml:4:10: beam_m: found a string; expected a number"), std::string::npos) << e;
  EXPECT_NE(e.find("mass.mass_kg: missing"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.toml:8:1: mass.mass_kilo: unknown key"), std::string::npos) << e;
}

TEST(HullToml, EndTermsNeedTheTransomAtTheLastSection) {
  // Three stations: one section, so the transom (Data Card Set 15 IXAST = NST-2) is section 1.
  const std::string with_options = std::string(kMinimal) + "\n[options]\nend_terms = true\n";
  EXPECT_EQ(read_hull_toml_text(with_options, "t.toml").options.transom_section, 1);  // omitted: the last
  EXPECT_EQ(read_hull_toml_text(with_options + "transom_section = 1\n", "t.toml").options.transom_section, 1);
  const std::string e = error_of(with_options + "transom_section = 0\n");
  EXPECT_NE(
      e.find(
          "bad.toml:25:19: options.transom_section: found 0; expected 1, the last section (end_terms = true; "
          "another section would count the stern twice)"),
      std::string::npos)
      << e;
}

TEST(HullToml, ReportsASyntaxErrorWithItsPosition) {
  EXPECT_NE(error_of("name = \n").find("bad.toml:1:"), std::string::npos);
}

TEST(HullToml, ReportsGeometryErrorsWithTheStation) {
  std::string text = kMinimal;
  text.replace(text.find("z_m = [0.0, -1.0, -1.0]"), 23, "z_m = [0.0, 1.0, -1.0]");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("station 2"), std::string::npos) << e;
  EXPECT_NE(e.find("z > 0"), std::string::npos) << e;
}

TEST(HullToml, RejectsMismatchedOffsetArrays) {
  std::string text = kMinimal;
  text.replace(text.find("z_m = [0.0, -1.0, -1.0]"), 23, "z_m = [0.0, -1.0]");
  EXPECT_NE(error_of(text).find("stations[1].z_m: has 2 values but y_m has 3"), std::string::npos);
}

std::string with(std::string text, const std::string& old, const std::string& replacement) {
  const auto at = text.find(old);
  EXPECT_NE(at, std::string::npos) << old;
  return text.replace(at, old.size(), replacement);
}

TEST(HullToml, RefusesControlCharactersInTheNameAndTitle) {
  for (const char* escaped : {"\\t", "\\n", "\\r", "\\u001b", "\\u0000"}) {
    const std::string e =
        error_of(with(kMinimal, "name = \"tiny\"", std::string("name = \"ti") + escaped + "ny\""));
    EXPECT_NE(e.find("bad.toml:2:8: name: holds"), std::string::npos) << escaped << ": " << e;
  }
  const std::string e = error_of(with(kMinimal, "name = \"tiny\"", "name = \"tiny\"\ntitle = \"a\\tb\""));
  EXPECT_NE(e.find("title: holds a tab (U+0009) at character 2"), std::string::npos) << e;
}

TEST(HullToml, RefusesANegativeMassWhenTheFileIsRead) {
  const std::string e = error_of(with(kMinimal, "mass_kg = 10250.0", "mass_kg = -10250.0"));
  EXPECT_NE(e.find("bad.toml: mass: total mass must be positive"), std::string::npos) << e;
}

TEST(HullToml, RefusesABeamThatContradictsTheOffsetsAndAnAbsurdMetacentricHeight) {
  EXPECT_NE(
      error_of(with(kMinimal, "beam_m = 2.0", "beam_m = 20.0")).find("BEAM 20 m contradicts the offsets"),
      std::string::npos);
  EXPECT_NE(error_of(with(kMinimal, "zg_m = -0.2", "zg_m = 1000000.0")).find("metacentric height"),
            std::string::npos);
}

TEST(HullToml, RefusesHeadingsOutsideZeroTo360) {
  const std::string e = error_of(std::string(kMinimal) + "\n[conditions]\nheadings_deg = [-90.0, 270.0]\n");
  EXPECT_NE(e.find("conditions.headings_deg: found -90.0; expected headings in [0, 360) degrees"),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find("found 270.0"), std::string::npos) << e;
}

}  // namespace
}  // namespace seasweep::io
