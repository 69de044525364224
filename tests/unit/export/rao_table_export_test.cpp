#include "io/export/rao_table_export.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <set>
#include <sstream>

#include "io/errors.hpp"
#include "io/export/export_support.hpp"
#include "tests/unit/export/export_test_store.hpp"

namespace seasweep::io {
namespace {

// Tables print 7 significant digits (%12.6e) and phases to 1e-3 deg.
constexpr double kTableRelativeTolerance = 1e-6;
constexpr double kPhaseTolerance = 1e-3;

struct Table {
  double direction = 0.0;
  std::vector<std::vector<double>> rows;
};

std::vector<Table> tables_of(const std::string& text) {
  std::vector<Table> tables;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# direction ", 0) == 0) {
      tables.push_back({std::stod(line.substr(12)), {}});
    } else if (!line.empty() && line[0] != '#' && line.find("WP") == std::string::npos) {
      std::istringstream fields(line);
      std::vector<double> row;
      double x = 0.0;
      while (fields >> x) row.push_back(x);
      tables.back().rows.push_back(row);
    }
  }
  return tables;
}

class RaoTableTest : public ::testing::Test {
 protected:
  testing::TempDir dir;
  std::string path = testing::write_export_test_store(dir, testing::export_test_spec());
  std::vector<std::string> notes;
  std::vector<RaoTableFile> make(RaoTableOptions options = {}) {
    const StoreReader reader(path);
    return make_rao_tables(reader, path, options, notes);
  }
};

TEST_F(RaoTableTest, WritesAFilePerFroudeNumberAndSteepnessWithATablePerHeading) {
  const std::vector<RaoTableFile> files = make();
  // (Fn, steepness): (0, 50) two headings, (0, 100) one (90 pending), (0.2, 50) two, (0.2, 100)
  // one (90 failed).
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0].file_name, "box_barge_Fn0_steepness50.txt");
  EXPECT_EQ(files[0].tables, 2u);
  EXPECT_EQ(files[1].tables, 1u);
  EXPECT_EQ(files[3].file_name, "box_barge_Fn0.2_steepness100.txt");
  EXPECT_EQ(files[3].tables, 1u);
  EXPECT_EQ(notes.size(), 2u);
  EXPECT_NE(files[0].text.find(std::string(kRaoTableColumns) + "\n"), std::string::npos);
  const std::vector<Table> t = tables_of(files[0].text);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].direction, 180.0);
  EXPECT_EQ(t[0].rows.size(), 3u);
  EXPECT_EQ(t[0].rows[0].size(), 13u);
  EXPECT_LT(t[0].rows[0][0], t[0].rows[2][0]);  // ascending period
}

TEST(RaoTable, LeavesOutAConditionWhoseRollIterationDidNotConvergeAndSaysSo) {
  testing::TempDir dir;
  const std::string path =
      testing::write_export_test_store(dir, testing::export_test_spec(), "roll.h5", true);
  const StoreReader reader(path);
  std::vector<std::string> notes;
  const std::vector<RaoTableFile> files = make_rao_tables(reader, path, {}, notes);
  ASSERT_EQ(files[0].file_name, "box_barge_Fn0_steepness50.txt");
  EXPECT_EQ(files[0].tables, 1u);  // heading 180 only
  EXPECT_EQ(tables_of(files[0].text).at(0).direction, 180.0);
  bool named = false;
  for (const std::string& n : notes)
    named |= n.find("heading 90") != std::string::npos && n.find("roll_not_converged") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST_F(RaoTableTest, GivesRotationsInDegreesPerMetreInForwardPortAxesWithPhaseLags) {
  const std::vector<RaoTableFile> files = make({"box barge", 50.0, 0.0});
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].froude_number, 0.0);
  const std::vector<Table> t = tables_of(files[0].text);
  const std::vector<double> ratios = {0.5, 1.0, 2.0};
  for (std::size_t w = 0; w < 3; ++w) {
    const std::vector<double>& row = t[1].rows[w];  // heading 90 (condition id 4), shortest period first
    const double k = 2.0 * std::numbers::pi / (ratios[w] * testing::kTestLpp);
    for (int j = 0; j < 6; ++j) {
      const double to_deg = j < 3 ? 1.0 : k * 180.0 / std::numbers::pi;
      const std::complex<double> x = kForwardPortSign[j] * to_deg * testing::test_motion(4, w, j);
      EXPECT_NEAR(row[1 + 2 * j], std::abs(x), kTableRelativeTolerance * std::abs(x)) << j;
      EXPECT_NEAR(row[2 + 2 * j], phase_lag_deg(x), kPhaseTolerance) << j;
    }
  }
}

TEST(RaoTable, NamesFilesApartForFroudeNumbersThatPrintAlikeInShortForm) {
  testing::TempDir dir;
  // "%g" prints both as 0.1; the file names use the shortest exact form.
  const std::string path =
      testing::write_export_test_store(dir, testing::export_test_spec(true, {0.1, 0.1000001}));
  std::vector<std::string> notes;
  const std::vector<RaoTableFile> files = make_rao_tables(StoreReader(path), path, {}, notes);
  ASSERT_EQ(files.size(), 4u);
  std::set<std::string> names;
  for (const RaoTableFile& f : files) names.insert(f.file_name);
  EXPECT_EQ(names.size(), files.size());
  EXPECT_TRUE(names.count("box_barge_Fn0.1_steepness50.txt"));
  EXPECT_TRUE(names.count("box_barge_Fn0.1000001_steepness50.txt"));
}

TEST(RaoTable, RefusesASelectionWithoutDataNamingTheStore) {
  testing::TempDir dir;
  const StoreSpec spec = testing::export_test_spec();
  const std::string path = dir.file("empty.h5");
  StoreWriter::create(path, spec).close();
  const StoreReader reader(path);
  std::vector<std::string> notes;
  EXPECT_THROW(
      {
        try {
          make_rao_tables(reader, path, {}, notes);
        } catch (const StoreError& e) {
          EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
          throw;
        }
      },
      StoreError);
}

TEST(ExportPhase, IsALagInTheHalfOpenRangeAndZeroForAZeroAmplitude) {
  EXPECT_DOUBLE_EQ(phase_lag_deg({0.0, 1.0}), -90.0);
  EXPECT_DOUBLE_EQ(phase_lead_deg({0.0, 1.0}), 90.0);
  EXPECT_DOUBLE_EQ(phase_lag_deg({-1.0, 0.0}), 180.0);
  EXPECT_DOUBLE_EQ(phase_lag_deg({-1.0, -0.0}), 180.0);
  EXPECT_DOUBLE_EQ(phase_lead_deg({-1.0, -0.0}), 180.0);
  EXPECT_EQ(phase_lag_deg({0.0, 0.0}), 0.0);
  EXPECT_TRUE(std::isnan(phase_lag_deg({std::nan(""), 0.0})));
}

}  // namespace
}  // namespace seasweep::io
