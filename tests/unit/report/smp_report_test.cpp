#include "io/report/smp_report.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "engine/hull/hydrostatics.hpp"
#include "engine/loads/sectional_loads.hpp"
#include "io/config/hull_toml.hpp"
#include "io/deck/deck_writer.hpp"
#include "io/sweep/sweep_runner.hpp"

namespace seasweep::io {
namespace {

// The golden test: the report of tests/golden/wigley-feet.dck (FEET/TONS, sectional mass, STLD cuts,
// an STPR section, computed roll damping; 2 headings x 3 wavelengths) must match
// tests/golden/wigley-feet.report.txt once every number is rounded (rounded_numbers below).
// To regenerate the golden file after an intended change, run
//   SEASWEEP_UPDATE_GOLDEN=1 build/tests/seasweep_unit_tests --gtest_filter='SmpReportGolden.*'
// and review `git diff tests/golden/` before committing it (tests/golden/README.md).
const std::string kGoldenDeck = SEASWEEP_SOURCE_DIR "/tests/golden/wigley-feet.dck";
const std::string kGoldenReport = SEASWEEP_SOURCE_DIR "/tests/golden/wigley-feet.report.txt";

// Three significant figures: far coarser than the round-off of another compiler, libm or thread
// count (~1e-12 relative), far finer than a real change (a sign flip moves a phase by 180 deg, a unit
// error scales a value by 0.3048 or 1000, a missing section removes lines).
constexpr int kSignificantFigures = 3;
// The report prints six significant digits: a printed value is within this of the exact one.
constexpr double kPrintedPrecision = 1e-5;
// 1 long ton force = 2240 lbf (deck_convert.cpp); its mass under standard gravity is 1016.047 kg.
constexpr double kLongTonForce = 2240.0 * 4.4482216152605;
constexpr double kLongTonMass = kLongTonForce / 9.80665;
constexpr std::size_t kPageWidth = 132;

class Collect : public engine::ResultSink {
 public:
  void write(std::size_t, const engine::ConditionResult& r) override { results[r.condition_id] = r; }
  std::map<std::size_t, engine::ConditionResult> results;
};

struct Solved {
  SweepConfig config;
  std::map<std::size_t, engine::ConditionResult> results;
};

// Runs a file's own conditions as `seasweep run` does (no store).
Solved solve(const std::string& file) {
  Solved s{single_file_config(file, std::nullopt), {}};
  Collect collect;
  SweepRequest request;
  request.observer = &collect;
  run_sweep_to_store(s.config, request);
  s.results = std::move(collect.results);
  return s;
}

const Solved& golden_run() {
  static const Solved solved = solve(kGoldenDeck);
  return solved;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Every number rounded to kSignificantFigures, "-0" as "0", a lag of -180 as 180 (the same phase),
// and runs of blanks as one: the report as the golden comparison sees it, line by line.
std::vector<std::string> rounded_numbers(const std::string& text) {
  static const std::regex number(R"([-+]?(?:\d+\.?\d*|\.\d+)(?:E[-+]?\d+)?)");
  std::vector<std::string> lines;
  for (const std::string& line : lines_of(text)) {
    std::string out;
    auto begin = std::sregex_iterator(line.begin(), line.end(), number);
    std::size_t last = 0;
    for (auto it = begin; it != std::sregex_iterator(); ++it) {
      out += line.substr(last, static_cast<std::size_t>(it->position()) - last);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.*g", kSignificantFigures, std::strtod(it->str().c_str(), nullptr));
      std::string v = buf;
      if (v == "-0") v = "0";
      if (v == "-180") v = "180";
      out += v;
      last = static_cast<std::size_t>(it->position() + it->length());
    }
    out += line.substr(last);
    lines.push_back(std::regex_replace(out, std::regex(" +"), " "));
  }
  return lines;
}

// The first differences between two reports after rounding, with the lines as printed; empty if none.
std::string rounded_differences(const std::string& expected, const std::string& actual) {
  const auto a = rounded_numbers(expected), b = rounded_numbers(actual);
  const auto ea = lines_of(expected), eb = lines_of(actual);
  std::string out;
  int shown = 0;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()) && shown < 10; ++i) {
    const std::string x = i < a.size() ? a[i] : "<none>", y = i < b.size() ? b[i] : "<none>";
    if (x == y) continue;
    out += "line " + std::to_string(i + 1) + ":\n  golden: " + (i < ea.size() ? ea[i] : "<none>") +
           "\n  now:    " + (i < eb.size() ? eb[i] : "<none>") + "\n";
    ++shown;
  }
  return out;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// The value printed on the report line whose label starts with `label`, after its symbol column.
double row_value(const std::string& report, const std::string& label) {
  std::istringstream in(report);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("   " + label, 0) == 0)
      return std::strtod(line.substr(3 + 46 + 1 + 12, 14).c_str(), nullptr);
  }
  ADD_FAILURE() << "no line " << label;
  return std::nan("");
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SmpReportGolden, MatchesTheGoldenFileToThreeSignificantFigures) {
  const Solved& s = golden_run();
  const std::string report = smp_report(s.config, s.results);
  const char* update = std::getenv("SEASWEEP_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    std::ofstream(kGoldenReport, std::ios::binary) << report;
    GTEST_SKIP() << "rewrote " << kGoldenReport << "; review it with git diff";
  }
  ASSERT_TRUE(std::filesystem::exists(kGoldenReport))
      << kGoldenReport << ": run with SEASWEEP_UPDATE_GOLDEN=1 to create it";
  const std::string differences = rounded_differences(read_file(kGoldenReport), report);
  EXPECT_TRUE(differences.empty()) << "the report differs from " << kGoldenReport << " after rounding to "
                                   << kSignificantFigures
                                   << " significant figures (SEASWEEP_UPDATE_GOLDEN=1 rewrites it):\n"
                                   << differences;
}

