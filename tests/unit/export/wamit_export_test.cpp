#include "io/export/wamit_export.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <sstream>

#include "io/errors.hpp"
#include "tests/unit/export/export_test_store.hpp"

namespace seasweep::io {
namespace {

using testing::kTestDensity;
using testing::kTestGravity;

// The files carry 10 significant digits.
constexpr double kFileRelativeTolerance = 1e-9;
constexpr double kSign[6] = {-1, -1, 1, -1, -1, 1};  // T = diag(-1, -1, 1, -1, -1, 1)

std::vector<std::vector<double>> rows_of(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::vector<double> row;
    double x = 0.0;
    while (fields >> x) row.push_back(x);
    EXPECT_TRUE(fields.eof()) << "not a number in: " << line;
    rows.push_back(row);
  }
  return rows;
}

double omega_of(std::size_t w) {
  const double ratios[] = {0.5, 1.0, 2.0};
  return std::sqrt(kTestGravity * 2.0 * std::numbers::pi / (ratios[w] * testing::kTestLpp));
}

class WamitExportTest : public ::testing::Test {
 protected:
  testing::TempDir dir;
  std::string path = testing::write_export_test_store(dir, testing::export_test_spec());
  std::vector<std::string> notes;
  WamitFileSet files(WamitExportOptions options = {}) {
    const StoreReader reader(path);
    std::vector<WamitFileSet> sets = make_wamit_files(reader, path, options, notes);
    EXPECT_EQ(sets.size(), 1u);
    return sets.at(0);
  }
};

TEST_F(WamitExportTest, NormalisesAddedMassAndDampingWithUlenOne) {
  const WamitFileSet f = files();
  EXPECT_EQ(f.stem, "box_barge");
  EXPECT_EQ(f.periods, 3u);
  const auto rows = rows_of(f.added_mass_damping);
  ASSERT_EQ(rows.size(), 3u * 36u);
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 5u);
    const std::size_t w = r[0] > 2.0 * std::numbers::pi / omega_of(1) * 1.0001
                              ? 2
                              : (r[0] < 2.0 * std::numbers::pi / omega_of(1) * 0.9999 ? 0 : 1);
    const int i = static_cast<int>(r[1]) - 1, j = static_cast<int>(r[2]) - 1;
    const double sign = kSign[i] * kSign[j];
    EXPECT_NEAR(r[0], 2.0 * std::numbers::pi / omega_of(w), 1e-7 * r[0]);
    const double a = sign * testing::test_added_mass(w, i, j) / kTestDensity;
    const double b = sign * testing::test_damping(w, i, j) / (kTestDensity * omega_of(w));
    EXPECT_NEAR(r[3], a, kFileRelativeTolerance * std::abs(a)) << i << j;
    EXPECT_NEAR(r[4], b, kFileRelativeTolerance * std::abs(b)) << i << j;
  }
}

TEST_F(WamitExportTest, ChangesTheSignOfPairsWithExactlyOneIndexInHeaveOrYaw) {
  const auto rows = rows_of(files().added_mass_damping);
  // The first period's Abar(i, j), 1-based; every stored A(i, j) is positive.
  auto a = [&](int i, int j) { return rows.at(static_cast<std::size_t>((i - 1) * 6 + (j - 1)))[3]; };
  EXPECT_LT(a(3, 5), 0.0);  // heave-pitch: sign changed
  EXPECT_LT(a(2, 6), 0.0);  // sway-yaw
  EXPECT_GT(a(1, 5), 0.0);  // surge-pitch: both change, kept
  EXPECT_GT(a(2, 4), 0.0);  // sway-roll: kept
  EXPECT_GT(a(3, 3), 0.0);
}

TEST_F(WamitExportTest, OrdersRowsByDescendingPeriodThenAscendingHeadingThenMode) {
  const auto rows = rows_of(files().excitation);
  ASSERT_EQ(rows.size(), 3u * 2u * 6u);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const auto& a = rows[k - 1];
    const auto& b = rows[k];
    const bool ordered = a[0] > b[0] || (a[0] == b[0] && (a[1] < b[1] || (a[1] == b[1] && a[2] < b[2])));
    EXPECT_TRUE(ordered) << "row " << k;
  }
  EXPECT_EQ(rows[0][1], 90.0);  // beta = mu
  EXPECT_EQ(rows[6][1], 180.0);
}

