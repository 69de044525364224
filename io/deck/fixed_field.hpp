#pragma once
// FORTRAN fixed-field cards: reading and writing the Iw, Fw.d and Aw fields of SMP's card decks.
// The rules are those of docs/deck-format.md ("Fields"); every problem raises io::InputError.
#include <optional>
#include <string>
#include <string_view>

namespace seasweep::io {

// A punched card has 80 columns; shorter lines are blank-padded.
inline constexpr int kCardColumns = 80;

// One card (line) of a deck, as read for a given Data Card Set.
struct Card {
  std::string_view file;  // file name, for messages; must outlive the card
  int line = 0;           // 1-based line number in the file
  int card_set = 0;       // the Data Card Set being read
  std::string columns;    // exactly kCardColumns characters, blank-padded
};

// One field of a FORMAT: a name for messages, its first column (1-based), its width, and for Fw.d
// the number d of implied decimals.
struct Field {
  std::string name;
  int first_column = 1;
  int width = 0;
  int decimals = 0;
  int last_column() const { return first_column + width - 1; }
};

// Makes the card for `text` (one line without its newline; a trailing carriage return is dropped).
// Text beyond column 80 is an error; the characters inside the 80 columns are checked field by field.
Card make_card(std::string_view file, int line, int card_set, std::string_view text);

// Fw.d: blank → nullopt. Without a decimal point the last d digits are decimals (F10.4 reads "12345" as
// 1.2345) and the number must then be right-justified; an explicit point wins. E and D exponents, and
// FORTRAN's sign-only exponent ("1.5-3"), are accepted.
std::optional<double> read_real(const Card& card, const Field& field);

// Iw: blank → nullopt. The integer must end in the field's last column (FORTRAN reads trailing blanks
// as zeros, so a left-justified integer would be misread).
std::optional<int> read_integer(const Card& card, const Field& field);

// Aw: the field's text with leading and trailing blanks removed (text may sit anywhere in its field).
std::string read_text(const Card& card, const Field& field);

// Columns that no field of the FORMAT reads must be blank; `expected` says why, `name` is the field
// named in the message.
void require_blank(const Card& card, int first_column, int last_column, const std::string& expected,
                   const std::string& name = "(columns not read)");

// The text of `field` on `card`, made printable, for messages.
std::string field_text(const Card& card, const Field& field);

// Writing. Each returns the field's text, exactly field.width characters, or nullopt when the value
// cannot be written in the width so that read_real / read_integer / read_text give it back exactly.
std::optional<std::string> format_real(double value, const Field& field);
std::optional<std::string> format_integer(int value, const Field& field);
std::optional<std::string> format_text(std::string_view text, const Field& field);  // left-justified

// `text` with tabs and other unprintable bytes spelled out, for messages.
std::string printable(std::string_view text);

}  // namespace seasweep::io
