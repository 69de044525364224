#pragma once
// One SMP card deck as read: Data Card Set 1 and, for each ship, every field of Data Card Sets 2-33,
// in the deck's own units and under the manual's names (SMP manual III-C). docs/deck-format.md gives
// the columns, formats and defaults; io/deck/deck_reader.hpp reads a deck, deck_writer.hpp writes one.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace seasweep::io {

// The unit triples that Data Card Set 4 (WORD, WORD2, WORD3) may name.
enum class DeckUnits {
  kFeetTons,          // FEET / TONS / FT-TONS: long tons force, mass in ton·s²/ft
  kMetersNewtons,     // METERS / NEWTON / N-M (WORD2 is A6, so NEWTON)
  kMetersKilonewtons  // METERS / KN / KN-M
};

// The (WORD, WORD2, WORD3) triple of `units`, as the reader accepts and the writer writes it.
struct UnitWords {
  const char* word;
  const char* word2;
  const char* word3;
};
UnitWords unit_words(DeckUnits units);
// The units that a (WORD, WORD2, WORD3) triple names, or nullopt when it is none of the accepted triples.
std::optional<DeckUnits> units_from_words(const std::string& word, const std::string& word2,
                                          const std::string& word3);

// Line numbers (1-based; 0 = the card set is absent) of the cards of one ship, for later messages.
struct CardLines {
  std::array<int, 35> first{};  // first[n]: the first card of Data Card Set n
  std::vector<int> y;           // Set 8: each station's first Y card (NST-2 entries)
  std::vector<int> z;           // Set 8: each station's first Z card (NST-2 entries)
  std::vector<int> bilge_keel;  // Set 28: each card (NST-2 entries when present)
  bool operator==(const CardLines&) const = default;
};

// One row of Data Card Set 28: a station's bilge keel.
struct BilgeKeel {
  double rfd = 0.0;     // deadrise of the section
  double deltad = 0.0;  // length of the bilge keel along the section (0.0: no bilge keel)
  double rkcd = 0.0;    // distance from the middle of the keel to the x-parallel axis through the CG
  double sd = 0.0;      // distance from the keel root to the waterline, along the contour
  double cosphd = 0.0;  // cosine of the angle between RKCD and the keel
  double phid = 0.0;    // angle (radians) between RKCD and the CG-to-waterline line
  bool operator==(const BilgeKeel&) const = default;
};