TEST_F(WamitExportTest, WritesExcitationOverRhoGWithThePhaseAsALead) {
  const auto rows = rows_of(files().excitation);
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 7u);
    const std::size_t heading = r[1] == 180.0 ? 0 : 1;
    const std::size_t w = r[0] > 2.0 * std::numbers::pi / omega_of(1) * 1.0001
                              ? 2
                              : (r[0] < 2.0 * std::numbers::pi / omega_of(1) * 0.9999 ? 0 : 1);
    const int i = static_cast<int>(r[2]) - 1;
    const std::complex<double> x =
        kSign[i] * testing::test_excitation(heading, w, i) / (kTestDensity * kTestGravity);
    EXPECT_NEAR(r[5], x.real(), kFileRelativeTolerance * std::abs(x));
    EXPECT_NEAR(r[6], x.imag(), kFileRelativeTolerance * std::abs(x));
    EXPECT_NEAR(r[3], std::abs(x), kFileRelativeTolerance * std::abs(x));
    EXPECT_NEAR(r[4], std::arg(x) * 180.0 / std::numbers::pi, 1e-5);
  }
}

TEST_F(WamitExportTest, WritesRotationalRaosPerUnitAmplitudeInWamitAxes) {
  const WamitFileSet f = files();
  EXPECT_EQ(f.wave_steepness, 50.0);
  const auto rows = rows_of(f.motions);
  const double ratios[] = {0.5, 1.0, 2.0};
  for (const auto& r : rows) {
    const std::size_t heading = r[1] == 180.0 ? 0 : 1;
    const std::size_t w = r[0] > 2.0 * std::numbers::pi / omega_of(1) * 1.0001
                              ? 2
                              : (r[0] < 2.0 * std::numbers::pi / omega_of(1) * 0.9999 ? 0 : 1);
    const int i = static_cast<int>(r[2]) - 1;
    const std::size_t id = (heading * 2 + 0) * 2 + 0;  // Fn 0, steepness 50
    const double k = 2.0 * std::numbers::pi / (ratios[w] * testing::kTestLpp);
    const std::complex<double> x = kSign[i] * (i < 3 ? 1.0 : k) * testing::test_motion(id, w, i);
    EXPECT_NEAR(r[5], x.real(), kFileRelativeTolerance * std::abs(x)) << i;
    EXPECT_NEAR(r[6], x.imag(), kFileRelativeTolerance * std::abs(x)) << i;
  }
}

TEST_F(WamitExportTest, WritesTheRestoringMatrixOverRhoG) {
  const auto rows = rows_of(files().restoring);
  ASSERT_EQ(rows.size(), 36u);
  for (const auto& r : rows) {
    const int i = static_cast<int>(r[0]) - 1, j = static_cast<int>(r[1]) - 1;
    const double c = kSign[i] * kSign[j] * testing::test_restoring(i, j) / (kTestDensity * kTestGravity);
    EXPECT_NEAR(r[2], c, kFileRelativeTolerance * std::abs(c));
  }
}

TEST_F(WamitExportTest, LeavesOutAPendingHeadingAndSaysSo) {
  // At steepness 100, heading 90 at Fn 0 is pending: only heading 180 is written.
  const WamitFileSet f = files({"", 100.0});
  EXPECT_EQ(f.headings, 1u);
  for (const auto& r : rows_of(f.excitation)) EXPECT_EQ(r[1], 180.0);
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("pending"), std::string::npos) << notes[0];
}

TEST(WamitExport, LeavesOutAHeadingWhoseRollIterationDidNotConvergeAndSaysSo) {
  testing::TempDir dir;
  const std::string path =
      testing::write_export_test_store(dir, testing::export_test_spec(), "roll.h5", true);
  const StoreReader reader(path);
  std::vector<std::string> notes;
  const std::vector<WamitFileSet> sets = make_wamit_files(reader, path, {"", 50.0}, notes);
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_EQ(sets[0].headings, 1u);
  for (const auto& r : rows_of(sets[0].excitation)) EXPECT_EQ(r[1], 180.0);
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("roll_not_converged"), std::string::npos) << notes[0];
}

TEST_F(WamitExportTest, RefusesAnUnknownSteepnessNamingTheValues) {
  try {
    files({"", 75.0});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("50, 100"), std::string::npos) << e.what();
  }
}

TEST(WamitExport, RefusesAStoreWithoutCoefficientsNamingTheStoreAndTheConfigKey) {
  testing::TempDir dir;
  const std::string path = testing::write_export_test_store(dir, testing::export_test_spec(false));
  const StoreReader reader(path);
  std::vector<std::string> notes;
  try {
    make_wamit_files(reader, path, {}, notes);
    FAIL() << "no error";
  } catch (const StoreError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("coefficients = true"), std::string::npos) << what;
  }
}

TEST(WamitExport, RefusesAStoreWithoutZeroSpeedListingItsFroudeNumbers) {
  testing::TempDir dir;
  const std::string path = testing::write_export_test_store(dir, testing::export_test_spec(true, {0.1, 0.2}));
  const StoreReader reader(path);
  std::vector<std::string> notes;
  try {
    make_wamit_files(reader, path, {}, notes);
    FAIL() << "no error";
  } catch (const StoreError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("no Froude number 0 (its Froude numbers: 0.1, 0.2)"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace seasweep::io
