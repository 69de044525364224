#pragma once
// Writes a Deck back as SMP card-deck text in canonical columns (docs/deck-format.md, "Writing"), such that
// read_deck_text(write_deck(d), d.file) == d for every deck d that the reader returned.
#include <string>

#include "io/deck/deck.hpp"

namespace seasweep::io {

// Raises io::InputError (file = deck.file, no line) naming the Data Card Set and field of a value that
// cannot be written in its field so that it reads back exactly, or of a list whose size disagrees with
// its count (e.g. pmas.size() != NMAS).
std::string write_deck(const Deck& deck);

}  // namespace seasweep::io