TEST(SmpReportGolden, RoundingHidesRoundOffButNotASignFlipOrAMissingSection) {
  const Solved& s = golden_run();
  const std::string report = smp_report(s.config, s.results);

  auto perturbed = s.results;
  for (auto& [id, r] : perturbed) {
    for (auto* v : {&r.motion, &r.load, &r.pressure}) {
      for (auto& x : *v) x *= std::complex<double>(1.0 + 3e-12, 2e-12);
    }
  }
  EXPECT_EQ(rounded_differences(report, smp_report(s.config, perturbed)), "") << "round-off must not show";

  auto flipped = s.results;
  for (auto& [id, r] : flipped) {
    for (std::size_t i = engine::kVerticalBending; i < r.load.size(); i += engine::kLoadComponents)
      r.load[i] = -r.load[i];
  }
  EXPECT_NE(rounded_differences(report, smp_report(s.config, flipped)), "") << "a sign flip of V5 must show";

  auto no_pressures = s.results;
  for (auto& [id, r] : no_pressures) {
    r.pressure.clear();
    r.n_pressure_points = 0;
  }
  EXPECT_NE(rounded_differences(report, smp_report(s.config, no_pressures)), "")
      << "missing pressures must show";

  SweepConfig metres = s.config;
  metres.hulls[0].ship.units = UnitSystem::meters_newtons;
  EXPECT_NE(rounded_differences(report, smp_report(metres, s.results)), "") << "other units must show";
}

TEST(SmpReportGolden, PrintsTheStldCutsAndTheStprSectionOfEachCondition) {
  const Solved& s = golden_run();
  const std::string report = smp_report(s.config, s.results);
  // Set 30 selects cuts 3, 5 and 7, the ends of strips 3, 5, 7: stations 6, 10 and 14 (strips reach
  // halfway between the stations 0, 1, 3, ..., 19, 20).
  EXPECT_EQ(count(report, "WAVE-INDUCED LOADS AT CUT"), 6u);
  EXPECT_EQ(count(report, "LOADS AT CUT 3, STATION 6.000 (120.000 FEET AFT OF THE FP)"), 2u);
  EXPECT_EQ(count(report, "LOADS AT CUT 5, STATION 10.000 (200.000 FEET AFT OF THE FP)"), 2u);
  EXPECT_EQ(count(report, "LOADS AT CUT 7, STATION 14.000 (280.000 FEET AFT OF THE FP)"), 2u);
  // Set 29 selects section 5, station 9: five starboard points and the four off the centreplane to port.
  EXPECT_EQ(count(report, "PRESSURES AT SECTION 5, STATION 9.000"), 2u);
  EXPECT_EQ(count(report, " STBD "), 2u * 5u);
  EXPECT_EQ(count(report, " PORT "), 2u * 4u);
  for (const char* unit :
       {"V2, V3 IN TONS; V4, V5, V6 IN FT-TONS", "P IN TONS/FEET**2", "SURGE, SWAY, HEAVE IN FEET"}) {
    EXPECT_NE(report.find(unit), std::string::npos) << unit;
  }
}

TEST(SmpReportGolden, EveryLineFitsALinePrinterPage) {
  const Solved& s = golden_run();
  std::istringstream in(smp_report(s.config, s.results));
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    EXPECT_LE(line.size(), kPageWidth) << "line " << n << ": " << line;
    EXPECT_TRUE(line.empty() || line.back() != ' ') << "line " << n << " ends in a blank";
  }
}

