#pragma once
// A number as the engine's warnings and errors print it: the shortest form to a few significant
// digits ("0.2", "1.235e-05"), the same in every message.
#include <string>

namespace seasweep::engine {

std::string message_number(double value, int significant_digits = 4);

}  // namespace seasweep::engine
