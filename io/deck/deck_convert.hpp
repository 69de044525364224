#pragma once
// Conversion between an SMP deck (deck units, deck order) and the engine's SI ship model.
// This is the io boundary of docs/conventions.md: nothing past it sees feet or long tons.
#include <string>
#include <vector>

#include "engine/ship_model.hpp"
#include "io/deck/deck.hpp"
#include "io/hull_file.hpp"

namespace seasweep::io {

// SI factors of one deck unit system.
struct UnitFactors {
  double length;                                  // m per WORD unit
  double force;                                   // N per WORD2 unit
  double mass() const { return force / length; }  // kg per (force unit s^2 / length unit)
  double moment() const { return force * length; }
};
UnitFactors unit_factors(DeckUnits units);
UnitSystem unit_system(DeckUnits units);

// One ship of a deck in SI. `name` becomes the hull name. Validation problems (offsets,
// station order, mass data) raise InputError naming the deck line and card set.
LoadedShip ship_from_deck(const Ship& ship, const std::string& file, const std::string& name,
                          double water_density);

// Reads every ship of a deck; hull names are the file stem, with "-2", "-3", ... for later ships.
std::vector<LoadedShip> load_deck_ships(const std::string& path, double water_density);

// The deck cards for a ship (its model, report options and THMD). Raises InputError (file = `source`) where
// the deck format cannot hold the model: unequal offset counts (NUT), a whole-ship LCG away from the LCB (Set
// 9 has no LCG), a sectional mass count other than NST, non-integer lambda/H, Ikeda roll damping, or
// [[points]]. `roll_damping = "none"` is written as IDAMP = 2, IPRCNT = 1 with B2 = B3 = 0 spread evenly: the
// same physics.
Ship deck_ship_from_model(const LoadedShip& ship, DeckUnits units, const std::string& source);

}  // namespace seasweep::io
