// Mutation fuzzing of the deck reader (and writer): every mutated deck must end in io::InputError or a
// valid Deck; a crash, a hang or any other exception type is a failure.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <exception>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

#include "io/deck/deck_convert.hpp"
#include "io/deck/deck_reader.hpp"
#include "io/deck/deck_writer.hpp"
#include "io/errors.hpp"

namespace seasweep::io {
namespace {

constexpr std::uint64_t kSeed = 19750201;  // fixed, so that a failure can be replayed
// Mutated decks per seed deck: 10,000 in all, most from the small deck so that the run stays fast under ASan.
constexpr int kSmallDeckMutations = 8000;
constexpr int kLargeDeckMutations = 2000;
constexpr int kMaxMutations = 4;

// The check of one mutated deck: it may raise io::InputError, and nothing else.
// It reads the deck; a deck that reads must also write and read back to the same Deck.
void check_one(const std::string& text) {
  const Deck deck = read_deck_text(text, "fuzz.dck");
  // A deck that reads must also convert to a valid SI model, or end in InputError.
  for (std::size_t i = 0; i < deck.ships.size(); ++i)
    ship_from_deck(deck.ships[i], "fuzz.dck", "fuzz-" + std::to_string(i), 1025.0);
  std::string written;
  Deck again;
  try {
    written = write_deck(deck);
    again = read_deck_text(written, "fuzz.dck");
  } catch (const InputError& e) {
    throw std::logic_error(std::string("a deck that reads does not write and read back: ") + e.what() +
                           "\n---- written ----\n" + written);
  }
  if (!(again == deck)) throw std::logic_error("a deck that reads does not round-trip; written:\n" + written);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::string mutate(const std::string& deck) {
    std::vector<std::string> lines = split_lines(deck);
    const int n = 1 + pick(kMaxMutations);
    for (int m = 0; m < n && !lines.empty(); ++m) mutate_once(lines);
    std::string text = join_lines(lines);
    if (pick(20) == 0 && !text.empty())
      text.resize(static_cast<std::size_t>(pick(static_cast<int>(text.size()))));
    return text;
  }

 private:
  int pick(int n) { return n <= 0 ? 0 : std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  char any_char() {
    static const std::string kChars = "0123456789          ..--++EEDDeXxAZ/\t\r*";
    if (pick(50) == 0) return static_cast<char>(pick(256));
    return kChars[static_cast<std::size_t>(pick(static_cast<int>(kChars.size())))];
  }
  void mutate_once(std::vector<std::string>& lines) {
    const std::size_t l = static_cast<std::size_t>(pick(static_cast<int>(lines.size())));
    std::string& line = lines[l];
    const int column = pick(82);
    switch (pick(10)) {
      case 0:  // flip a character
        if (column < static_cast<int>(line.size()))
          line[static_cast<std::size_t>(column)] = any_char();
        else
          line.resize(static_cast<std::size_t>(column), ' '), line += any_char();
        break;
      case 1:  // insert a character
        line.insert(std::min(line.size(), static_cast<std::size_t>(column)), 1, any_char());
        break;
      case 2:  // delete a character
        if (!line.empty()) line.erase(std::min(line.size() - 1, static_cast<std::size_t>(column)), 1);
        break;
      case 3:  // swap two lines
        std::swap(line, lines[static_cast<std::size_t>(pick(static_cast<int>(lines.size())))]);
        break;
      case 4:  // delete a line
        lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(l));
        break;
      case 5:  // duplicate a line
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(l), line);
        break;
      case 6: {  // put a number-like token into a field
        static const char* kTokens[] = {"0",  "1",   "2",      "3",     "-1",    "99999", "999999",
                                        "1.", "-.5", "1.0E-5", "1E",    "E5",    "-",     ".",
                                        "3",  "  ",  "1D+300", "1.5-3", "12345", "GOGO"};
        const std::string token = kTokens[pick(20)];
        // right-justified in an I5, I6 or F10 field of the card
        const std::size_t width = std::array<std::size_t, 3>{5, 6, 10}[static_cast<std::size_t>(pick(3))];
        const std::size_t field = static_cast<std::size_t>(pick(static_cast<int>(80 / width))) * width;
        const std::size_t at = field + width - std::min(width, token.size());
        if (line.size() < at + token.size()) line.resize(at + token.size(), ' ');
        line.replace(at, token.size(), token);
        break;
      }
      case 7:  // blank a field
        if (line.size() > static_cast<std::size_t>(column)) {
          line.replace(static_cast<std::size_t>(column), std::min<std::size_t>(6, line.size() - column),
                       "      ");
        }
        break;
      case 8:  // truncate a line
        line.resize(std::min(line.size(), static_cast<std::size_t>(column)));
        break;
      default:  // a letter, blank, '.', '-' or 'E' into a numeric column
        if (column < static_cast<int>(line.size())) line[static_cast<std::size_t>(column)] = " .-EA"[pick(5)];
        break;
    }
  }
  std::mt19937_64 rng_;
};

TEST(DeckFuzz, MutatedDecksEndInAnInputErrorOrAValidDeck) {
  const std::string dir = std::string(SEASWEEP_SOURCE_DIR) + "/tests/data/decks/";
  Mutator mutator(kSeed);
  int valid = 0;
  int rejected = 0;
  const std::pair<const char*, int> seeds[] = {{"two_ships_all_sets.dck", kSmallDeckMutations},
                                               {"large_hull_continuation_cards.dck", kLargeDeckMutations}};
  for (const auto& [name, mutations] : seeds) {
    const std::string seed_deck = read_file(dir + name);
    ASSERT_FALSE(seed_deck.empty()) << name;
    ASSERT_NO_THROW(check_one(seed_deck)) << name;
    for (int i = 0; i < mutations; ++i) {
      const std::string text = mutator.mutate(seed_deck);
      try {
        check_one(text);
        ++valid;
      } catch (const InputError&) {
        ++rejected;
      } catch (const std::exception& e) {
        FAIL() << "mutated deck " << i << " of " << name << " raised " << typeid(e).name() << ": " << e.what()
               << "\n---- deck ----\n"
               << text;
      } catch (...) {
        FAIL() << "mutated deck " << i << " of " << name << " raised a non-std exception\n---- deck ----\n"
               << text;
      }
    }
  }
  EXPECT_EQ(valid + rejected, kSmallDeckMutations + kLargeDeckMutations);
  std::cout << valid << " mutated decks read, " << rejected << " rejected with an InputError\n";
  EXPECT_GT(rejected, 0);
  EXPECT_GT(valid, 0);
}

}  // namespace
}  // namespace seasweep::io
