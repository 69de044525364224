#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/deck/deck_reader.hpp"
#include "io/errors.hpp"

namespace seasweep::io {
namespace {

const std::string kFile = "bad.dck";

std::vector<std::string> good_lines() {
  std::ifstream in(std::string(SEASWEEP_SOURCE_DIR) + "/tests/data/decks/two_ships_all_sets.dck");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

// The good two-ship deck with its (1-based) line `line` replaced.
std::string with_line(int line, const std::string& replacement) {
  std::vector<std::string> lines = good_lines();
  lines.at(static_cast<std::size_t>(line - 1)) = replacement;
  return join(lines);
}

std::string message_of(const std::string& text) {
  try {
    read_deck_text(text, kFile);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DeckErrors, TheGoodDeckHasNoError) { EXPECT_NO_THROW(read_deck_text(join(good_lines()), kFile)); }

TEST(DeckErrors, ALeftJustifiedIntegerNamesTheCardColumnsAndValue) {
  EXPECT_EQ(message_of(with_line(20, "     3 2         2     2")),
            "bad.dck:20: Data Card Set 16, field NOB (columns 7-12): found ' 2    '; expected an integer "
            "right-justified to column 12 (FORTRAN reads the trailing blanks as zeros)");
}

TEST(DeckErrors, AMissingCardNamesTheSetAndFieldExpected) {
  std::vector<std::string> lines = good_lines();
  lines.resize(30);
  EXPECT_EQ(
      message_of(join(lines)),
      "bad.dck:31: Data Card Set 27, field AKELL (columns 1-10): found 'end of file'; expected a card of "
      "Data Card Set 27 holding AKELL");
}

TEST(DeckErrors, ANonNumericFieldNamesTheFieldAndValue) {
  EXPECT_EQ(message_of(with_line(7, "     400.0      5O.0")),
            "bad.dck:7: Data Card Set 7, field BEAM (columns 11-20): found '      5O.0'; expected a number "
            "(FORMAT F10.4, e.g. 1.25, -0.5, 1.0E-5 or 1.0D-5)");
}

TEST(DeckErrors, AStationWithMoreOffsetsThanNutIsAnError) {
  EXPECT_EQ(
      message_of(with_line(8, "      20.0      18.0       8.0       0.0       3.0")),
      "bad.dck:8: Data Card Set 8, field Y(5) of station 2 (columns 41-50): found '3.0'; expected blank, "
      "since NUT = 4 offsets per station (the list ends with Y(4) of station 2)");
}

TEST(DeckErrors, AStationWithFewerOffsetsThanNutIsAnError) {
  EXPECT_EQ(
      message_of(with_line(11, "               -12.0     -22.0")),
      "bad.dck:11: Data Card Set 8, field Z(4) of station 3 (columns 31-40): found '          '; expected "
      "the z of the last offset (the keel, or the bottom of a submerged section): a blank here means that "
      "the station has fewer offsets than NUT = 4 offsets per station");
}

TEST(DeckErrors, AnUnknownUnitTripleListsTheAcceptedOnes) {
  EXPECT_EQ(
      message_of(with_line(4, "FEET  LBS   FT-LBS")),
      "bad.dck:4: Data Card Set 4, field WORD/WORD2/WORD3 (columns 1-20): found 'FEET  LBS   FT-LBS  '; "
      "expected one of the unit triples FEET / TONS / FT-TONS, METERS / NEWTON / N-M or METERS / KN / KN-M "
      "(WORD in columns 1-6, WORD2 in 7-12, WORD3 in 13-20)");
}

TEST(DeckErrors, IdampThreeSaysToUseIkedaInATomlHull) {
  EXPECT_EQ(
      message_of(with_line(27, "     2     1     1     1     3")),
      "bad.dck:27: Data Card Set 23, field IDAMP (columns 25-30): found '     3'; expected IDAMP = 1 or 2: "
      "IDAMP = 3 (SMP's unpublished roll-damping tables for classes of ships, Data Card Set 34) is not "
      "supported; use roll_damping = \"ikeda\" in a TOML hull instead");
}

TEST(DeckErrors, AControlThatMustBeDefinedCannotBeBlank) {
  EXPECT_EQ(
      message_of(with_line(27, "           1     1     1     1")),
      "bad.dck:27: Data Card Set 23, field ML (columns 1-6): found '      '; expected ML = 1 or 2 (1 motions "
      "only, 2 motions and loads); ML must be defined");
  EXPECT_NE(message_of(with_line(28, " 1.059D-05    32.174     395.0")).find("field MOD (columns 31-36)"),
            std::string::npos);
}

TEST(DeckErrors, ATabIsAnErrorThatSaysSo) {
  const std::string m = message_of(with_line(7, "     400.0\t50.0"));
  EXPECT_NE(m.find("bad.dck:7: Data Card Set 7, field BEAM (columns 11-20): found '<TAB>50.0     '"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("tabs are not allowed"), std::string::npos) << m;
}

TEST(DeckErrors, CountsMustBePositive) {
  EXPECT_EQ(
      message_of(with_line(5, "     1     5     5     0")),
      "bad.dck:5: Data Card Set 5, field NUT (columns 1-6): found '     1'; expected a count of at least 2 "
      "(offset points per station)");
  EXPECT_NE(message_of(with_line(20, "     3     0     2     2")).find("field NOB (columns 7-12)"),
            std::string::npos);
}

TEST(DeckErrors, LoadsNeedPerStationMass) {
  // Ship 2 has IT = 1; ML = 2 asks for loads.
  const std::string m = message_of(with_line(57, "     2     2     2     2     2     1"));
  EXPECT_NE(m.find("bad.dck:57: Data Card Set 23, field ML (columns 1-6): found '     2'; expected ML = 1"),
            std::string::npos)
      << m;
}

TEST(DeckErrors, TextInColumnsThatNoFieldReadsIsAnError) {
  const std::string m = message_of(with_line(7, "     400.0      50.0     399.0"));
  EXPECT_EQ(
      m,
      "bad.dck:7: Data Card Set 7, field (columns not read) (columns 21-80): found '399.0'; expected blank "
      "(FORMAT (2F10.4) reads columns 1-20 only)");
}

TEST(DeckErrors, AMisspelledIpassIsAnError) {
  EXPECT_NE(
      message_of(with_line(60, "     STPO")).find("bad.dck:60: Data Card Set 2, field IPASS (columns 6-9)"),
      std::string::npos);
}

TEST(DeckErrors, ADeckWithoutTheStopCardIsAnError) {
  std::vector<std::string> lines = good_lines();
  lines.pop_back();
  EXPECT_EQ(
      message_of(join(lines)),
      "bad.dck:60: Data Card Set 2, field IPASS (columns 6-9): found 'end of file'; expected a card of Data "
      "Card Set 2 holding IPASS");
}

TEST(DeckErrors, IxastMustNameASectionWhenEndTermsAreOn) {
  EXPECT_NE(
      message_of(with_line(19, "     9")).find("bad.dck:19: Data Card Set 15, field IXAST (columns 1-6)"),
      std::string::npos);
}

TEST(DeckErrors, IxastBeforeTheLastSectionWithEndTermsIsRefusedBecauseItCountsTheSternTwice) {
  // The first ship has NST = 5 and IEND = 1 (line 27): IXAST must be NST-2 = 3.
  EXPECT_EQ(
      message_of(with_line(19, "     2")),
      "bad.dck:19: Data Card Set 15, field IXAST (columns 1-6): found '     2'; expected IXAST = NST-2 = 3 "
      "(the last section) because IEND = 1 on line 27; another section would count the stern twice");
  // Without end terms (IEND = 2) IXAST is not used and any value is kept as punched.
  std::vector<std::string> lines = good_lines();
  lines[18] = "     2";
  lines[26] = "     2     2     1     1     1";
  EXPECT_EQ(read_deck_text(join(lines), kFile).ships[0].ixast, 2);
}

TEST(DeckErrors, ASetThirtyThreeOnAMotionsOnlyShipIsNotReadAsDampingPercentages) {
  // The second ship has ML = 1, IDAMP = 2, IPRCNT = 1: a Set 33 card after its Set 32 is left over,
  // and the reader expects the next Data Card Set 2 card there.
  std::vector<std::string> lines = good_lines();
  lines.insert(lines.begin() + 59, "      40.0      45.0");
  EXPECT_NE(message_of(join(lines)).find("bad.dck:60: Data Card Set 2, field (columns not read)"),
            std::string::npos);
}

TEST(DeckErrors, AnUnreadableFileIsAnError) { EXPECT_THROW(read_deck("/nonexistent/deck.dck"), InputError); }

}  // namespace
}  // namespace seasweep::io

namespace seasweep::io {
namespace {

TEST(DeckDefaults, ABlankIdampMeansOptionOne) {
  const Deck deck = read_deck_text(with_line(27, "     2     1     1     1"), kFile);
  EXPECT_EQ(deck.ships[0].idamp, 1);
}

TEST(DeckErrors, ABlankSetTwoCardAtTheEndIsReportedAsAMissingStop) {
  EXPECT_EQ(
      message_of(with_line(60, "")),
      "bad.dck:60: Data Card Set 2, field IPASS (columns 6-9): found '    '; expected IPASS = STOP: the deck "
      "ends after this card, so it must be the final Data Card Set 2 card");
}

TEST(DeckErrors, TextAfterTheStopCardIsAnError) {
  EXPECT_NE(message_of(join(good_lines()) + "\n     GOGO\n").find("bad.dck:62: Data Card Set 2"),
            std::string::npos);
  EXPECT_NO_THROW(read_deck_text(join(good_lines()) + "\n\n", kFile));
}

}  // namespace
}  // namespace seasweep::io
