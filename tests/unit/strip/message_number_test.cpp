// The numbers of the engine's messages (engine/strip/message_number).
#include "engine/strip/message_number.hpp"

#include <gtest/gtest.h>

namespace seasweep::engine {
namespace {

TEST(MessageNumber, PrintsFourSignificantDigitsInTheShortestForm) {
  EXPECT_EQ(message_number(0.2), "0.2");
  EXPECT_EQ(message_number(3.14159265), "3.142");
  EXPECT_EQ(message_number(1.23456e-5), "1.235e-05");
  EXPECT_EQ(message_number(1234567.0), "1.235e+06");
}

TEST(MessageNumber, TakesOtherPrecisions) {
  EXPECT_EQ(message_number(25.9123, 3), "25.9");
  EXPECT_EQ(message_number(0.01, 3), "0.01");
}

}  // namespace
}  // namespace seasweep::engine
