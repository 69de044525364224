#include "io/deck/fixed_field.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>

#include "io/errors.hpp"

namespace seasweep::io {
namespace {

// An exponent beyond this is out of range for a double whatever the mantissa; clamping it keeps the
// arithmetic in int.
constexpr int kExponentClamp = 100000;

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_printable(char c) { return c >= ' ' && c <= '~'; }

InputLocation location(const Card& card, const std::string& field, int first_column, int last_column) {
  return InputLocation{std::string(card.file), card.line, card.card_set, field, first_column, last_column};
}

std::string_view raw_field(const Card& card, const Field& field) {
  return std::string_view(card.columns)
      .substr(static_cast<std::size_t>(field.first_column - 1), static_cast<std::size_t>(field.width));
}

// Tabs and other control characters are never part of a field.
void check_characters(const Card& card, const std::string& name, int first_column, int last_column) {
  for (int column = first_column; column <= last_column; ++column) {
    const char c = card.columns[static_cast<std::size_t>(column - 1)];
    if (c == '\t') {
      throw InputError(
          location(card, name, first_column, last_column),
          printable(card.columns.substr(static_cast<std::size_t>(first_column - 1),
                                        static_cast<std::size_t>(last_column - first_column + 1))),
          "no tab (column " + std::to_string(column) +
              "): tabs are not allowed in a card deck, since fields are fixed columns; "
              "expand tabs to blanks");
    }
    if (!is_printable(c)) {
      throw InputError(
          location(card, name, first_column, last_column),
          printable(card.columns.substr(static_cast<std::size_t>(first_column - 1),
                                        static_cast<std::size_t>(last_column - first_column + 1))),
          "printable ASCII characters only (column " + std::to_string(column) + ")");
    }
  }
}

struct Trimmed {
  std::size_t begin = 0;  // index of the first non-blank character
  std::size_t end = 0;    // one past the last non-blank character; begin == end when blank
};

Trimmed trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(' ');
  if (b == std::string_view::npos) return {s.size(), s.size()};
  return {b, s.find_last_not_of(' ') + 1};
}

enum class RealStatus { kOk, kSyntax, kRange };

struct ParsedReal {
  RealStatus status = RealStatus::kSyntax;
  double value = 0.0;
  bool has_point = false;
};

// Parses a blank-free Fw.d number: [sign] digits [. digits] [(E|D)[sign]digits | sign digits].
ParsedReal parse_real(std::string_view s, int decimals) {
  ParsedReal out;
  std::size_t i = 0;
  std::string text;  // sign, mantissa digits and the decimal exponent, for from_chars
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
    if (s[i] == '-') text += '-';
    ++i;
  }
  std::size_t digits = 0;
  int fraction_digits = 0;
  while (i < s.size() && is_digit(s[i])) text += s[i++], ++digits;
  if (i < s.size() && s[i] == '.') {
    out.has_point = true;
    ++i;
    while (i < s.size() && is_digit(s[i])) text += s[i++], ++digits, ++fraction_digits;
  }
  if (digits == 0) return out;
  int exponent = 0;
  if (i < s.size()) {
    const char c = s[i];
    if (c == 'E' || c == 'e' || c == 'D' || c == 'd')
      ++i;
    else if (c != '+' && c != '-')
      return out;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
    if (i == s.size()) return out;
    while (i < s.size() && is_digit(s[i])) {
      exponent = std::min(exponent * 10 + (s[i++] - '0'), kExponentClamp);
    }
    if (i != s.size()) return out;
    if (negative) exponent = -exponent;
  }
  exponent -= out.has_point ? fraction_digits : decimals;
  text += 'e' + std::to_string(exponent);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out.value);
  const bool all_zero = text.find_first_of("123456789") >= text.find('e');
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && !std::isfinite(out.value)) ||
      (ec == std::errc() && out.value == 0.0 && !all_zero)) {
    out.status = RealStatus::kRange;
    return out;
  }
  if (ec != std::errc() || end != text.data() + text.size()) return out;
  out.status = RealStatus::kOk;
  return out;
}

std::string format_name(char letter, const Field& field) {
  std::string s(1, letter);
  s += std::to_string(field.width);
  if (letter == 'F') s += "." + std::to_string(field.decimals);
  return s;
}