TEST(SmpReportUnits, FeetTonsDeckPrintsTheDisplacementInLongTons) {
  const SweepConfig config = single_file_config(kGoldenDeck, std::nullopt);
  const engine::ShipModel& m = config.hulls[0].ship.model;
  const engine::Hydrostatics h = engine::compute_hydrostatics(m.hull, m.mass);
  const std::string report = smp_report(config, {});

  EXPECT_EQ(report_units(UnitSystem::feet_long_tons).si.force, kLongTonForce);
  EXPECT_EQ(report_units(UnitSystem::feet_long_tons).si.length, 0.3048);
  // The weight rho g V in long tons force; GRAV = 32.174 ft/s^2 is standard gravity to 2e-6, so it is
  // also the displacement mass in long tons (SI / 1016.047 kg).
  const double displacement = row_value(report, "DISPLACEMENT (RHO G VOL)");
  EXPECT_NEAR(displacement, h.displacement_mass * m.hull.gravity() / kLongTonForce,
              kPrintedPrecision * displacement);
  EXPECT_NEAR(displacement, h.displacement_mass / kLongTonMass, 2 * kPrintedPrecision * displacement);
  // Masses in ton s^2/ft (32,690 kg), lengths in feet, C33 in tons per foot.
  EXPECT_NEAR(row_value(report, "MASS  "), h.mass / (kLongTonForce / 0.3048),
              kPrintedPrecision * row_value(report, "MASS  "));
  EXPECT_NEAR(row_value(report, "LENGTH BETWEEN PERPENDICULARS"), 400.0, kPrintedPrecision * 400.0);
  EXPECT_NEAR(row_value(report, "DISPLACED VOLUME"), h.volume / std::pow(0.3048, 3),
              kPrintedPrecision * h.volume / std::pow(0.3048, 3));
  EXPECT_NEAR(row_value(report, "HEAVE RESTORING COEFFICIENT"), h.c33 * 0.3048 / kLongTonForce,
              kPrintedPrecision * h.c33 * 0.3048 / kLongTonForce);
  EXPECT_NE(report.find("UNITS: LENGTH FEET, FORCE TONS, MOMENT FT-TONS (DATA CARD SET 4)"),
            std::string::npos);
}

TEST(SmpReportUnits, MetersKilonewtonsDeckPrintsKilonewtonsAndTonnes) {
  const LoadedShip toml = load_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml");
  Deck deck;
  deck.name1 = "SEASWEEP";
  deck.ships.push_back(deck_ship_from_model(toml, DeckUnits::kMetersKilonewtons, "box-barge.toml"));
  const std::string path =
      (std::filesystem::temp_directory_path() / ("seasweep-report-kn-" + std::to_string(::getpid()) + ".dck"))
          .string();
  std::ofstream(path) << write_deck(deck);
  const SweepConfig config = single_file_config(path, std::nullopt);
  std::filesystem::remove(path);
  const std::string report = smp_report(config, {});
  // 100 x 20 x 5 m in seawater: 10,250 tonnes, 100,518 kN.
  EXPECT_NEAR(row_value(report, "DISPLACEMENT (RHO G VOL)"), 1025.0 * 10000.0 * 9.80665 / 1000.0, 1.0);
  EXPECT_NEAR(row_value(report, "MASS  "), 10250.0, 0.1);
  EXPECT_NE(report.find("KN-SEC**2/METERS (TONNES)"), std::string::npos);
  EXPECT_NE(report.find("UNITS: LENGTH METERS, FORCE KN, MOMENT KN-M (DATA CARD SET 4)"), std::string::npos);
}

