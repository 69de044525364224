#include "io/deck/fixed_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "io/errors.hpp"

namespace seasweep::io {
namespace {

// The reader rounds each decimal correctly (std::from_chars), as the compiler does a literal; the
// tolerance only guards against a different, equally correct, last bit.
constexpr double kReadTolerance = 1e-12;

Card card_of(const std::string& text) { return make_card("test.dck", 7, 5, text); }

const Field kF104{"X", 1, 10, 4};
const Field kI6{"N", 1, 6, 0};

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FixedField, ShortLinesAreBlankPaddedToEightyColumns) {
  EXPECT_EQ(card_of("12").columns, "12" + std::string(78, ' '));
  EXPECT_EQ(card_of("12\r").columns, "12" + std::string(78, ' '));
}

TEST(FixedField, ABlankRealFieldIsUndefined) { EXPECT_FALSE(read_real(card_of(""), kF104).has_value()); }

TEST(FixedField, ARealWithoutAPointHasImpliedDecimals) {
  EXPECT_NEAR(*read_real(card_of("     12345"), kF104), 1.2345, kReadTolerance);
  EXPECT_NEAR(*read_real(card_of("    -12345"), kF104), -1.2345, kReadTolerance);
  EXPECT_NEAR(*read_real(card_of("     62500"), Field{"E", 1, 10, 6}), 0.0625, kReadTolerance);
}

TEST(FixedField, AnExplicitDecimalPointWinsAnywhereInTheField) {
  EXPECT_NEAR(*read_real(card_of("  123.45  "), kF104), 123.45, kReadTolerance);
  EXPECT_NEAR(*read_real(card_of("12.       "), kF104), 12.0, kReadTolerance);
  EXPECT_NEAR(*read_real(card_of("      -.25"), kF104), -0.25, kReadTolerance);
}

TEST(FixedField, ExponentFormsWithEAndDAreAccepted) {
  EXPECT_NEAR(*read_real(card_of("  1.0E-5  "), kF104), 1.0e-5, kReadTolerance);
  EXPECT_NEAR(*read_real(card_of(" 1.059D-05"), kF104), 1.059e-5, kReadTolerance);
  EXPECT_NEAR(*read_real(card_of("    2.5e+3"), kF104), 2500.0, kReadTolerance);
  EXPECT_NEAR(*read_real(card_of("     1.5-3"), kF104), 1.5e-3, kReadTolerance);
  EXPECT_NEAR(*read_real(card_of("   12345E2"), kF104), 123.45, kReadTolerance);
}

TEST(FixedField, APointlessRealThatIsNotRightJustifiedIsAnError) {
  const std::string m = message_of([] { read_real(card_of("12345     "), kF104); });
  EXPECT_NE(m.find("test.dck:7: Data Card Set 5, field X (columns 1-10): found '12345     '"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("right-justified to column 10"), std::string::npos) << m;
}

TEST(FixedField, NonNumericRealsAndEmbeddedBlanksAreErrors) {
  for (const char* bad :
       {"   abc    ", "   1.2.3  ", "  E5      ", "   -      ", "  1.0E    ", " 1.0 E-5  "}) {
    EXPECT_THROW(read_real(card_of(bad), kF104), InputError) << bad;
  }
}

TEST(FixedField, AnOutOfRangeRealIsAnError) {
  EXPECT_THROW(read_real(card_of("  1.0E9999"), kF104), InputError);
  EXPECT_THROW(read_real(card_of(" 1.0E-9999"), kF104), InputError);
  EXPECT_EQ(*read_real(card_of("  0.0E-999"), kF104), 0.0);
}

TEST(FixedField, IntegersMustBeRightJustified) {
  EXPECT_EQ(*read_integer(card_of("    42"), kI6), 42);
  EXPECT_EQ(*read_integer(card_of("   -42"), kI6), -42);
  EXPECT_FALSE(read_integer(card_of("      "), kI6).has_value());
  const std::string m = message_of([] { read_integer(card_of("42    "), kI6); });
  EXPECT_NE(m.find("field N (columns 1-6): found '42    '; expected an integer right-justified to column 6"),
            std::string::npos)
      << m;
}

TEST(FixedField, NonNumericIntegersAreErrors) {
  for (const char* bad : {"   4.0", "    4a", "  4  2", "     -", "   + 5"}) {
    EXPECT_THROW(read_integer(card_of(bad), kI6), InputError) << bad;
  }
}

TEST(FixedField, TabsAreAnErrorThatSaysSo) {
  const std::string m = message_of([] { read_integer(card_of("\t    4"), kI6); });
  EXPECT_NE(m.find("found '<TAB>    4'"), std::string::npos) << m;
  EXPECT_NE(m.find("tabs are not allowed"), std::string::npos) << m;
}

TEST(FixedField, TextBeyondColumnEightyIsAnError) {
  EXPECT_THROW(card_of(std::string(80, ' ') + "X"), InputError);
  EXPECT_NO_THROW(card_of(std::string(80, ' ') + "   "));
}

TEST(FixedField, TextFieldsAreTrimmed) {
  EXPECT_EQ(read_text(card_of("  GOGO"), Field{"IPASS", 1, 6}), "GOGO");
}

TEST(FixedField, NonBlankUnreadColumnsAreAnError) {
  EXPECT_THROW(require_blank(card_of("     4     X"), 7, 80, "blank"), InputError);
  EXPECT_NO_THROW(require_blank(card_of("     4"), 7, 80, "blank"));
}

// Writes `value` and reads it back with the same field.
double written_and_read(double value, const Field& field) {
  const std::optional<std::string> text = format_real(value, field);
  EXPECT_TRUE(text.has_value()) << value;
  if (!text) return std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(static_cast<int>(text->size()), field.width);
  return *read_real(make_card("w", 1, 1, *text), field);
}

TEST(FixedField, WrittenRealsReadBackExactly) {
  for (const double v : {0.0, 1.2345, -1.2345, 123456.789, 1.0e-5, 1.059e-5, 1.2345e-24, 1.23456e-23, 5.0e6,
                         -0.00000001, 9999999999.0, 1e300, -1e-300, 0.1, 1.0 / 3.0}) {
    const Field f104{"X", 1, 10, 4};
    const std::optional<std::string> text = format_real(v, f104);
    if (text) {
      EXPECT_EQ(written_and_read(v, f104), v) << *text;
    }
  }
  EXPECT_EQ(written_and_read(1.23456e-23, kF104), 1.23456e-23);
  EXPECT_EQ(written_and_read(-0.00000001, Field{"V", 1, 10, 8}), -0.00000001);
}

TEST(FixedField, ARealThatCannotBeWrittenExactlyIsRefused) {
  EXPECT_FALSE(format_real(1.0 / 3.0, kF104).has_value());
  EXPECT_FALSE(format_real(std::nan(""), kF104).has_value());
}

TEST(FixedField, IntegersAndTextAreWrittenInTheirColumns) {
  EXPECT_EQ(*format_integer(42, kI6), "    42");
  EXPECT_FALSE(format_integer(1234567, kI6).has_value());
  EXPECT_EQ(*format_text("GOGO", Field{"IPASS", 6, 4}), "GOGO");
  EXPECT_FALSE(format_text(" GOGO", Field{"IPASS", 6, 6}).has_value());
}

}  // namespace
}  // namespace seasweep::io