// One ship: Data Card Sets 2-33 between two Set 2 cards. Lengths are in WORD units, forces in WORD2
// units, masses in units consistent with them (FEET: ton·s²/ft). Which sets are present follows
// card_set_present(); the fields of an absent set keep their zero / empty values.
//
// Station indexing: ST1 has NST entries; the per-section arrays (Set 8, 25, 26, 28, 29, 33) have NST-2
// entries, entry k (0-based) being station ST1[k+1]; STLD (Set 30) has NST-3 entries, one per section end.
//
// Mass arrays (Sets 10-14) keep the DECK's order (SMP manual III-C, Data Card Set 10): with NMAS = NST,
//   pmas[0] .. pmas[NMAS-3] = stations 2 .. NST-1 (ST1[1] .. ST1[NST-2]),
//   pmas[NMAS-2]            = the reference (first, foremost) station ST1[0],
//   pmas[NMAS-1]            = the aftermost station ST1[NST-1].
// xmas, ymas, zmas and rrg follow the same order; xmas is measured aft from the reference station, so
// xmas[NMAS-2] is 0.0.
struct Ship {
  // Set 2 before this ship. Defaults applied: ipass is always "GOGO" for a ship, otape "NEW" or "OLD",
  // prntop "MAX" or "MIN".
  std::string ipass = "GOGO";
  std::string otape = "NEW";
  std::string prntop = "MAX";
  // Set 3: TITO, columns 1-72, without leading and trailing blanks.
  std::string title;
  // Set 4: the unit words as punched (trimmed); always the triple of `units`.
  std::string word;
  std::string word2;
  std::string word3;
  DeckUnits units = DeckUnits::kFeetTons;
  // Set 5.
  int nut = 0;   // offsets per station, ≥ 2
  int nst = 0;   // stations, ≥ 3
  int nmas = 0;  // NST when it = 0; when it ≠ 0 (unused) 1, NST, or 0 when blank
  int it = 0;    // 0: Sets 10-14 (and 30); ≠ 0: Set 9
  // Set 6: station numbers, FP = 0, AP = 20, foremost first.
  std::vector<double> st1;
  // Set 7.
  double ell = 0.0;   // length between perpendiculars
  double beam = 0.0;  // beam at midships
  // Set 8: y (≥ 0) and z (≤ 0) of the NUT offsets of each of the NST-2 sections, y[k][j] / z[k][j].
  std::vector<std::vector<double>> y;
  std::vector<std::vector<double>> z;
  // Set 9 (it ≠ 0).
  double tmass = 0.0;
  double e144 = 0.0;  // (kxx / Lpp)²
  double e155 = 0.0;  // (kyy / Lpp)²
  double e166 = 0.0;  // (kzz / Lpp)²
  double e146 = 0.0;  // Ixz / (TMASS · ELL²)
  double zg = 0.0;    // CG height above the waterline
  // Sets 10-14 (it = 0), NMAS entries each, in the deck's order (see above).
  std::vector<double> pmas;
  std::vector<double> xmas;
  std::vector<double> ymas;
  std::vector<double> zmas;
  std::vector<double> rrg;
  // Set 15: last section for end terms (ixast = NST-2 when iend = 1; otherwise as punched).
  int ixast = 0;
  // Set 16, each ≥ 1.
  int nok = 0;
  int nob = 0;
  int noh = 0;
  int nwstp = 0;
  // Sets 17-20.
  std::vector<int> inwstp;  // NWSTP wavelength / wave height ratios, each ≥ 1
  std::vector<double> hdg;  // NOH headings, degrees, 180 = head seas
  std::vector<double> fn;   // NOB Froude numbers
  std::vector<double> bam;  // NOK wavelength / Lpp ratios
  // Set 21: nullopt = undefined (blank or zero), the program computes the value.
  std::optional<int> nfr;
  std::optional<double> omin;
  std::optional<double> omax;
  // Set 22: 1 or 2; nullopt = undefined, the program decides.
  std::optional<int> irr;
  // Set 23 (IDAMP's default 1 applied; IDAMP = 3 is rejected by the reader).
  int ml = 0;      // 1 motions, 2 motions and loads (requires it = 0)
  int iend = 0;    // 1 end terms, 2 none
  int ibilge = 0;  // 1 bilge keels, 2 none
  int ipres = 0;   // 1 pressures (Set 29), 2 none
  int idamp = 1;   // 1 computed roll damping, 2 damping coefficients read (Set 32)
  int iprcnt = 0;  // with idamp = 2: 1 percentages read (Set 33), 2 computed; otherwise 0, 1 or 2
  // Set 24.
  double vny = 0.0;    // kinematic viscosity
  double grav = 0.0;   // gravitational acceleration, > 0
  double amodl = 0.0;  // submerged length
  int mod = 0;         // 1 laminar, 2 turbulent
  // Sets 25-26 (computes_roll_damping): NST-2 entries each.
  std::vector<int> its;    // section shape class 1-4
  std::vector<double> rd;  // bilge radius
  // Sets 27-28 (computes_roll_damping and ibilge = 1).
  double akell = 0.0;                 // total bilge-keel length
  double beamkl = 0.0;                // maximum bilge-keel width
  std::vector<BilgeKeel> bilge_keel;  // NST-2 rows
  // Set 29 (ipres = 1): NST-2 entries, each 0.0 or 1.0.
  std::vector<double> stpr;
  // Set 30 (it = 0): NST-3 entries, each 0.0 or 1.0.
  std::vector<double> stld;
  // Set 31 (computes_roll_damping): NHF = NOH·NOB·NWSTP roll-amplitude estimates, radians, wave slope
  // varying fastest, then Froude number, then heading; nullopt = undefined (blank or zero).
  std::vector<std::optional<double>> thmd;
  // Set 32 (idamp = 2): NOB entries each.
  std::vector<double> b2;
  std::vector<double> b3;
  // Set 33 (ml = 2, idamp = 2, iprcnt = 1): pb2[k][j], pb3[k][j] for section k (NST-2) and Froude number j
  // (NOB).
  std::vector<std::vector<double>> pb2;
  std::vector<std::vector<double>> pb3;

  CardLines lines;
  bool operator==(const Ship&) const = default;
};

struct Deck {
  std::string file;  // the name given to the reader, for messages
  // Set 1: user's name, code and telephone extension, trimmed.
  std::string name1;
  std::string name2;
  std::string name3;
  int name_line = 0;  // line of the Set 1 card
  std::vector<Ship> ships;
  int stop_line = 0;  // line of the final Set 2 card (IPASS = STOP)
  bool operator==(const Deck&) const = default;
};

// Whether the program computes viscous roll damping (Option 1, or Option 2 Method 2): Sets 25, 26, 31.
bool computes_roll_damping(const Ship& ship);

// Whether Data Card Set `card_set` (3-34) is present for `ship`, given the fields read before it
// (SMP manual III-C and Table 3; the decisions are in docs/deck-format.md). Set 34 is never present:
// IDAMP = 3 is not supported.
bool card_set_present(const Ship& ship, int card_set);

}  // namespace seasweep::io
