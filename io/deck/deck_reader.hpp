#pragma once
// Reads an SMP card deck (SMP manual III-C, Data Card Sets 1-34) into a Deck, with FORTRAN fixed-field
// semantics and SMP's size limits lifted (docs/deck-format.md). Every problem raises io::InputError,
// naming the file, line, Data Card Set, field, columns, the value found and what was expected.
#include <string>
#include <string_view>

#include "io/deck/deck.hpp"

namespace seasweep::io {

// Reads the deck in the file at `path`; Deck::file is `path`.
Deck read_deck(const std::string& path);

// Reads a deck from `text`; `file_name` is used in messages and kept in Deck::file.
Deck read_deck_text(std::string_view text, const std::string& file_name);

}  // namespace seasweep::io
