#include "io/report/motion_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "io/export/export_support.hpp"

namespace seasweep::io {
namespace {

constexpr const char* kModeNames[engine::kDegreesOfFreedom] = {"surge", "sway",  "heave",
                                                               "roll",  "pitch", "yaw"};

double lag_deg(std::complex<double> x) { return -std::arg(x) * 180.0 / std::numbers::pi; }

// The shortest text that reads back as the same double (std::to_chars).
std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

void print_motion_table(std::ostream& out, const std::string& hull, const engine::ConditionResult& r,
                        const std::vector<double>& ratios) {
  char line[512];
  out << hull << ": heading " << shortest(r.condition.heading_deg) << " deg, Fn "
      << shortest(r.condition.froude_number) << ", lambda/H " << shortest(r.condition.wave_steepness) << "  ["
      << engine::status_name(r.status) << "]\n";
  if (!r.message.empty()) out << "  note: " << r.message << "\n";
  out << "  lambda/L  omega_e     surge         sway          heave         roll          pitch         "
         "yaw\n";
  out << "            rad/s    amp    lag    amp    lag    amp    lag    amp    lag    amp    lag    amp    "
         "lag\n";
  for (std::size_t w = 0; w < ratios.size(); ++w) {
    std::snprintf(line, sizeof line, "  %7.3f %8.4f%s", ratios[w], r.encounter_frequency[w],
                  r.low_encounter_frequency[w] ? "*" : " ");
    out << line;
    for (int j = 0; j < engine::kDegreesOfFreedom; ++j) {
      const auto x = r.motion[w * engine::kDegreesOfFreedom + j];
      std::snprintf(line, sizeof line, " %6.3f %6.1f", std::abs(x), lag_deg(x));
      out << line;
    }
    out << "\n";
  }
  if (std::any_of(r.low_encounter_frequency.begin(), r.low_encounter_frequency.end(),
                  [](auto f) { return f != 0; })) {
    out << "  * |omega_e| below the validity threshold: results unrealistic (SMP manual)\n";
  }
}

void write_motion_csv(std::ostream& out, const std::string& hull, const engine::ConditionResult& r,
                      const std::vector<double>& ratios, bool header) {
  if (header) {
    out << "hull,heading_deg,froude_number,wave_steepness,wavelength_ratio,encounter_frequency,dof,amplitude,"
           "phase_lag_deg,real,imag,"
           "status\n";
  }
  const std::string prefix = csv_text(hull) + "," + shortest(r.condition.heading_deg) + "," +
                             shortest(r.condition.froude_number) + "," +
                             shortest(r.condition.wave_steepness) + ",";
  for (std::size_t w = 0; w < ratios.size(); ++w) {
    for (int j = 0; j < engine::kDegreesOfFreedom; ++j) {
      const auto x = r.motion[w * engine::kDegreesOfFreedom + j];
      out << prefix << shortest(ratios[w]) << ',' << shortest(r.encounter_frequency[w]) << ','
          << kModeNames[j] << ',' << shortest(std::abs(x)) << ',' << shortest(lag_deg(x)) << ','
          << shortest(x.real()) << ',' << shortest(x.imag()) << ',' << engine::status_name(r.status) << '\n';
    }
  }
}

}  // namespace seasweep::io
