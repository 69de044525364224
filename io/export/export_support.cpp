#include "io/export/export_support.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string_view>

#include "io/axis_match.hpp"
#include "io/errors.hpp"

namespace seasweep::io {
namespace {

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

// (-180, 180]: atan2 gives [-180, 180]; -180 and 180 are the same phase.
double principal(double deg) { return deg <= -180.0 ? deg + 360.0 : deg; }

}  // namespace

double phase_lead_deg(std::complex<double> x) {
  if (std::isnan(x.real()) || std::isnan(x.imag())) return std::nan("");
  if (x == std::complex<double>(0.0, 0.0)) return 0.0;
  return principal(degrees(std::arg(x)));
}

double phase_lag_deg(std::complex<double> x) {
  const double lead = phase_lead_deg(x);
  return std::isnan(lead) || lead == 0.0 ? lead : principal(-lead);
}

std::vector<std::size_t> select_hulls(const StoreSpec& spec, const std::string& store_path,
                                      const std::string& hull) {
  std::vector<std::size_t> out;
  for (std::size_t h = 0; h < spec.hulls.size(); ++h) {
    if (hull.empty() || spec.hulls[h].name == hull) out.push_back(h);
  }
  if (out.empty()) {
    std::string names;
    for (const HullInfo& h : spec.hulls) names += (names.empty() ? "" : ", ") + h.name;
    throw ConfigError(store_path + ": the store has no hull '" + hull + "' (its hulls: " + names + ")");
  }
  return out;
}

namespace {

std::size_t find_axis_value(const std::vector<double>& axis, const std::string& what,
                            const std::string& store_path, double value) {
  std::string values;
  for (std::size_t i = 0; i < axis.size(); ++i) {
    if (same_axis_value(value, axis[i])) return i;
    values += (values.empty() ? "" : ", ") + format_short(axis[i]);
  }
  throw ConfigError(store_path + ": the store has no " + what + " " + format_short(value) +
                    " (its values: " + values + ")");
}

}  // namespace

std::size_t find_wave_steepness(const StoreSpec& spec, const std::string& store_path, double value) {
  return find_axis_value(spec.wave_steepness, "wave steepness lambda/H =", store_path, value);
}

std::size_t find_froude_number(const StoreSpec& spec, const std::string& store_path, double value) {
  return find_axis_value(spec.froude_numbers, "Froude number", store_path, value);
}

std::size_t find_heading(const StoreSpec& spec, const std::string& store_path, double value) {
  return find_axis_value(spec.headings_deg, "heading (deg)", store_path, value);
}

double hull_attribute(const HullInfo& hull, const std::string& name, double fallback) {
  for (const NumericAttribute& a : hull.attributes) {
    if (a.name == name && !std::isnan(a.value)) return a.value;
  }
  return fallback;
}

bool holds_data(const StoredCondition& c) {
  return c.done &&
         (c.status == engine::ConditionStatus::ok || c.status == engine::ConditionStatus::ok_with_warnings);
}

std::string format_exact(double value) {
  if (std::isnan(value)) return "nan";
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

std::string format_significant(double value, int digits) {
  if (digits <= 0) return format_exact(value);
  if (std::isnan(value)) return "nan";
  char buf[64];
  const auto r =
      std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, std::min(digits, 17));
  return std::string(buf, r.ptr);
}

std::string format_short(double value) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

std::string format_round_trip(double value) {
  if (std::isnan(value)) return "nan";
  char buf[40];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, end);
}

std::string csv_text(const std::string& text) {
  const std::string cell =
      !text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string_view::npos ? "'" + text
                                                                                                 : text;
  if (cell.find_first_of(",\"\r\n") == std::string::npos) return cell;
  std::string out = "\"";
  for (char c : cell) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace seasweep::io
