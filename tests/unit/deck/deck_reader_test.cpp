#include "io/deck/deck_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace seasweep::io {
namespace {

// Deck values are decimals read with correct rounding; this only allows for a different last bit.
constexpr double kReadTolerance = 1e-12;

const std::string kDecks = std::string(SEASWEEP_SOURCE_DIR) + "/tests/data/decks/";

void expect_values(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(actual[i], expected[i], kReadTolerance) << i;
}

class TwoShipDeck : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { deck = new Deck(read_deck(kDecks + "two_ships_all_sets.dck")); }
  static void TearDownTestSuite() { delete deck; }
  static Deck* deck;
};
Deck* TwoShipDeck::deck = nullptr;

TEST_F(TwoShipDeck, ReadsSetOneAndBothShips) {
  EXPECT_EQ(deck->name1, "J. DOE");
  EXPECT_EQ(deck->name2, "CODE 1170");
  EXPECT_EQ(deck->name3, "X1234");
  EXPECT_EQ(deck->name_line, 1);
  ASSERT_EQ(deck->ships.size(), 2u);
  EXPECT_EQ(deck->stop_line, 60);
}

TEST_F(TwoShipDeck, ReadsTheControlsTitleAndUnitsOfTheFirstShip) {
  const Ship& s = deck->ships[0];
  EXPECT_EQ(s.ipass, "GOGO");
  EXPECT_EQ(s.otape, "NEW");
  EXPECT_EQ(s.prntop, "MAX");
  EXPECT_EQ(s.title, "TEST SHIP ONE: IT=0, LOADS, BILGE KEELS, PRESSURES");
  EXPECT_EQ(s.word, "FEET");
  EXPECT_EQ(s.word2, "TONS");
  EXPECT_EQ(s.word3, "FT-TONS");
  EXPECT_EQ(s.units, DeckUnits::kFeetTons);
  EXPECT_EQ(s.nut, 4);
  EXPECT_EQ(s.nst, 5);
  EXPECT_EQ(s.nmas, 5);
  EXPECT_EQ(s.it, 0);
}

TEST_F(TwoShipDeck, ReadsTheGeometryOfTheFirstShipWithBlanksAsZeroAndImpliedDecimals) {
  const Ship& s = deck->ships[0];
  expect_values(s.st1, {0.0, 5.0, 10.0, 15.0, 20.0});
  EXPECT_NEAR(s.ell, 400.0, kReadTolerance);
  EXPECT_NEAR(s.beam, 50.0, kReadTolerance);
  ASSERT_EQ(s.y.size(), 3u);
  expect_values(s.y[0], {20.0, 18.0, 8.0, 0.0});
  expect_values(s.z[0], {0.0, -10.0, -20.0, -22.0});
  expect_values(s.y[1], {25.0, 24.0, 12.0, 0.0});
  expect_values(s.z[1], {0.0, -12.0, -22.0, -24.0});
  expect_values(s.y[2], {18.0, 15.0, 6.0, 0.0});
  expect_values(s.z[2], {0.0, -9.0, -18.0, -20.0});
  EXPECT_EQ(s.lines.y, (std::vector<int>{8, 10, 12}));
  EXPECT_EQ(s.lines.z, (std::vector<int>{9, 11, 13}));
}

TEST_F(TwoShipDeck, KeepsTheMassArraysInTheDecksOrder) {
  const Ship& s = deck->ships[0];
  expect_values(s.pmas, {100.0, 200.0, 150.0, 10.0, 20.0});
  expect_values(s.xmas, {100.0, 200.0, 300.0, 0.0, 400.0});
  expect_values(s.ymas, {5.0, 6.0, 5.0, 1.0, 1.0});
  expect_values(s.zmas, {-2.0, -3.0, -2.5, 1.5, 2.0});
  expect_values(s.rrg, {10.0, 12.0, 10.0, 2.0, 2.0});
  EXPECT_EQ(s.tmass, 0.0);
}

TEST_F(TwoShipDeck, ReadsTheConditionsOfTheFirstShip) {
  const Ship& s = deck->ships[0];
  EXPECT_EQ(s.ixast, 3);
  EXPECT_EQ(s.nok, 3);
  EXPECT_EQ(s.nob, 2);
  EXPECT_EQ(s.noh, 2);
  EXPECT_EQ(s.nwstp, 2);
  EXPECT_EQ(s.inwstp, (std::vector<int>{50, 80}));
  expect_values(s.hdg, {180.0, 90.0});
  expect_values(s.fn, {0.0, 0.2});
  expect_values(s.bam, {0.5, 1.0, 1.5});
  EXPECT_EQ(s.nfr, 30);
  EXPECT_NEAR(*s.omin, 0.5, kReadTolerance);
  EXPECT_FALSE(s.omax.has_value());
  EXPECT_FALSE(s.irr.has_value());
}

