#include "io/axis_match.hpp"

#include <algorithm>
#include <cmath>

namespace seasweep::io {

bool same_axis_value(double value, double on_axis) {
  return std::abs(value - on_axis) <= kAxisTolerance * std::max(1.0, std::abs(on_axis));
}

std::optional<std::size_t> axis_position(const std::vector<double>& axis, double value) {
  for (std::size_t i = 0; i < axis.size(); ++i) {
    if (same_axis_value(value, axis[i])) return i;
  }
  return std::nullopt;
}

}  // namespace seasweep::io
