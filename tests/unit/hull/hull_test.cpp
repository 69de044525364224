#include "engine/hull/hull.hpp"

#include <gtest/gtest.h>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

constexpr double kRoundOff = 1e-12;

HalfContour box(double b, double t) { return {{b, 0.0}, {b, -t}, {0.0, -t}}; }

std::vector<Station> stations_at(const std::vector<double>& x) {
  std::vector<Station> s;
  for (std::size_t i = 0; i < x.size(); ++i)
    s.push_back({x[i], (i == 0 || i + 1 == x.size()) ? HalfContour{} : box(1.0, 1.0)});
  return s;
}

TEST(HullStrips, EvenSpacingGivesStripsOfOneSpacingAndNoneAtTheEnds) {
  const Hull h("h", 20.0, 2.0, stations_at({0, 1, 2, 3, 4}));
  ASSERT_EQ(h.strips().size(), 3u);
  for (const Strip& s : h.strips()) EXPECT_NEAR(s.length(), 1.0, kRoundOff);
  EXPECT_NEAR(h.strips().front().begin_from_fp, 0.5, kRoundOff);
  EXPECT_NEAR(h.strips().back().end_from_fp, 3.5, kRoundOff);
}

TEST(HullStrips, UnevenSpacingReachesHalfwayToEachNeighbour) {
  const Hull h("h", 20.0, 2.0, stations_at({0.0, 0.25, 1.0, 3.0, 4.0}));
  ASSERT_EQ(h.strips().size(), 3u);
  EXPECT_NEAR(h.strips()[0].begin_from_fp, 0.125, kRoundOff);
  EXPECT_NEAR(h.strips()[0].end_from_fp, 0.625, kRoundOff);
  EXPECT_NEAR(h.strips()[1].length(), 0.5 * (3.0 - 0.25), kRoundOff);
  EXPECT_NEAR(h.strips()[2].end_from_fp, 3.5, kRoundOff);
}

TEST(HullStrips, ReachTheExtremeStationsWithThatSwitchAndKeepTheInteriorAndTheCuts) {
  const Hull mid("h", 20.0, 2.0, stations_at({0.0, 0.25, 1.0, 3.0, 4.0}));
  const Hull ends = mid.with_strip_ends(StripEnds::extreme_stations);
  EXPECT_EQ(mid.strip_ends(), StripEnds::midpoints);
  EXPECT_EQ(ends.strip_ends(), StripEnds::extreme_stations);
  EXPECT_NEAR(ends.strips()[0].begin_from_fp, 0.0, kRoundOff);
  EXPECT_NEAR(ends.strips()[2].end_from_fp, 4.0, kRoundOff);
  EXPECT_EQ(ends.strips()[1], mid.strips()[1]);
  EXPECT_EQ(ends.cuts_from_fp(), mid.cuts_from_fp());
  EXPECT_EQ(ends.with_water_density(999.1).strips(), ends.strips());
  EXPECT_EQ(ends.with_strip_ends(StripEnds::midpoints), mid);
}

TEST(HullCuts, LieAtTheSharedStripEndsSoThereAreNstMinusThree) {
  const Hull h("h", 20.0, 2.0, stations_at({0, 1, 2, 3, 4, 5, 6}));
  const auto cuts = h.cuts_from_fp();
  ASSERT_EQ(cuts.size(), 4u);
  EXPECT_NEAR(cuts[0], 1.5, kRoundOff);
  EXPECT_NEAR(cuts[3], 4.5, kRoundOff);
}

void expect_model_error(const std::vector<Station>& st, const std::string& words) {
  try {
    Hull h("h", 20.0, 2.0, st);
    FAIL() << "expected a ModelError containing '" << words << "'";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(HullValidation, RejectsStationsThatAreNotStrictlyIncreasing) {
  expect_model_error(stations_at({0, 1, 1, 3}), "strictly increasing");
}

TEST(HullValidation, RejectsOffsetsOnAnExtremeStation) {
  auto st = stations_at({0, 1, 2, 3});
  st.front().offsets = box(1.0, 1.0);
  expect_model_error(st, "extreme station");
}

TEST(HullValidation, NamesTheStationWithABadContour) {
  auto st = stations_at({0, 1, 2, 3});
  st[2].offsets = {{1.0, 0.0}, {1.0, 0.5}, {0.0, -1.0}};
  expect_model_error(st, "station 3");
}

TEST(HullValidation, RejectsNonPositiveDimensions) {
  EXPECT_THROW(Hull("h", 0.0, 2.0, stations_at({0, 1, 2})), ModelError);
  EXPECT_THROW(Hull("h", 10.0, 2.0, stations_at({0, 1, 2}), -1.0), ModelError);
}

}  // namespace
}  // namespace seasweep::engine