TEST_F(TwoShipDeck, ReadsTheControlsAndRollDampingOptionOneOfTheFirstShip) {
  const Ship& s = deck->ships[0];
  EXPECT_EQ(s.ml, 2);
  EXPECT_EQ(s.iend, 1);
  EXPECT_EQ(s.ibilge, 1);
  EXPECT_EQ(s.ipres, 1);
  EXPECT_EQ(s.idamp, 1);
  EXPECT_EQ(s.iprcnt, 0);
  EXPECT_NEAR(s.vny, 1.059e-5, kReadTolerance);
  EXPECT_NEAR(s.grav, 32.174, kReadTolerance);
  EXPECT_NEAR(s.amodl, 395.0, kReadTolerance);
  EXPECT_EQ(s.mod, 2);
  EXPECT_EQ(s.its, (std::vector<int>{1, 2, 3}));
  expect_values(s.rd, {1.0, 3.5, 1.0});
  EXPECT_NEAR(s.akell, 100.0, kReadTolerance);
  EXPECT_NEAR(s.beamkl, 2.5, kReadTolerance);
  ASSERT_EQ(s.bilge_keel.size(), 3u);
  EXPECT_EQ(s.bilge_keel[1], (BilgeKeel{0.5, 2.5, 20.0, 30.0, 0.9, 0.3}));
  EXPECT_EQ(s.bilge_keel[0], (BilgeKeel{0.0, 0.0, 1.0, 1.0, 1.0, 1.0}));
  EXPECT_EQ(s.lines.bilge_keel, (std::vector<int>{32, 33, 34}));
  expect_values(s.stpr, {0.0, 1.0, 0.0});
  expect_values(s.stld, {1.0, 1.0});
  ASSERT_EQ(s.thmd.size(), 8u);
  EXPECT_NEAR(*s.thmd[0], 0.1, kReadTolerance);
  EXPECT_FALSE(s.thmd[2].has_value());  // blank
  EXPECT_FALSE(s.thmd[4].has_value());  // an explicit 0.0 is undefined too
  EXPECT_NEAR(*s.thmd[7], 0.35, kReadTolerance);
  EXPECT_TRUE(s.b2.empty());
  EXPECT_TRUE(s.pb2.empty());
}

TEST_F(TwoShipDeck, RecordsTheLineOfTheFirstCardOfEverySetPresent) {
  const Ship& s = deck->ships[0];
  const std::vector<int> expected = {0,  0,  2,  3,  4,  5,  6,  7,  8,  0,  14, 15, 16, 17, 18, 19, 20, 21,
                                     22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 35, 36, 37, 0,  0,  0};
  EXPECT_EQ(std::vector<int>(s.lines.first.begin(), s.lines.first.end()), expected);
}

TEST_F(TwoShipDeck, ReadsTheSecondShipWithWholeShipMassAndDampingReadIn) {
  const Ship& s = deck->ships[1];
  EXPECT_EQ(s.otape, "OLD");
  EXPECT_EQ(s.prntop, "MIN");
  EXPECT_EQ(s.units, DeckUnits::kMetersNewtons);
  EXPECT_EQ(s.word2, "NEWTON");
  EXPECT_EQ(s.it, 1);
  EXPECT_EQ(s.nmas, 1);
  expect_values(s.st1, {-0.5, 0.0, 20.0, 20.5});
  EXPECT_NEAR(s.tmass, 5.0e6, kReadTolerance);
  EXPECT_NEAR(s.e144, 0.0016, kReadTolerance);
  EXPECT_NEAR(s.e155, 0.0625, kReadTolerance);  // "62500" in an F10.6 field
  EXPECT_NEAR(s.e166, 0.0625, kReadTolerance);
  EXPECT_EQ(s.e146, 0.0);
  EXPECT_NEAR(s.zg, -1.5, kReadTolerance);
  EXPECT_TRUE(s.pmas.empty());
  EXPECT_EQ(s.ixast, 0);
  EXPECT_FALSE(s.nfr.has_value());
  EXPECT_EQ(s.irr, 2);
  EXPECT_EQ(s.ml, 1);
  EXPECT_EQ(s.idamp, 2);
  EXPECT_EQ(s.iprcnt, 1);
  EXPECT_NEAR(s.grav, 9.80665, kReadTolerance);
  EXPECT_TRUE(s.its.empty());
  EXPECT_TRUE(s.bilge_keel.empty());
  EXPECT_TRUE(s.stpr.empty());
  EXPECT_TRUE(s.stld.empty());
  EXPECT_TRUE(s.thmd.empty());
  expect_values(s.b2, {0.05});
  expect_values(s.b3, {0.01});
  // Set 33 is "included only when ... load calculations are desired and IDAMP = 2": ML = 1 here.
  EXPECT_TRUE(s.pb2.empty());
  EXPECT_EQ(s.lines.first[2], 38);
  EXPECT_EQ(s.lines.first[9], 48);
  EXPECT_EQ(s.lines.first[32], 59);
  EXPECT_EQ(s.lines.first[33], 0);
}