std::string pad_left(const std::string& s, int width) {
  return std::string(static_cast<std::size_t>(width) - s.size(), ' ') + s;
}

}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '\t') {
      out += "<TAB>";
    } else if (is_printable(c)) {
      out += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "<0x%02X>", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += hex;
    }
  }
  return out;
}

Card make_card(std::string_view file, int line, int card_set, std::string_view text) {
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  Card card{file, line, card_set, std::string()};
  if (text.size() > static_cast<std::size_t>(kCardColumns)) {
    const std::string_view rest = text.substr(static_cast<std::size_t>(kCardColumns));
    if (rest.find_first_not_of(' ') != std::string_view::npos) {
      const std::size_t shown = std::min<std::size_t>(rest.size(), 20);
      throw InputError(location(card, "(beyond column 80)", kCardColumns + 1, static_cast<int>(text.size())),
                       printable(rest.substr(0, shown)) + (shown < rest.size() ? "..." : ""),
                       "nothing beyond column 80 (a card has 80 columns)");
    }
    text = text.substr(0, static_cast<std::size_t>(kCardColumns));
  }
  card.columns = std::string(text);
  card.columns.resize(static_cast<std::size_t>(kCardColumns), ' ');
  return card;
}

std::string field_text(const Card& card, const Field& field) { return printable(raw_field(card, field)); }

std::optional<double> read_real(const Card& card, const Field& field) {
  check_characters(card, field.name, field.first_column, field.last_column());
  const std::string_view raw = raw_field(card, field);
  const Trimmed t = trim(raw);
  if (t.begin == t.end) return std::nullopt;
  const auto where = [&] { return location(card, field.name, field.first_column, field.last_column()); };
  const std::string_view core = raw.substr(t.begin, t.end - t.begin);
  if (core.find(' ') != std::string_view::npos) {
    throw InputError(where(), std::string(raw),
                     "a number without embedded blanks (FORMAT " + format_name('F', field) +
                         "; FORTRAN would read the blanks as zeros)");
  }
  const ParsedReal parsed = parse_real(core, field.decimals);
  if (parsed.status == RealStatus::kSyntax) {
    throw InputError(where(), std::string(raw),
                     "a number (FORMAT " + format_name('F', field) + ", e.g. 1.25, -0.5, 1.0E-5 or 1.0D-5)");
  }
  if (parsed.status == RealStatus::kRange) {
    throw InputError(where(), std::string(raw), "a number whose magnitude a double can hold");
  }
  if (!parsed.has_point && t.end != raw.size()) {
    throw InputError(where(), std::string(raw),
                     "a number with a decimal point, or one right-justified to column " +
                         std::to_string(field.last_column()) + " (without a point FORMAT " +
                         format_name('F', field) + " takes the last " + std::to_string(field.decimals) +
                         " digits as decimals, and FORTRAN reads trailing blanks as zeros)");
  }
  return parsed.value;
}

std::optional<int> read_integer(const Card& card, const Field& field) {
  check_characters(card, field.name, field.first_column, field.last_column());
  const std::string_view raw = raw_field(card, field);
  const Trimmed t = trim(raw);
  if (t.begin == t.end) return std::nullopt;
  const auto where = [&] { return location(card, field.name, field.first_column, field.last_column()); };
  std::string_view core = raw.substr(t.begin, t.end - t.begin);
  const bool negative = core.front() == '-';
  if (core.front() == '+' || core.front() == '-') core.remove_prefix(1);
  int value = 0;
  const auto [end, ec] = std::from_chars(core.data(), core.data() + core.size(), value);
  if (core.empty() || !is_digit(core.front()) || end != core.data() + core.size() ||
      ec == std::errc::invalid_argument) {
    throw InputError(where(), std::string(raw),
                     "an integer (FORMAT " + format_name('I', field) + ", digits with an optional sign)");
  }
  if (ec == std::errc::result_out_of_range) {
    throw InputError(where(), std::string(raw), "an integer that an int can hold");
  }
  if (t.end != raw.size()) {
    throw InputError(where(), std::string(raw),
                     "an integer right-justified to column " + std::to_string(field.last_column()) +
                         " (FORTRAN reads the trailing blanks as zeros)");
  }
  return negative ? -value : value;
}

