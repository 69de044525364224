#include "io/export/csv_export.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "io/errors.hpp"
#include "io/export/export_support.hpp"
#include "tests/store_fixture/synthetic_store.hpp"
#include "tests/unit/export/export_test_store.hpp"

namespace seasweep::io {
namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == sep) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::string at(std::size_t row, const std::string& column) const {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] == column) return rows.at(row).at(i);
    }
    ADD_FAILURE() << "no column " << column;
    return "";
  }
};

Csv parse(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  Csv csv;
  std::getline(in, line);
  csv.columns = split(line, ',');
  while (std::getline(in, line)) csv.rows.push_back(split(line, ','));
  return csv;
}

class CsvExportTest : public ::testing::Test {
 protected:
  testing::TempDir dir;
  StoreSpec spec = testing::export_test_spec();
  std::string path = testing::write_export_test_store(dir, spec);
};

TEST_F(CsvExportTest, WritesOneRowPerValueOfEveryCommittedConditionWithData) {
  const StoreReader reader(path);
  std::ostringstream out;
  const CsvExportSummary s = write_csv_export(reader, path, out, {});
  // 8 conditions: one pending, one failed; motion and excitation, 3 wavelengths x 6 modes each.
  EXPECT_EQ(s.conditions, 6u);
  EXPECT_EQ(s.failed, 1u);
  EXPECT_EQ(s.pending, 1u);
  EXPECT_EQ(s.rows, 6u * 3u * 6u * 2u);
  const Csv csv = parse(out.str());
  EXPECT_EQ(csv.columns, split(kCsvExportColumns, ','));
  ASSERT_EQ(csv.rows.size(), s.rows);
  for (const auto& r : csv.rows) EXPECT_EQ(r.size(), csv.columns.size());
  EXPECT_EQ(csv.at(0, "hull"), "box barge");
  EXPECT_EQ(csv.at(0, "quantity"), "motion");
  EXPECT_EQ(csv.at(0, "component"), "surge");
  EXPECT_EQ(csv.at(3 * 6, "quantity"), "excitation");
  EXPECT_EQ(csv.at(3 * 6, "unit"), "N/m");
}

TEST(CsvExport, LeavesOutAConditionWhoseRollIterationDidNotConverge) {
  testing::TempDir dir;
  const StoreSpec spec = testing::export_test_spec();
  const std::string path = testing::write_export_test_store(dir, spec, "roll.h5", true);
  const StoreReader reader(path);
  std::ostringstream out;
  const CsvExportSummary s = write_csv_export(reader, path, out, {});
  EXPECT_EQ(s.conditions, 5u);
  EXPECT_EQ(s.failed, 2u);  // the numerical failure and the roll iteration
  const Csv csv = parse(out.str());
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    EXPECT_NE(csv.at(r, "status"), "roll_not_converged");
    EXPECT_FALSE(csv.at(r, "heading_deg") == "90" && csv.at(r, "froude_number") == "0" &&
                 csv.at(r, "wave_steepness") == "50")
        << "row " << r;
  }
}

TEST_F(CsvExportTest, GivesTheStoredDoubleBackExactlyWithItsPhaseLag) {
  const StoreReader reader(path);
  std::ostringstream out;
  write_csv_export(reader, path, out, {});
  const Csv csv = parse(out.str());
  // Row 1 * 6 + 3: condition 0, motion, wavelength 1, roll.
  const std::size_t row = 6 + 3;
  ASSERT_EQ(csv.at(row, "component"), "roll");
  const std::complex<double> x = testing::test_motion(0, 1, 3);
  EXPECT_EQ(std::strtod(csv.at(row, "real").c_str(), nullptr), x.real());
  EXPECT_EQ(std::strtod(csv.at(row, "imag").c_str(), nullptr), x.imag());
  EXPECT_EQ(std::strtod(csv.at(row, "wavelength_ratio").c_str(), nullptr), 1.0);
  EXPECT_EQ(std::strtod(csv.at(row, "amplitude").c_str(), nullptr), std::abs(x));
  // Phase lag = -arg X: a positive imaginary part leads, a negative lag.
  EXPECT_NEAR(std::strtod(csv.at(row, "phase_lag_deg").c_str(), nullptr),
              -std::arg(x) * 180.0 / std::numbers::pi, 1e-12);
  EXPECT_EQ(csv.at(row, "unit"), "1 (per k zeta_a)");
  EXPECT_EQ(csv.at(row, "status"), "ok");
}

TEST_F(CsvExportTest, WritesTheShortestTextThatReadsBackSoThatCoordinatesCompareEqual) {
  // Issue #15: "%.17g" wrote 0.20000000000000001, which `df.froude_number == 0.2` does not match.
  const StoreReader reader(path);
  std::ostringstream out;
  write_csv_export(reader, path, out, {});
  const Csv csv = parse(out.str());
  bool found_fn = false;
  for (std::size_t row = 0; row < csv.rows.size(); ++row) {
    const std::string fn = csv.at(row, "froude_number");
    EXPECT_TRUE(fn == "0" || fn == "0.2") << fn;
    found_fn = found_fn || fn == "0.2";
  }
  EXPECT_TRUE(found_fn);
  EXPECT_EQ(csv.at(0, "wavelength_ratio"), "0.5");
  EXPECT_EQ(csv.at(0, "heading_deg"), "180");
}

