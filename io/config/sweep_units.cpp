#include "io/config/sweep_units.hpp"

#include <cmath>
#include <numbers>

#include "io/config/sweep_config.hpp"
#include "io/config/toml_fields.hpp"

namespace seasweep::io {

const char* axis_key(SpeedUnit unit) {
  switch (unit) {
    case SpeedUnit::froude_number:
      return "froude_numbers";
    case SpeedUnit::knots:
      return "speeds_kn";
    case SpeedUnit::metres_per_second:
      return "speeds_m_s";
  }
  return "froude_numbers";
}

const char* axis_key(WavelengthUnit unit) {
  switch (unit) {
    case WavelengthUnit::wavelength_ratio:
      return "wavelength_ratios";
    case WavelengthUnit::period_s:
      return "wave_periods_s";
    case WavelengthUnit::frequency_rad_s:
      return "wave_frequencies_rad_s";
  }
  return "wavelength_ratios";
}

namespace {

// The one unit of a group whose key the table holds; `fallback` (the canonical one, so that the
// missing key is reported as before) when it holds none or more than one.
template <class Unit>
Unit one_unit(TomlTable& t, std::initializer_list<Unit> units, Unit fallback) {
  std::vector<Unit> given;
  for (Unit u : units) {
    if (t.holds(axis_key(u))) given.push_back(u);
  }
  if (given.size() > 1) {
    std::string keys;
    for (Unit u : given) keys += (keys.empty() ? "" : ", ") + std::string(axis_key(u));
    t.problem(axis_key(given[1]), "give only one of " + keys);
    return fallback;
  }
  return given.empty() ? fallback : given.front();
}

}  // namespace

UserAxes user_axis_units(TomlTable& conditions) {
  UserAxes a;
  a.speed = one_unit(conditions, {SpeedUnit::froude_number, SpeedUnit::knots, SpeedUnit::metres_per_second},
                     SpeedUnit::froude_number);
  a.wavelength =
      one_unit(conditions,
               {WavelengthUnit::wavelength_ratio, WavelengthUnit::period_s, WavelengthUnit::frequency_rad_s},
               WavelengthUnit::wavelength_ratio);
  return a;
}

double froude_number_of_speed(double speed_m_s, double lpp, double gravity) {
  return speed_m_s / std::sqrt(gravity * lpp);
}

double wavelength_ratio_of_period(double period_s, double lpp, double gravity) {
  return gravity * period_s * period_s / (2.0 * std::numbers::pi) / lpp;
}

double wavelength_ratio_of_frequency(double omega_rad_s, double lpp, double gravity) {
  return 2.0 * std::numbers::pi * gravity / (omega_rad_s * omega_rad_s) / lpp;
}

void convert_user_axes(UserAxes& axes, const std::vector<SweepHull>& hulls, engine::ConditionMatrix& matrix,
                       TomlProblems& problems) {
  const bool speeds = axes.speed != SpeedUnit::froude_number;
  const bool waves = axes.wavelength != WavelengthUnit::wavelength_ratio;
  if ((!speeds && !waves) || hulls.empty()) return;
  const engine::Hull& first = hulls.front().ship.model.hull;
  for (const SweepHull& h : hulls) {
    const engine::Hull& hull = h.ship.model.hull;
    if (hull.lpp() != first.lpp() || hull.gravity() != first.gravity()) {
      problems.add("conditions." + std::string(speeds ? axis_key(axes.speed) : axis_key(axes.wavelength)) +
                   ": hulls '" + hulls.front().name + "' (Lpp " + toml_number(first.lpp()) + " m, g " +
                   toml_number(first.gravity()) + ") and '" + h.name + "' (Lpp " + toml_number(hull.lpp()) +
                   " m, g " + toml_number(hull.gravity()) +
                   ") differ: a speed or a wave period is a different Fn or lambda/L for each; give "
                   "froude_numbers and wavelength_ratios, or one sweep per hull");
      return;
    }
  }
  const double lpp = first.lpp(), g = first.gravity();
  if (speeds) {
    axes.speeds = matrix.froude_numbers;
    const double to_m_s = axes.speed == SpeedUnit::knots ? kKnot : 1.0;
    for (double& v : matrix.froude_numbers) v = froude_number_of_speed(v * to_m_s, lpp, g);
  }
  if (waves) {
    axes.wavelengths = matrix.wavelength_ratios;
    for (double& v : matrix.wavelength_ratios) {
      v = axes.wavelength == WavelengthUnit::period_s ? wavelength_ratio_of_period(v, lpp, g)
                                                      : wavelength_ratio_of_frequency(v, lpp, g);
    }
  }
}

}  // namespace seasweep::io
