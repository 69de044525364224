#include "engine/strip/message_number.hpp"

#include <sstream>

namespace seasweep::engine {

std::string message_number(double value, int significant_digits) {
  std::ostringstream s;
  s.precision(significant_digits);
  s << value;
  return s.str();
}

}  // namespace seasweep::engine