TEST(SmpReportUnits, TomlHullPrintsInSiAndEchoesItsOwnLines) {
  const SweepConfig config =
      single_file_config(SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml", std::nullopt);
  const std::string report = smp_report(config, {});
  EXPECT_NE(report.find("UNITS: LENGTH METERS, FORCE NEWTON, MOMENT N-M (SI: A TOML HULL)   PRNTOP = MAX"),
            std::string::npos);
  EXPECT_NE(report.find("INPUT FILE, AS READ (TOML HULL, SI UNITS"), std::string::npos);
  EXPECT_NE(report.find("      6  lpp_m = 100.0\n"), std::string::npos);
  EXPECT_NEAR(row_value(report, "DISPLACEMENT MASS (RHO VOL)"), 1025.0 * 10000.0, 1.0);
}

TEST(SmpReportPrintOption, MinListsTheDataCardsAndOnlyTheConditionsWithoutResults) {
  const Solved& s = golden_run();
  SweepConfig config = s.config;
  config.hulls[0].ship.report.print = PrintOption::min;
  const std::string max = smp_report(s.config, s.results);
  const std::string min = smp_report(config, s.results);

  for (const char* card : {"      4   4  FEET  TONS  FT-TONS\n", "     57   2       STOP\n"}) {
    EXPECT_NE(max.find(card), std::string::npos) << card;
    EXPECT_NE(min.find(card), std::string::npos) << card;
  }
  EXPECT_NE(min.find("PRNTOP = MIN: PRINTING OF RESULTS SUPPRESSED, ONLY DATA CARDS LISTED"),
            std::string::npos);
  for (const char* section :
       {"HYDROSTATICS", "MASS PROPERTIES", "MOTIONS", "WAVE-INDUCED LOADS", "PRESSURES AT", "CONDITION "}) {
    EXPECT_NE(max.find(section), std::string::npos) << section;
    EXPECT_EQ(min.find(section), std::string::npos) << section;
  }

  auto failed = s.results;
  failed[1].status = engine::ConditionStatus::numerical_failure;
  failed[1].message = "singular equations of motion";
  const std::string min_failed = smp_report(config, failed);
  EXPECT_NE(min_failed.find("CONDITIONS WITHOUT RESULTS:\n   CONDITION 2 OF 2: HEADING 135.00 DEG, FROUDE "
                            "NUMBER 0.2000, LAMBDA/H 40: "
                            "STATUS NUMERICAL FAILURE: singular equations of motion\n"),
            std::string::npos)
      << min_failed;
  EXPECT_EQ(min_failed.find("CONDITION 1 OF 2"), std::string::npos);
}

TEST(SmpReportStatus, FailedAndMissingConditionsShowTheirStatusAndNoTables) {
  const Solved& s = golden_run();
  auto failed = s.results;
  failed[1].status = engine::ConditionStatus::numerical_failure;
  failed[1].message = "singular equations of motion";
  const std::string report = smp_report(s.config, failed);
  EXPECT_NE(report.find(
                "STATUS NUMERICAL FAILURE: singular equations of motion\n   NO RESULTS FOR THIS CONDITION\n"),
            std::string::npos);
  EXPECT_EQ(count(report, "MOTIONS, NONDIMENSIONAL"), 1u);

  const std::string none = smp_report(s.config, {});
  EXPECT_EQ(count(none, "STATUS NOT COMPUTED IN THIS RUN"), 2u);
  EXPECT_EQ(count(none, "MOTIONS, NONDIMENSIONAL"), 0u);
  EXPECT_NE(none.find("HYDROSTATICS"), std::string::npos);
}

TEST(SmpReportShips, EachShipOfADeckEchoesItsOwnCardsAndItsOwnConditions) {
  // The golden ship twice, the second with PRNTOP = MIN: lines 2-56 are its Set 2 to Set 31 cards.
  const auto deck = lines_of(read_file(kGoldenDeck));
  std::string text = deck[0] + "\n";
  for (int copy = 0; copy < 2; ++copy) {
    for (std::size_t i = 1; i + 1 < deck.size(); ++i)
      text += (i == 1 && copy == 1 ? "     GOGO       NEW        MIN" : deck[i]) + "\n";
  }
  text += deck.back() + "\n";
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("seasweep-report-two-" + std::to_string(::getpid()) + ".dck"))
                               .string();
  std::ofstream(path) << text;
  const SweepConfig config = single_file_config(path, std::nullopt);
  std::filesystem::remove(path);
  ASSERT_EQ(config.hulls.size(), 2u);

  std::map<std::size_t, engine::ConditionResult> results;
  results[3].status =
      engine::ConditionStatus::internal_error;  // ship 2, condition 2 (ids run over the ships)
  results[3].message = "lost";
  const std::string report = smp_report(config, results);
  const std::size_t second = report.find("SHIP 2 OF 2");
  ASSERT_NE(second, std::string::npos);
  const std::string one = report.substr(0, second), two = report.substr(second);
  EXPECT_NE(
      one.find("      1   1  SEASWEEP  GOLDEN    REPORT\n      2   2       GOGO       NEW        MAX\n"),
      std::string::npos);
  EXPECT_NE(one.find("     56  31\n"), std::string::npos);
  EXPECT_EQ(one.find("     57  "), std::string::npos) << "ship 1 ends before ship 2's Set 2 card";
  EXPECT_EQ(count(one, "STATUS NOT COMPUTED IN THIS RUN"), 2u);
  EXPECT_NE(two.find("PRNTOP = MIN\n"), std::string::npos);
  EXPECT_NE(
      two.find("      1   1  SEASWEEP  GOLDEN    REPORT\n     57   2       GOGO       NEW        MIN\n"),
      std::string::npos);
  EXPECT_NE(two.find("    112   2       STOP\n"), std::string::npos);
  EXPECT_NE(two.find("CONDITION 1 OF 2: HEADING 180.00 DEG, FROUDE NUMBER 0.2000, LAMBDA/H 40: STATUS NOT "
                     "COMPUTED IN THIS RUN\n"
                     "   CONDITION 2 OF 2: HEADING 135.00 DEG, FROUDE NUMBER 0.2000, LAMBDA/H 40: STATUS "
                     "INTERNAL ERROR: lost\n"),
            std::string::npos)
      << two;
}

}  // namespace
}  // namespace seasweep::io
