#include "io/deck/deck_reader.hpp"

#include <cstdint>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <vector>

#include "io/deck/fixed_field.hpp"
#include "io/errors.hpp"
#include "io/input_file.hpp"

namespace seasweep::io {
namespace {

// A list that runs on over as many cards of its set as it needs (the lifted size limits).
struct ListSpec {
  std::function<std::string(std::int64_t)> name;  // field name of entry i (0-based)
  std::int64_t count = 0;
  std::string count_text;  // e.g. "NST = 30", for the message when a card holds more values
  int per_card = 8;
  int width = 10;
  int decimals = 4;
};

std::function<std::string(std::int64_t)> indexed(const std::string& name, const std::string& qualifier = "") {
  return [name, qualifier](std::int64_t i) { return name + "(" + std::to_string(i + 1) + ")" + qualifier; };
}

Field real_field(std::string name, int first_column, int decimals = 4) {
  return Field{std::move(name), first_column, 10, decimals};
}
Field int_field(std::string name, int first_column, int width = 6) {
  return Field{std::move(name), first_column, width, 0};
}

std::string join(std::initializer_list<int> values) {
  std::string s;
  for (const int v : values) s += (s.empty() ? "" : " or ") + std::to_string(v);
  return s;
}

[[noreturn]] void fail(const Card& card, const Field& field, const std::string& expected) {
  throw InputError(InputLocation{std::string(card.file), card.line, card.card_set, field.name,
                                 field.first_column, field.last_column()},
                   field_text(card, field), expected);
}

// Whether columns first..last hold only blanks (the quick test before a message is built).
bool is_blank(const Card& card, int first_column, int last_column) {
  for (int c = first_column; c <= last_column; ++c) {
    if (card.columns[static_cast<std::size_t>(c - 1)] != ' ') return false;
  }
  return true;
}

// The columns after a one-card FORMAT's last field are not read, so they must be blank.
void require_rest_blank(const Card& card, int after_column, const std::string& format) {
  if (is_blank(card, after_column + 1, kCardColumns)) return;
  require_blank(card, after_column + 1, kCardColumns,
                "blank (FORMAT " + format + " reads columns 1-" + std::to_string(after_column) + " only)");
}

// An integer control that must be defined and be one of `allowed`.
int read_choice(const Card& card, const Field& field, std::initializer_list<int> allowed,
                const std::string& meaning) {
  const std::optional<int> v = read_integer(card, field);
  if (!v)
    fail(card, field,
         field.name + " = " + join(allowed) + " (" + meaning + "); " + field.name + " must be defined");
  for (const int a : allowed) {
    if (*v == a) return *v;
  }
  fail(card, field, field.name + " = " + join(allowed) + " (" + meaning + ")");
}

// A count that must be at least `minimum`.
int read_count(const Card& card, const Field& field, int minimum, const std::string& meaning) {
  const std::optional<int> v = read_integer(card, field);
  if (!v || *v < minimum) {
    fail(card, field, "a count of at least " + std::to_string(minimum) + " (" + meaning + ")");
  }
  return *v;
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : file_(file) {
    std::size_t start = 0;
    while (start < text.size()) {
      const std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) {
        lines_.push_back(text.substr(start));
        break;
      }
      lines_.push_back(text.substr(start, end - start));
      start = end + 1;
    }
  }

  Deck read();

 private:
  Card next_card(int card_set, const Field& first_field);
  bool only_blank_lines_follow() const {
    for (std::size_t i = next_; i < lines_.size(); ++i) {
      if (lines_[i].find_first_not_of(" \r") != std::string_view::npos) return false;
    }
    return true;
  }
  std::vector<std::optional<double>> read_reals(int card_set, const ListSpec& spec, int* first_line);
  std::vector<std::optional<int>> read_integers(int card_set, const ListSpec& spec, int* first_line);
  template <class T, class ReadOne>
  std::vector<std::optional<T>> read_list(int card_set, const ListSpec& spec, int* first_line,
                                          ReadOne read_one);
  std::vector<double> read_zero_default_reals(int card_set, const ListSpec& spec, int* first_line);
  std::vector<double> read_switches(int card_set, const ListSpec& spec, int* first_line);