// The first ship with Option 2 Method 1 (IDAMP = 2, IPRCNT = 1) instead of Option 1: its Sets 25-28
// and 31 give way to Sets 32 and 33 after Sets 29 and 30.
std::string first_ship_with_damping_read_in(int ml) {
  std::vector<std::string> lines;
  std::ifstream in(kDecks + "two_ships_all_sets.dck");
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string text;
  for (int i = 1; i <= 26; ++i) text += lines[static_cast<std::size_t>(i - 1)] + "\n";
  text += "     " + std::to_string(ml) + "     1     1     1     2     1\n";  // Set 23
  text += lines[27] + "\n" + lines[34] + "\n" + lines[35] + "\n";             // Sets 24, 29, 30
  text += "      0.05      0.01      0.06      0.02\n";                       // Set 32, NOB = 2
  if (ml == 2) {
    text +=
        "      30.0      20.0      30.0      20.0\n"  // Set 33, three sections
        "      40.0      50.0      40.0      50.0\n"
        "      30.0      30.0      30.0      30.0\n";
  }
  return text + "     STOP\n";
}

TEST(DeckReader, ReadsSetThirtyThreeWithLoadsAndDampingPercentagesReadIn) {
  const Deck deck = read_deck_text(first_ship_with_damping_read_in(2), "loads.dck");
  ASSERT_EQ(deck.ships.size(), 1u);
  const Ship& s = deck.ships[0];
  EXPECT_EQ(s.ml, 2);
  ASSERT_EQ(s.pb2.size(), 3u);
  expect_values(s.pb2[1], {40.0, 40.0});
  expect_values(s.pb3[1], {50.0, 50.0});
  EXPECT_EQ(s.lines.first[33], 32);
  EXPECT_EQ(deck.stop_line, 35);
}

TEST(DeckReader, SkipsSetThirtyThreeForMotionsOnly) {
  // ML = 1 (loads need IT = 0, which this ship has, but they are not asked for).
  const Deck deck = read_deck_text(first_ship_with_damping_read_in(1), "motions.dck");
  ASSERT_EQ(deck.ships.size(), 1u);
  EXPECT_TRUE(deck.ships[0].pb2.empty());
  EXPECT_EQ(deck.stop_line, 32);
}

TEST(LargeDeck, ListsBeyondSmpsLimitsContinueOnTheFollowingCards) {
  const Deck deck = read_deck(kDecks + "large_hull_continuation_cards.dck");
  ASSERT_EQ(deck.ships.size(), 1u);
  const Ship& s = deck.ships[0];
  EXPECT_EQ(s.units, DeckUnits::kMetersKilonewtons);
  EXPECT_EQ(s.nut, 10);
  EXPECT_EQ(s.nst, 30);
  ASSERT_EQ(s.st1.size(), 30u);
  EXPECT_NEAR(s.st1[29], 20.0, kReadTolerance);
  ASSERT_EQ(s.y.size(), 28u);
  ASSERT_EQ(s.y[0].size(), 10u);
  EXPECT_NEAR(s.y[0][8], 0.1398, kReadTolerance);  // the ninth offset, on the second Y card
  EXPECT_NEAR(s.z[0][9], -4.0, kReadTolerance);
  // Each station has two Y cards then two Z cards, after 1 + 1 + 1 + 1 + 1 + 4 + 1 lines.
  EXPECT_EQ(s.lines.y[0], 11);
  EXPECT_EQ(s.lines.z[0], 13);
  EXPECT_EQ(s.lines.y[1], 15);
  EXPECT_EQ(s.pmas.size(), 30u);
  EXPECT_NEAR(s.xmas[28], 0.0, kReadTolerance);
  EXPECT_EQ(s.nok, 35);
  EXPECT_EQ(s.bam.size(), 35u);
  EXPECT_EQ(s.inwstp.size(), 13u);
  EXPECT_EQ(s.inwstp[12], 140);
  EXPECT_EQ(s.fn.size(), 5u);
  EXPECT_EQ(s.idamp, 2);
  EXPECT_EQ(s.iprcnt, 2);
  EXPECT_EQ(s.its.size(), 28u);
  EXPECT_EQ(s.bilge_keel.size(), 28u);
  EXPECT_EQ(s.stpr.size(), 28u);
  EXPECT_EQ(s.stld.size(), 27u);
  EXPECT_EQ(s.thmd.size(), 3u * 5u * 13u);
  expect_values(s.b2, {0.01, 0.02, 0.03, 0.04, 0.05});
  expect_values(s.b3, {0.002, 0.004, 0.006, 0.008, 0.010});
  EXPECT_TRUE(s.pb2.empty());
}

}  // namespace
}  // namespace seasweep::io