std::string read_text(const Card& card, const Field& field) {
  check_characters(card, field.name, field.first_column, field.last_column());
  const std::string_view raw = raw_field(card, field);
  const Trimmed t = trim(raw);
  return std::string(raw.substr(t.begin, t.end - t.begin));
}

void require_blank(const Card& card, int first_column, int last_column, const std::string& expected,
                   const std::string& name) {
  if (first_column > last_column) return;
  check_characters(card, name, first_column, last_column);
  const std::string_view raw = std::string_view(card.columns)
                                   .substr(static_cast<std::size_t>(first_column - 1),
                                           static_cast<std::size_t>(last_column - first_column + 1));
  const Trimmed t = trim(raw);
  if (t.begin == t.end) return;
  throw InputError(location(card, name, first_column, last_column),
                   std::string(raw.substr(t.begin, t.end - t.begin)), expected);
}

std::optional<std::string> format_real(double value, const Field& field) {
  if (!std::isfinite(value)) return std::nullopt;
  if (value == 0.0) {
    for (const char* zero : {"0.0", "0.", "0"}) {
      if (static_cast<int>(std::char_traits<char>::length(zero)) <= field.width)
        return pad_left(zero, field.width);
    }
    return std::nullopt;
  }
  // The shortest digits that give `value` back: value = d.ddd × 10^exponent.
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific);
  const std::string_view sci(buffer, static_cast<std::size_t>(result.ptr - buffer));
  const std::size_t e = sci.find('e');
  const bool negative = sci.front() == '-';
  std::string digits;
  for (const char c : sci.substr(0, e)) {
    if (is_digit(c)) digits += c;
  }
  int exponent = 0;
  std::from_chars(sci.data() + e + (sci[e + 1] == '+' ? 2 : 1), sci.data() + sci.size(), exponent);
  const int n = static_cast<int>(digits.size());
  const std::string sign = negative ? "-" : "";
  const std::string tail = digits.substr(1);

  std::string candidates[5];
  if (exponent >= 0) {
    std::string whole = digits.substr(0, static_cast<std::size_t>(std::min(n, exponent + 1)));
    whole.append(static_cast<std::size_t>(std::max(0, exponent + 1 - n)), '0');
    const std::string fraction =
        n > exponent + 1 ? digits.substr(static_cast<std::size_t>(exponent + 1)) : "";
    // A whole number keeps one decimal ("5.0") when it fits, else just its point ("5.").
    candidates[0] = sign + whole + "." + (fraction.empty() ? "0" : fraction);
    candidates[1] = sign + whole + "." + fraction;
  } else {
    const std::string fraction = std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
    candidates[0] = sign + "0." + fraction;
    candidates[1] = sign + "." + fraction;
  }
  candidates[2] = sign + digits.substr(0, 1) + "." + tail + "E" + std::to_string(exponent);
  candidates[3] =
      sign + digits.substr(0, 1) + "." + tail + (exponent < 0 ? "" : "+") + std::to_string(exponent);
  // Implied decimals: the digits without a point are read as digits × 10^(x − d).
  const int implied = exponent - (n - 1) + field.decimals;
  candidates[4] = sign + digits + (implied == 0 ? "" : "E" + std::to_string(implied));
  for (const std::string& c : candidates) {
    if (c.empty() || static_cast<int>(c.size()) > field.width) continue;
    const ParsedReal back = parse_real(c, field.decimals);
    if (back.status == RealStatus::kOk && back.value == value) return pad_left(c, field.width);
  }
  return std::nullopt;
}

std::optional<std::string> format_integer(int value, const Field& field) {
  const std::string s = std::to_string(value);
  if (static_cast<int>(s.size()) > field.width) return std::nullopt;
  return pad_left(s, field.width);
}

std::optional<std::string> format_text(std::string_view text, const Field& field) {
  if (static_cast<int>(text.size()) > field.width) return std::nullopt;
  if (!text.empty() && (text.front() == ' ' || text.back() == ' ')) return std::nullopt;
  for (const char c : text) {
    if (!is_printable(c)) return std::nullopt;
  }
  return std::string(text) + std::string(static_cast<std::size_t>(field.width) - text.size(), ' ');
}

}  // namespace seasweep::io