  Ship read_ship(const Card& set2);
  void read_set5(Ship& ship);
  void read_set8(Ship& ship);
  void read_set23(Ship& ship, const Card& set15, const Card& set5);
  void read_damping_sets(Ship& ship);

  std::string file_;
  std::vector<std::string_view> lines_;
  std::size_t next_ = 0;
};

Card Reader::next_card(int card_set, const Field& first_field) {
  if (next_ >= lines_.size()) {
    throw InputError(InputLocation{file_, static_cast<int>(lines_.size()) + 1, card_set, first_field.name,
                                   first_field.first_column, first_field.last_column()},
                     "end of file",
                     "a card of Data Card Set " + std::to_string(card_set) + " holding " + first_field.name);
  }
  const int line = static_cast<int>(next_) + 1;
  return make_card(file_, line, card_set, lines_[next_++]);
}

template <class T, class ReadOne>
std::vector<std::optional<T>> Reader::read_list(int card_set, const ListSpec& spec, int* first_line,
                                                ReadOne read_one) {
  std::vector<std::optional<T>> values;
  // FORTRAN's READ consumes one card even for an empty list.
  const std::int64_t cards = std::max<std::int64_t>(1, (spec.count + spec.per_card - 1) / spec.per_card);
  for (std::int64_t c = 0; c < cards; ++c) {
    const std::int64_t first_index = c * spec.per_card;
    const Field first{spec.name(first_index), 1, spec.width, spec.decimals};
    const Card card = next_card(card_set, first);
    if (c == 0 && first_line != nullptr) *first_line = card.line;
    for (int slot = 0; slot < spec.per_card; ++slot) {
      const std::int64_t i = first_index + slot;
      const int column = slot * spec.width + 1;
      if (i >= spec.count) {
        if (is_blank(card, column, column + spec.width - 1)) continue;
        // A value past the count: the count disagrees with the cards (e.g. NUT with a station's offsets).
        require_blank(card, column, column + spec.width - 1,
                      "blank, since " + spec.count_text +
                          (spec.count > 0 ? " (the list ends with " + spec.name(spec.count - 1) + ")"
                                          : " (the list is empty)"),
                      spec.name(i));
        continue;
      }
      values.push_back(read_one(card, Field{spec.name(i), column, spec.width, spec.decimals}));
    }
    if (is_blank(card, spec.per_card * spec.width + 1, kCardColumns)) continue;
    require_blank(card, spec.per_card * spec.width + 1, kCardColumns,
                  "blank (" + std::to_string(spec.per_card) + " fields of " + std::to_string(spec.width) +
                      " columns per card)");
  }
  return values;
}

std::vector<std::optional<double>> Reader::read_reals(int card_set, const ListSpec& spec, int* first_line) {
  return read_list<double>(card_set, spec, first_line,
                           [](const Card& c, const Field& f) { return read_real(c, f); });
}

std::vector<std::optional<int>> Reader::read_integers(int card_set, const ListSpec& spec, int* first_line) {
  return read_list<int>(card_set, spec, first_line,
                        [](const Card& c, const Field& f) { return read_integer(c, f); });
}

// A blank field is zero (SMP manual III-C, footnote on defaults: only a few variables have one).
std::vector<double> Reader::read_zero_default_reals(int card_set, const ListSpec& spec, int* first_line) {
  std::vector<double> out;
  for (const std::optional<double>& v : read_reals(card_set, spec, first_line))
    out.push_back(v.value_or(0.0));
  return out;
}

// STPR (Set 29) and STLD (Set 30): each "must be defined", 0.0 or 1.0.
std::vector<double> Reader::read_switches(int card_set, const ListSpec& spec, int* first_line) {
  std::vector<double> out;
  const std::vector<std::optional<double>> values =
      read_list<double>(card_set, spec, first_line, [&](const Card& c, const Field& f) {
        const std::optional<double> v = read_real(c, f);
        if (!v || (*v != 0.0 && *v != 1.0)) {
          fail(c, f, f.name.substr(0, f.name.find('(')) + " = 0.0 or 1.0; it must be defined");
        }
        return v;
      });
  for (const std::optional<double>& v : values) out.push_back(*v);
  return out;
}

Deck Reader::read() {
  Deck deck;
  deck.file = file_;
  // SMP manual III-C, Data Card Set 1: FORMAT (3A10).
  {
    const Field name1{"NAME1", 1, 10}, name2{"NAME2", 11, 10}, name3{"NAME3", 21, 10};
    const Card card = next_card(1, name1);
    deck.name_line = card.line;
    deck.name1 = read_text(card, name1);
    deck.name2 = read_text(card, name2);
    deck.name3 = read_text(card, name3);
    require_rest_blank(card, 30, "(3A10)");
  }
  // Data Card Set 2 before each ship, and once more with IPASS = STOP after the last.
  for (;;) {
    const Field ipass_field{"IPASS", 6, 4}, otape_field{"OTAPE", 17, 3}, prntop_field{"PRNTOP", 28, 3};
    const Card card = next_card(2, ipass_field);
    const std::string layout =
        "blank (FORMAT (5X, A4, 7X, A3, 8X, A3): IPASS is columns 6-9, OTAPE 17-19, PRNTOP 28-30)";
    require_blank(card, 1, 5, layout);
    const std::string ipass = read_text(card, ipass_field);
    require_blank(card, 10, 16, layout);
    const std::string otape = read_text(card, otape_field);
    require_blank(card, 20, 27, layout);
    const std::string prntop = read_text(card, prntop_field);
    require_blank(card, 31, kCardColumns, layout);
    if (ipass != "GOGO" && ipass != "STOP" && !ipass.empty()) {
      fail(card, ipass_field, "IPASS = GOGO (or blank) for a ship, or STOP after the last ship");
    }
    if (otape != "NEW" && otape != "OLD" && !otape.empty())
      fail(card, otape_field, "OTAPE = NEW, OLD or blank");
    if (prntop != "MAX" && prntop != "MIN" && !prntop.empty()) {
      fail(card, prntop_field, "PRNTOP = MAX, MIN or blank");
    }
    if (ipass.empty() && only_blank_lines_follow()) {
      fail(card, ipass_field,
           "IPASS = STOP: the deck ends after this card, so it must be the final Data Card Set 2 card");
    }
    if (ipass == "STOP") {
      if (deck.ships.empty()) {
        fail(card, ipass_field, "IPASS = GOGO or blank: a deck needs at least one ship before IPASS = STOP");
      }
      deck.stop_line = card.line;
      break;
    }
    Ship ship = read_ship(card);
    ship.otape = otape.empty() ? "NEW" : otape;
    ship.prntop = prntop.empty() ? "MAX" : prntop;
    deck.ships.push_back(std::move(ship));
  }
  while (next_ < lines_.size()) {
    const Card card = make_card(file_, static_cast<int>(next_) + 1, 2, lines_[next_]);
    ++next_;
    require_blank(card, 1, kCardColumns,
                  "nothing after the final Data Card Set 2 card (IPASS = STOP, line " +
                      std::to_string(deck.stop_line) + ")");
  }
  return deck;
}

void Reader::read_set5(Ship& ship) {
  // SMP manual III-C, Data Card Set 5: FORMAT (4I6).
  const Field nut = int_field("NUT", 1), nst = int_field("NST", 7), nmas = int_field("NMAS", 13),
              it = int_field("IT", 19);
  const Card card = next_card(5, nut);
  ship.lines.first[5] = card.line;
  ship.nut = read_count(card, nut, 2, "offset points per station");
  ship.nst = read_count(card, nst, 3, "stations");
  const std::optional<int> n = read_integer(card, nmas);
  ship.it = read_integer(card, it).value_or(0);
  ship.nmas = n.value_or(0);
  if (ship.it == 0 && ship.nmas != ship.nst) {
    fail(card, nmas, "NMAS = NST = " + std::to_string(ship.nst) + " (IT = 0: one mass point per station)");
  }
  if (ship.it != 0 && ship.nmas != 1 && ship.nmas != 0 && ship.nmas != ship.nst) {
    fail(card, nmas,
         "NMAS = 1 (or blank, or NST) (IT = " + std::to_string(ship.it) + ": mass data for the whole ship)");
  }
  require_rest_blank(card, 24, "(4I6)");
}

void Reader::read_set8(Ship& ship) {
  // SMP manual III-C, Data Card Set 8: for each of the NST-2 sections its Y cards, then its Z cards.
  const std::string count_text = "NUT = " + std::to_string(ship.nut) + " offsets per station";
  for (int k = 0; k < ship.nst - 2; ++k) {
    const std::string of = " of station " + std::to_string(k + 2);
    int y_line = 0;
    int z_line = 0;
    ListSpec y_spec{indexed("Y", of), ship.nut, count_text};
    ListSpec z_spec{indexed("Z", of), ship.nut, count_text};
    std::vector<double> y = read_zero_default_reals(8, y_spec, &y_line);
    if (k == 0) ship.lines.first[8] = y_line;
    const std::vector<std::optional<double>> z = read_reals(8, z_spec, &z_line);
    std::vector<double> zs;
    for (const std::optional<double>& v : z) zs.push_back(v.value_or(0.0));
    // Check the values: y positive, z negative (SMP manual III-C, Data Card Set 8); the last z, at the
    // keel or the bottom of a submerged section, must be punched.
    const auto recheck = [&](int line, const std::string& name, std::int64_t i, const std::string& expected) {
      const int card_in_row = static_cast<int>(i / 8);
      const Card card =
          make_card(file_, line + card_in_row, 8, lines_[static_cast<std::size_t>(line + card_in_row - 1)]);
      fail(card, Field{indexed(name, of)(i), static_cast<int>(i % 8) * 10 + 1, 10, 4}, expected);
    };
    for (int j = 0; j < ship.nut; ++j) {
      if (y[static_cast<std::size_t>(j)] < 0.0)
        recheck(y_line, "Y", j, "y >= 0 (y coordinates are positive)");
      if (zs[static_cast<std::size_t>(j)] > 0.0)
        recheck(z_line, "Z", j, "z <= 0 (z coordinates are negative)");
    }
    if (!z.back()) {
      recheck(z_line, "Z", ship.nut - 1,
              "the z of the last offset (the keel, or the bottom of a submerged section): a blank here means "
              "that the station has fewer offsets than " +
                  count_text);
    }
    ship.y.push_back(std::move(y));
    ship.z.push_back(std::move(zs));
    ship.lines.y.push_back(y_line);
    ship.lines.z.push_back(z_line);
  }
}

void Reader::read_set23(Ship& ship, const Card& set15, const Card& set5) {
  // SMP manual III-C, Data Card Set 23: FORMAT (6I6).
  const Field ml = int_field("ML", 1), iend = int_field("IEND", 7), ibilge = int_field("IBILGE", 13),
              ipres = int_field("IPRES", 19), idamp = int_field("IDAMP", 25),
              iprcnt = int_field("IPRCNT", 31);
  const Card card = next_card(23, ml);
  ship.lines.first[23] = card.line;
  ship.ml = read_choice(card, ml, {1, 2}, "1 motions only, 2 motions and loads");
  if (ship.ml == 2 && ship.it != 0) {
    fail(card, ml,
         "ML = 1: loads (ML = 2) need the mass of each station, IT = 0 in Data Card Set 5 (line " +
             std::to_string(set5.line) + ")");
  }
  ship.iend = read_choice(card, iend, {1, 2}, "1 end terms, 2 none");
  ship.ibilge = read_choice(card, ibilge, {1, 2}, "1 bilge keels, 2 none");
  ship.ipres = read_choice(card, ipres, {1, 2}, "1 pressures, 2 none");
  const std::optional<int> d = read_integer(card, idamp);
  ship.idamp = (!d || *d == 0) ? 1 : *d;  // "IDAMP undefined, program will assume IDAMP = 1"
  if (ship.idamp == 3) {
    fail(card, idamp,
         "IDAMP = 1 or 2: IDAMP = 3 (SMP's unpublished roll-damping tables for classes of ships, Data Card "
         "Set 34) is not supported; use roll_damping = \"ikeda\" in a TOML hull instead");
  }
  if (ship.idamp != 1 && ship.idamp != 2) fail(card, idamp, "IDAMP = 1 (computed), 2 (read in) or blank");
  const std::optional<int> p = read_integer(card, iprcnt);
  if (ship.idamp == 2) {
    ship.iprcnt = read_choice(card, iprcnt, {1, 2}, "with IDAMP = 2: 1 percentages read in, 2 computed");
  } else if (p && *p != 1 && *p != 2 && *p != 0) {
    fail(card, iprcnt, "IPRCNT = 1, 2 or blank (it is only used with IDAMP = 2)");
  } else {
    ship.iprcnt = p.value_or(0);
  }
  require_rest_blank(card, 36, "(6I6)");
  // SMP manual III-C, Data Card Sets 15 and 23: with IEND = 1, IXAST = NST-2, the last section. A
  // smaller IXAST would add the transom terms there while still integrating the strips aft of it,
  // counting the stern twice.
  if (ship.iend == 1 && ship.ixast != ship.nst - 2) {
    fail(set15, Field{"IXAST", 1, 6, 0},
         "IXAST = NST-2 = " + std::to_string(ship.nst - 2) + " (the last section) because IEND = 1 on line " +
             std::to_string(card.line) + "; another section would count the stern twice");
  }
}

void Reader::read_damping_sets(Ship& ship) {
  const std::int64_t sections = ship.nst - 2;
  const std::string nst_text = "NST-2 = " + std::to_string(sections) + " sections";
  if (card_set_present(ship, 25)) {
    // SMP manual III-C, Data Card Set 25: FORMAT (16I5).
    const ListSpec spec{indexed("ITS"), sections, nst_text, 16, 5, 0};
    int line = 0;
    const std::vector<std::optional<int>> its = read_integers(25, spec, &line);
    ship.lines.first[25] = line;
    for (std::size_t i = 0; i < its.size(); ++i) {
      if (!its[i] || *its[i] < 1 || *its[i] > 4) {
        const int card_line = line + static_cast<int>(i / 16);
        const Card card = make_card(file_, card_line, 25, lines_[static_cast<std::size_t>(card_line - 1)]);
        fail(card, Field{spec.name(static_cast<std::int64_t>(i)), static_cast<int>(i % 16) * 5 + 1, 5, 0},
             "ITS = 1, 2, 3 or 4 (the section shape class for eddy making)");
      }
      ship.its.push_back(*its[i]);
    }
  }
  if (card_set_present(ship, 26)) {
    ship.rd = read_zero_default_reals(26, ListSpec{indexed("RD"), sections, nst_text}, &ship.lines.first[26]);
  }
  if (card_set_present(ship, 27)) {
    // SMP manual III-C, Data Card Set 27: FORMAT (2F10.4).
    const Field akell = real_field("AKELL", 1), beamkl = real_field("BEAMKL", 11);
    const Card card = next_card(27, akell);
    ship.lines.first[27] = card.line;
    ship.akell = read_real(card, akell).value_or(0.0);
    ship.beamkl = read_real(card, beamkl).value_or(0.0);
    require_rest_blank(card, 20, "(2F10.4)");
  }
  if (card_set_present(ship, 28)) {
    // SMP manual III-C, Data Card Set 28: NST-2 cards, FORMAT (6F10.4).
    for (std::int64_t k = 0; k < sections; ++k) {
      const std::string of = " of station " + std::to_string(k + 2);
      const Field f[6] = {real_field("RFD" + of, 1),     real_field("DELTAD" + of, 11),
                          real_field("RKCD" + of, 21),   real_field("SD" + of, 31),
                          real_field("COSPHD" + of, 41), real_field("PHID" + of, 51)};
      const Card card = next_card(28, f[0]);
      if (k == 0) ship.lines.first[28] = card.line;
      ship.lines.bilge_keel.push_back(card.line);
      BilgeKeel row;
      row.rfd = read_real(card, f[0]).value_or(0.0);
      row.deltad = read_real(card, f[1]).value_or(0.0);
      row.rkcd = read_real(card, f[2]).value_or(0.0);
      row.sd = read_real(card, f[3]).value_or(0.0);
      row.cosphd = read_real(card, f[4]).value_or(0.0);
      row.phid = read_real(card, f[5]).value_or(0.0);
      require_rest_blank(card, 60, "(6F10.4)");
      ship.bilge_keel.push_back(row);
    }
  }
}

Ship Reader::read_ship(const Card& set2) {
  Ship ship;
  ship.lines.first[2] = set2.line;
  {
    // SMP manual III-C, Data Card Set 3: FORMAT (12A6).
    const Field title{"TITO", 1, 72};
    const Card card = next_card(3, title);
    ship.lines.first[3] = card.line;
    ship.title = read_text(card, title);
    require_rest_blank(card, 72, "(12A6)");
  }
  {
    // SMP manual III-C, Data Card Set 4: FORMAT (2A6, A8).
    const Field word{"WORD", 1, 6}, word2{"WORD2", 7, 6}, word3{"WORD3", 13, 8};
    const Card card = next_card(4, word);
    ship.lines.first[4] = card.line;
    ship.word = read_text(card, word);
    ship.word2 = read_text(card, word2);
    ship.word3 = read_text(card, word3);
    const std::optional<DeckUnits> units = units_from_words(ship.word, ship.word2, ship.word3);
    if (!units) {
      fail(card, Field{"WORD/WORD2/WORD3", 1, 20},
           "one of the unit triples FEET / TONS / FT-TONS, METERS / NEWTON / N-M or METERS / KN / KN-M "
           "(WORD in columns 1-6, WORD2 in 7-12, WORD3 in 13-20)");
    }
    ship.units = *units;
    require_rest_blank(card, 20, "(2A6, A8)");
  }
  read_set5(ship);
  const Card set5 =
      make_card(file_, ship.lines.first[5], 5, lines_[static_cast<std::size_t>(ship.lines.first[5] - 1)]);
  const std::string nst_text = "NST = " + std::to_string(ship.nst) + " stations";
  ship.st1 = read_zero_default_reals(6, ListSpec{indexed("ST1"), ship.nst, nst_text}, &ship.lines.first[6]);
  {
    // SMP manual III-C, Data Card Set 7: FORMAT (2F10.4).
    const Field ell = real_field("ELL", 1), beam = real_field("BEAM", 11);
    const Card card = next_card(7, ell);
    ship.lines.first[7] = card.line;
    ship.ell = read_real(card, ell).value_or(0.0);
    ship.beam = read_real(card, beam).value_or(0.0);
    require_rest_blank(card, 20, "(2F10.4)");
  }
  read_set8(ship);
  if (card_set_present(ship, 9)) {
    // SMP manual III-C, Data Card Set 9: FORMAT (F10.4, 4F10.6, F10.4).
    const Field f[6] = {real_field("TMASS", 1),    real_field("E144", 11, 6), real_field("E155", 21, 6),
                        real_field("E166", 31, 6), real_field("E146", 41, 6), real_field("ZG", 51)};
    const Card card = next_card(9, f[0]);
    ship.lines.first[9] = card.line;
    double* targets[6] = {&ship.tmass, &ship.e144, &ship.e155, &ship.e166, &ship.e146, &ship.zg};
    for (int i = 0; i < 6; ++i) *targets[i] = read_real(card, f[i]).value_or(0.0);
    require_rest_blank(card, 60, "(F10.4, 4F10.6, F10.4)");
  }
  if (card_set_present(ship, 10)) {
    // SMP manual III-C, Data Card Sets 10-14: NMAS values each, FORMAT (8F10.4), in the deck's order.
    const std::string nmas_text = "NMAS = " + std::to_string(ship.nmas) + " mass points";
    const std::pair<const char*, std::vector<double>*> sets[5] = {{"PMAS", &ship.pmas},
                                                                  {"XMAS", &ship.xmas},
                                                                  {"YMAS", &ship.ymas},
                                                                  {"ZMAS", &ship.zmas},
                                                                  {"RRG", &ship.rrg}};
    for (int s = 0; s < 5; ++s) {
      *sets[s].second = read_zero_default_reals(
          10 + s, ListSpec{indexed(sets[s].first), ship.nmas, nmas_text}, &ship.lines.first[10 + s]);
    }
  }
  const Field ixast = int_field("IXAST", 1);
  const Card set15 = next_card(15, ixast);
  {
    // SMP manual III-C, Data Card Set 15: FORMAT (I6); checked against IEND once Set 23 is read.
    ship.lines.first[15] = set15.line;
    ship.ixast = read_integer(set15, ixast).value_or(0);
    require_rest_blank(set15, 6, "(I6)");
  }
  {
    // SMP manual III-C, Data Card Set 16: FORMAT (4I6).
    const Field nok = int_field("NOK", 1), nob = int_field("NOB", 7), noh = int_field("NOH", 13),
                nwstp = int_field("NWSTP", 19);
    const Card card = next_card(16, nok);
    ship.lines.first[16] = card.line;
    ship.nok = read_count(card, nok, 1, "wavelengths");
    ship.nob = read_count(card, nob, 1, "Froude numbers");
    ship.noh = read_count(card, noh, 1, "headings");
    ship.nwstp = read_count(card, nwstp, 1, "wave steepnesses");
    require_rest_blank(card, 24, "(4I6)");
  }
  {
    // SMP manual III-C, Data Card Set 17: NWSTP values, FORMAT (12I6).
    const ListSpec spec{indexed("INWSTP"), ship.nwstp, "NWSTP = " + std::to_string(ship.nwstp), 12, 6, 0};
    int line = 0;
    const std::vector<std::optional<int>> values = read_integers(17, spec, &line);
    ship.lines.first[17] = line;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!values[i] || *values[i] < 1) {
        const int card_line = line + static_cast<int>(i / 12);
        const Card card = make_card(file_, card_line, 17, lines_[static_cast<std::size_t>(card_line - 1)]);
        fail(card, Field{spec.name(static_cast<std::int64_t>(i)), static_cast<int>(i % 12) * 6 + 1, 6, 0},
             "a positive wavelength / wave height ratio (e.g. 50, 80, 110)");
      }
      ship.inwstp.push_back(*values[i]);
    }
  }
  ship.hdg = read_zero_default_reals(
      18, ListSpec{indexed("HDG"), ship.noh, "NOH = " + std::to_string(ship.noh)}, &ship.lines.first[18]);
  ship.fn = read_zero_default_reals(
      19, ListSpec{indexed("FN"), ship.nob, "NOB = " + std::to_string(ship.nob), 5}, &ship.lines.first[19]);
  ship.bam = read_zero_default_reals(
      20, ListSpec{indexed("BAM"), ship.nok, "NOK = " + std::to_string(ship.nok)}, &ship.lines.first[20]);
  {
    // SMP manual III-C, Data Card Set 21: FORMAT (I5, 2F10.4); undefined (blank or zero) → computed.
    const Field nfr{"NFR", 1, 5}, omin = real_field("OMIN", 6), omax = real_field("OMAX", 16);
    const Card card = next_card(21, nfr);
    ship.lines.first[21] = card.line;
    const std::optional<int> n = read_integer(card, nfr);
    if (n && *n < 0) fail(card, nfr, "NFR >= 1, or blank for the program to choose it");
    if (n && *n > 0) ship.nfr = n;
    const std::optional<double> lo = read_real(card, omin), hi = read_real(card, omax);
    if (lo && *lo != 0.0) ship.omin = lo;
    if (hi && *hi != 0.0) ship.omax = hi;
    require_rest_blank(card, 25, "(I5, 2F10.4)");
  }
  {
    // SMP manual III-C, Data Card Set 22: FORMAT (I6); undefined → the program decides.
    const Field irr = int_field("IRR", 1);
    const Card card = next_card(22, irr);
    ship.lines.first[22] = card.line;
    const std::optional<int> v = read_integer(card, irr);
    if (v && *v != 0 && *v != 1 && *v != 2) {
      fail(card, irr, "IRR = 1 (no irregular frequencies), 2 (irregular frequencies) or blank");
    }
    if (v && *v != 0) ship.irr = v;
    require_rest_blank(card, 6, "(I6)");
  }
  read_set23(ship, set15, set5);
  {
    // SMP manual III-C, Data Card Set 24: FORMAT (F10.8, 2F10.4, I6). Always read: GRAV is always needed.
    const Field vny = real_field("VNY", 1, 8), grav = real_field("GRAV", 11), amodl = real_field("AMODL", 21),
                mod = int_field("MOD", 31);
    const Card card = next_card(24, vny);
    ship.lines.first[24] = card.line;
    ship.vny = read_real(card, vny).value_or(0.0);
    ship.grav = read_real(card, grav).value_or(0.0);
    ship.amodl = read_real(card, amodl).value_or(0.0);
    ship.mod = read_choice(card, mod, {1, 2}, "1 laminar, 2 turbulent flow");
    require_rest_blank(card, 36, "(F10.8, 2F10.4, I6)");
  }
  read_damping_sets(ship);
  const std::int64_t sections = ship.nst - 2;
  if (card_set_present(ship, 29)) {
    ship.stpr = read_switches(29, ListSpec{indexed("STPR"), sections, "NST-2 = " + std::to_string(sections)},
                              &ship.lines.first[29]);
  }
  if (card_set_present(ship, 30)) {
    ship.stld =
        read_switches(30, ListSpec{indexed("STLD"), sections - 1, "NST-3 = " + std::to_string(sections - 1)},
                      &ship.lines.first[30]);
  }
  if (card_set_present(ship, 31)) {
    // SMP manual III-C, Data Card Set 31: NHF = NOH·NOB·NWSTP values; undefined (blank or zero) → estimated.
    const std::int64_t nhf = static_cast<std::int64_t>(ship.noh) * ship.nob * ship.nwstp;
    const ListSpec spec{indexed("THMD"), nhf, "NHF = NOH*NOB*NWSTP = " + std::to_string(nhf)};
    for (const std::optional<double>& v : read_reals(31, spec, &ship.lines.first[31])) {
      ship.thmd.push_back(v && *v != 0.0 ? v : std::nullopt);
    }
  }
  // Sets 32 and 33: a (B2, B3) pair per Froude number, four pairs per 8F10.4 card.
  const auto pair_name = [](const char* b2, const char* b3, const std::string& of) {
    return [b2, b3, of](std::int64_t i) {
      return std::string(i % 2 == 0 ? b2 : b3) + "(" + std::to_string(i / 2 + 1) + ")" + of;
    };
  };
  const std::int64_t pairs = 2 * static_cast<std::int64_t>(ship.nob);
  const std::string nob_text = "NOB = " + std::to_string(ship.nob) + " Froude numbers";
  if (card_set_present(ship, 32)) {
    const std::vector<double> v = read_zero_default_reals(
        32, ListSpec{pair_name("B2", "B3", ""), pairs, nob_text}, &ship.lines.first[32]);
    for (std::size_t j = 0; j + 1 < v.size(); j += 2) {
      ship.b2.push_back(v[j]);
      ship.b3.push_back(v[j + 1]);
    }
  }
  if (card_set_present(ship, 33)) {
    for (std::int64_t k = 0; k < sections; ++k) {
      int line = 0;
      const std::vector<double> v = read_zero_default_reals(
          33, ListSpec{pair_name("PB2", "PB3", " of station " + std::to_string(k + 2)), pairs, nob_text},
          &line);
      if (k == 0) ship.lines.first[33] = line;
      std::vector<double> p2, p3;
      for (std::size_t j = 0; j + 1 < v.size(); j += 2) {
        p2.push_back(v[j]);
        p3.push_back(v[j + 1]);
      }
      ship.pb2.push_back(std::move(p2));
      ship.pb3.push_back(std::move(p3));
    }
  }
  return ship;
}

}  // namespace

Deck read_deck_text(std::string_view text, const std::string& file_name) {
  return Reader(text, file_name).read();
}

Deck read_deck(const std::string& path) {
  if (auto problem = input_file_problem(path)) {
    throw InputError(InputLocation{path, 0, 0, "", 0, 0}, "a file that " + *problem,
                     "a readable SMP card deck");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(InputLocation{path, 0, 0, "", 0, 0}, "a file that cannot be opened",
                     "a readable SMP card deck");
  std::ostringstream text;
  text << in.rdbuf();
  return read_deck_text(text.str(), path);
}

}  // namespace seasweep::io
