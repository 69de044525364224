#include "io/deck/deck_convert.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/hull/hydrostatics.hpp"
#include "io/config/hull_toml.hpp"
#include "io/deck/deck_reader.hpp"
#include "io/deck/deck_writer.hpp"
#include "io/errors.hpp"

namespace seasweep::io {
namespace {

// F10 fields hold about 8 significant digits, so a deck reproduces its TOML's geometry to ~1e-8;
// the integrated hydrostatics then agree to well within 1e-6.
constexpr double kCardPrecision = 1e-6;

void expect_same_hydrostatics(const engine::ShipModel& a, const engine::ShipModel& b,
                              const std::string& what) {
  const engine::Hydrostatics ha = engine::compute_hydrostatics(a.hull, a.mass),
                             hb = engine::compute_hydrostatics(b.hull, b.mass);
  for (const auto& [x, y, name] :
       {std::tuple{ha.volume, hb.volume, "volume"}, std::tuple{ha.kb, hb.kb, "KB"},
        std::tuple{ha.bm_t, hb.bm_t, "BM_T"}, std::tuple{ha.bm_l, hb.bm_l, "BM_L"},
        std::tuple{ha.mass, hb.mass, "mass"}, std::tuple{ha.c55, hb.c55, "C55"},
        std::tuple{ha.c44, hb.c44, "C44"}, std::tuple{ha.origin_from_fp, hb.origin_from_fp, "origin"}}) {
    EXPECT_NEAR(x, y, kCardPrecision * std::abs(y)) << what << ": " << name;
  }
  EXPECT_EQ(a.conditions.headings_deg, b.conditions.headings_deg) << what;
  EXPECT_EQ(a.options.loads, b.options.loads) << what;
}

TEST(DeckConversion, EverySampleDeckReproducesItsTomlHull) {
  int decks = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SEASWEEP_SOURCE_DIR "/configs/decks")) {
    const std::string stem = entry.path().stem().string();
    const engine::ShipModel toml = read_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/" + stem + ".toml");
    const auto ships = load_deck_ships(entry.path().string(), toml.hull.water_density());
    ASSERT_EQ(ships.size(), 1u);
    EXPECT_EQ(ships[0].model.hull.name(), stem);
    expect_same_hydrostatics(ships[0].model, toml, stem);
    ++decks;
  }
  EXPECT_GE(decks, 6);
}

TEST(DeckConversion, FeetAndLongTonsConvertToTheSameSiShip) {
  const LoadedShip toml = load_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml");
  Deck deck;
  deck.ships.push_back(deck_ship_from_model(toml, DeckUnits::kFeetTons, "box-barge.toml"));
  EXPECT_EQ(deck.ships[0].word, "FEET");
  EXPECT_NEAR(deck.ships[0].ell, 100.0 / 0.3048, 1e-4);
  const Deck again = read_deck_text(write_deck(deck), "feet.dck");
  const engine::ShipModel si =
      ship_from_deck(again.ships[0], "feet.dck", "box", toml.model.hull.water_density()).model;
  expect_same_hydrostatics(si, toml.model, "FEET/TONS");
  // A long ton force per (ft/s^2) is 32,690 kg: the sectional masses come back in kg.
  EXPECT_NEAR(unit_factors(DeckUnits::kFeetTons).mass(), 32690.3, 0.1);
}

TEST(DeckConversion, StationsOutOfOrderAreReportedAtTheirCard) {
  const LoadedShip toml = load_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml");
  Deck deck;
  deck.ships.push_back(deck_ship_from_model(toml, DeckUnits::kMetersNewtons, "box-barge.toml"));
  std::swap(deck.ships[0].st1[3], deck.ships[0].st1[4]);
  const Deck bad = read_deck_text(write_deck(deck), "bad.dck");
  try {
    ship_from_deck(bad.ships[0], "bad.dck", "box", 1025.0);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.dck:" + std::to_string(bad.ships[0].lines.first[6]) + ": Data Card Set 6"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("strictly increasing"), std::string::npos) << m;
  }
}

Deck box_barge_deck() {
  const LoadedShip toml = load_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml");
  Deck deck;
  deck.ships.push_back(deck_ship_from_model(toml, DeckUnits::kMetersNewtons, "box-barge.toml"));
  return read_deck_text(write_deck(deck), "box.dck");
}

std::string conversion_error(const Ship& ship, const std::string& name) {
  try {
    ship_from_deck(ship, "box.dck", name, 1025.0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DeckConversion, RefusesAHullNameWithControlCharacters) {
  const Deck deck = box_barge_deck();
  EXPECT_EQ(conversion_error(deck.ships[0], "box"), "");
  for (const std::string& name :
       std::vector<std::string>{"a\tb", "a\nb", "a\rb", "a\x1b[0m", std::string("a\0b", 3)}) {
    const std::string e = conversion_error(deck.ships[0], name);
    EXPECT_NE(e.find("hull name"), std::string::npos) << e;
    EXPECT_NE(e.find("without control characters"), std::string::npos) << e;
  }
}

TEST(DeckConversion, RefusesHeadingsOutsideZeroTo360AtSet18) {
  Deck deck = box_barge_deck();
  deck.ships[0].hdg = {180.0, 270.0};
  EXPECT_EQ(conversion_error(deck.ships[0], "box"), "");
  deck.ships[0].hdg = {-90.0};
  const std::string e = conversion_error(deck.ships[0], "box");
  EXPECT_NE(e.find("Data Card Set 18"), std::string::npos) << e;
  EXPECT_NE(e.find("headings in [0, 360) degrees"), std::string::npos) << e;
}

TEST(DeckConversion, RefusesAMassThatIsNotPositiveAsAnInputError) {
  Deck deck = box_barge_deck();
  for (double& m : deck.ships[0].pmas) m = -m;
  EXPECT_NE(conversion_error(deck.ships[0], "box").find("Data Card Set 10"), std::string::npos);
}

TEST(DeckConversion, RefusesWhatADeckCannotHold) {
  LoadedShip ship = load_hull_toml(SEASWEEP_SOURCE_DIR "/configs/hulls/wigley-1.toml");
  const LoadedShip& toml = ship;
  ship.model.roll_damping.model = engine::RollDampingModel::ikeda;
  EXPECT_THROW(deck_ship_from_model(toml, DeckUnits::kMetersNewtons, "w.toml"), InputError);
  ship.model.roll_damping.model = engine::RollDampingModel::none;
  ship.model.conditions.wave_steepness = {42.5};
  EXPECT_THROW(deck_ship_from_model(toml, DeckUnits::kMetersNewtons, "w.toml"), InputError);
  ship.model.conditions.wave_steepness = {40.0};
  EXPECT_NO_THROW(deck_ship_from_model(toml, DeckUnits::kMetersNewtons, "w.toml"));
  ship.model.model.pitch_restoring_volume_term = true;  // a deck has no card for a model switch
  EXPECT_THROW(deck_ship_from_model(toml, DeckUnits::kMetersNewtons, "w.toml"), InputError);
  ship.model.model = {};
  ship.model.points = {{"bridge", 0.9, 0.0, 0.3, true, false}};  // nor for [[points]]
  try {
    deck_ship_from_model(toml, DeckUnits::kMetersNewtons, "w.toml");
    ADD_FAILURE() << "a hull with [[points]] was written as a deck";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no [[points]]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seasweep::io
