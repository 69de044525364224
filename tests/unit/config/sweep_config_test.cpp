#include "io/config/sweep_config.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "io/errors.hpp"
#include "tests/store_fixture/store_test_support.hpp"

namespace seasweep::io {
namespace {

const std::string kHull = SEASWEEP_SOURCE_DIR "/configs/hulls/wigley-1.toml";

// A valid config with `sweep_extra` added to [sweep] and `ratios` as the wavelength axis.
std::string config_text(const std::string& sweep_extra, const std::string& ratios = "[0.5, 1.0]",
                        const std::string& headings = "[180.0]", const std::string& numerics = "") {
  return "[sweep]\nhulls = [\"" + kHull + "\"]\n" + sweep_extra +
         "\n[conditions]\nheadings_deg = " + headings +
         "\nfroude_numbers = [0.2]\nwave_steepness = [50.0]\nwavelength_ratios = " + ratios + "\n" +
         (numerics.empty() ? "" : "\n[numerics]\n" + numerics + "\n");
}

// The ConfigError a config gives, or "" when it is read.
std::string error_of(const std::string& text) {
  testing::TempDir dir;
  const std::string path = dir.file("sweep.toml");
  std::ofstream(path) << text;
  try {
    read_sweep_config(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool says(const std::string& message, const std::string& part) {
  return message.find(part) != std::string::npos;
}

TEST(SweepConfigCheck, AcceptsTheValidBaseConfig) { EXPECT_EQ(error_of(config_text("")), ""); }

TEST(SweepConfigCheck, RefusesAnEmptyStoreSoThatNoRunComputesWithoutStoring) {
  const std::string e = error_of(config_text("store = \"\""));
  EXPECT_TRUE(says(e, "sweep.store: is empty")) << e;
}

TEST(SweepConfigCheck, RefusesASweepNameThatIsNotAPlainFileName) {
  for (const char* name : {"../../x", "a/b", "..", "a\\\\b", "tab\\there"}) {
    const std::string e = error_of(config_text(std::string("name = \"") + name + "\""));
    EXPECT_TRUE(says(e, "sweep.name:") && says(e, "is not a plain file name")) << name << ": " << e;
  }
  EXPECT_EQ(error_of(config_text("name = \"series60.v2\"")), "");
}

TEST(SweepConfigCheck, RefusesARangeWhoseCountOrStepGivesTooManyValuesBeforeMakingThem) {
  for (const char* range :
       {"{ start = 0.5, stop = 3.0, count = 1000000000000 }", "{ start = 0.5, stop = 3.0, step = 1e-9 }",
        "{ start = 0.5, stop = 3.0, step = 1e-300 }"}) {
    const std::string e = error_of(config_text("", range));
    EXPECT_TRUE(says(e, "conditions.wavelength_ratios.") && says(e, "at most 10000 values per axis"))
        << range << ": " << e;
  }
  EXPECT_EQ(error_of(config_text("", "{ start = 0.5, stop = 3.0, count = 10000 }")), "");
}

TEST(SweepConfigCheck, RefusesAListOfMoreThanTheAxisLimit) {
  std::string ratios = "[";
  for (int i = 0; i < 10001; ++i) ratios += (i ? ", " : "") + std::to_string(0.5 + i * 1e-4);
  const std::string e = error_of(config_text("", ratios + "]"));
  EXPECT_TRUE(says(e, "has 10001 values")) << e.substr(0, 300);
}

TEST(SweepConfigCheck, BoundsTheFrequencyCountAndPanels) {
  std::string e = error_of(config_text("", "[1.0]", "[180.0]", "frequency_count = 100000000"));
  EXPECT_TRUE(says(e, "numerics.frequency_count: found 100000000; expected 4 to 1000")) << e;
  e = error_of(config_text("", "[1.0]", "[180.0]", "panels_per_segment = 3000"));
  EXPECT_TRUE(says(e, "numerics.panels_per_segment: found 3000; expected 0 (automatic) to 64")) << e;
}

TEST(SweepConfigCheck, RefusesHeadingsOutsideZeroTo360) {
  for (const char* h : {"[-90.0]", "[360.0]", "[400.0]"}) {
    const std::string e = error_of(config_text("", "[1.0]", h));
    EXPECT_TRUE(says(e, "conditions.headings_deg: found") && says(e, "expected headings in [0, 360)"))
        << h << ": " << e;
  }
  EXPECT_EQ(error_of(config_text("", "[1.0]", "[0.0, 270.0, 359.5]")), "");
}

}  // namespace
}  // namespace seasweep::io
