#pragma once
// The one rule by which io matches a value to a condition axis (headings, Froude numbers, wave
// steepnesses, wavelength ratios): equal to 1e-9 relative, absolute below 1 (the store writer's
// rule). Axis values are decimal text (cards, TOML) or computed from it (speeds in knots to Froude
// numbers), so one written value can come out a few ulps apart on two paths, and exact equality would
// miss it; values written differently differ far more (a card field holds at most 9 digits).
#include <cstddef>
#include <optional>
#include <vector>

namespace seasweep::io {

inline constexpr double kAxisTolerance = 1e-9;

// Whether `value` is the axis value `on_axis`.
bool same_axis_value(double value, double on_axis);

// The position of `value` on `axis` (the first match), or nullopt.
std::optional<std::size_t> axis_position(const std::vector<double>& axis, double value);

}  // namespace seasweep::io