TEST_F(CsvExportTest, RoundsTheValuesButNotTheCoordinatesToTheRequestedPrecision) {
  const StoreReader reader(path);
  std::ostringstream out;
  write_csv_export(reader, path, out, {"", 4});
  const Csv csv = parse(out.str());
  const std::size_t row = 6 + 3;  // condition 0, motion, wavelength 1, roll
  const std::complex<double> x = testing::test_motion(0, 1, 3);
  // |14 + 2i| = 14.142135623730951: "14.14" with 4 significant digits.
  EXPECT_EQ(csv.at(row, "amplitude"), "14.14");
  EXPECT_EQ(std::strtod(csv.at(row, "real").c_str(), nullptr), x.real());
  EXPECT_EQ(csv.at(row, "wavelength_ratio"), "1");
}

TEST_F(CsvExportTest, NamesTheStoreAndItsHullsForAnUnknownHull) {
  const StoreReader reader(path);
  std::ostringstream out;
  try {
    write_csv_export(reader, path, out, {"nonesuch"});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("box barge"), std::string::npos) << e.what();
  }
}

TEST(CsvExport, LeavesOutTheExcitationOfAStoreWithoutCoefficients) {
  testing::TempDir dir;
  const std::string path = testing::write_export_test_store(dir, testing::export_test_spec(false));
  const StoreReader reader(path);
  std::ostringstream out;
  const CsvExportSummary s = write_csv_export(reader, path, out, {"box barge"});
  EXPECT_EQ(s.rows, 6u * 3u * 6u);
  EXPECT_EQ(out.str().find(",excitation,"), std::string::npos);
}

TEST(CsvText, NeutralisesFormulaTextAndQuotesPerRfc4180) {
  EXPECT_EQ(csv_text("=HYPERLINK(\"http://x\")"), "\"'=HYPERLINK(\"\"http://x\"\")\"");
  EXPECT_EQ(csv_text("+1"), "'+1");
  EXPECT_EQ(csv_text("-2+3"), "'-2+3");
  EXPECT_EQ(csv_text("@SUM(A1)"), "'@SUM(A1)");
  EXPECT_EQ(csv_text("box barge"), "box barge");
  EXPECT_EQ(csv_text("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_text(""), "");
}

TEST(CsvExport, NeutralisesAHullNameThatLooksLikeAFormulaAndLeavesNegativeNumbersAlone) {
  testing::TempDir dir;
  io::StoreSpec spec = testing::export_test_spec();
  spec.hulls[0].name = "=1+2";
  const std::string path = testing::write_export_test_store(dir, spec);
  std::ostringstream out;
  write_csv_export(StoreReader(path), path, out, {});
  const Csv csv = parse(out.str());
  ASSERT_FALSE(csv.rows.empty());
  bool negative = false;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    EXPECT_EQ(csv.at(r, "hull"), "'=1+2");
    negative = negative || csv.at(r, "imag").rfind("-", 0) == 0 || csv.at(r, "real").rfind("-", 0) == 0;
  }
  EXPECT_TRUE(negative) << "the fixture has negative numbers, which stay numbers";
}

TEST(CsvExport, ListsEachStoredPointForItsRolesByName) {
  // The synthetic store: hull 0 has "bridge" (motion) and "bow keel" (motion, relative), hull 1 no
  // points; conditions cycle ok, ok_with_warnings, numerical_failure.
  testing::TempDir dir;
  const StoreSpec spec = testing::synthetic_spec();
  const std::string path = dir.file("points.h5");
  {
    StoreWriter w = StoreWriter::create(path, spec);
    for (std::size_t id = 0; id < spec.grid().size(); ++id)
      w.write(spec.grid().index(id).hull, testing::synthetic_result(spec, id));
    w.close();
  }
  const StoreReader reader(path);
  std::ostringstream out;
  write_csv_export(reader, path, out, {});
  const Csv csv = parse(out.str());
  std::size_t bridge = 0, keel_motion = 0, keel_relative = 0;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const std::string q = csv.at(r, "quantity"), where = csv.at(r, "location");
    if (q != "point_motion" && q != "relative_motion") continue;
    EXPECT_EQ(csv.at(r, "hull"), "wigley_I");
    if (q == "relative_motion") {
      EXPECT_EQ(where, "bow keel");
      EXPECT_EQ(csv.at(r, "x"), "-49.5");
      EXPECT_EQ(csv.at(r, "unit"), "m/m");
      ++keel_relative;
    } else {
      ++(where == "bridge" ? bridge : keel_motion);
    }
  }
  // 8 of hull 0's 12 conditions hold data; 4 wavelengths; 9 components per motion point.
  EXPECT_EQ(bridge, 8u * 4u * 9u);
  EXPECT_EQ(keel_motion, 8u * 4u * 9u);
  EXPECT_EQ(keel_relative, 8u * 4u);
  // The first point row of condition 0: bridge, x_displacement at the first wavelength, 7000 + 0/1024.
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    if (csv.at(r, "quantity") != "point_motion") continue;
    EXPECT_EQ(csv.at(r, "component"), "x_displacement");
    EXPECT_EQ(csv.at(r, "location"), "bridge");
    EXPECT_EQ(csv.at(r, "unit"), "m/m");
    EXPECT_DOUBLE_EQ(std::stod(csv.at(r, "real")), testing::synthetic_value(7, 0, 0));
    EXPECT_DOUBLE_EQ(std::stod(csv.at(r, "imag")), testing::synthetic_value(7, 0, 1));
    break;
  }
}

}  // namespace
}  // namespace seasweep::io
