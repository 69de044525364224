#pragma once
// What the exports share (docs/exports.md): the choice of hulls and of a wave steepness, a hull's
// water density and gravity, phases of complex amplitudes, exact number formatting, and the
// conversion from the program frame to the forward-port axes that WAMIT and OrcaFlex use.
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "io/store/reader.hpp"

namespace seasweep::io {

inline constexpr const char* kExportModeNames[engine::kDegreesOfFreedom] = {"surge", "sway",  "heave",
                                                                            "roll",  "pitch", "yaw"};

// Program frame (x aft, y starboard, z up) to forward-port axes (x forward, y port, z up): a
// rotation by 180 deg about z, so mode i of a vector (motion, force, moment) is multiplied by
// kForwardPortSign[i], T = diag(-1, -1, +1, -1, -1, +1), and a matrix A becomes T A T
// (docs/exports.md, "Frame").
inline constexpr std::array<double, engine::kDegreesOfFreedom> kForwardPortSign = {-1.0, -1.0, 1.0,
                                                                                   -1.0, -1.0, 1.0};

// WAMIT's beta and OrcaFlex's vessel-relative wave direction (the direction the waves travel to,
// from the forward x axis towards port) equal SeaSweep's heading mu: both wave-number vectors are
// k (cos mu, sin mu) in forward-port axes (docs/exports.md, "Wave direction").
inline double forward_port_wave_direction_deg(double heading_deg) { return heading_deg; }

// Phase lag -arg x and phase lead arg x in degrees, in (-180, 180]; 0 for a zero amplitude (whose
// argument is meaningless) and NaN for NaN.
double phase_lag_deg(std::complex<double> x);
double phase_lead_deg(std::complex<double> x);

// The hulls an export covers, in store order: every hull when `hull` is empty, else the one of
// that name; a ConfigError names the store and lists its hulls when there is none.
std::vector<std::size_t> select_hulls(const StoreSpec& spec, const std::string& store_path,
                                      const std::string& hull);

// The index of the store's wave steepness `value` (lambda/H, compared to 1e-9 relative); a
// ConfigError names the store and lists its values when there is none.
std::size_t find_wave_steepness(const StoreSpec& spec, const std::string& store_path, double value);
// The same for a Froude number and for a heading in degrees.
std::size_t find_froude_number(const StoreSpec& spec, const std::string& store_path, double value);
std::size_t find_heading(const StoreSpec& spec, const std::string& store_path, double value);

// A hull's numeric attribute (hull_attributes(): "water_density", "gravity", "origin_from_fp", ...),
// or `fallback` when the store lacks it.
double hull_attribute(const HullInfo& hull, const std::string& name, double fallback);

// A committed condition with data: done, and status ok or ok with warnings (a failed condition is
// committed with NaN data).
bool holds_data(const StoredCondition& c);

// The shortest text that reads back as the same double (std::to_chars: 0.15, not
// 0.14999999999999999), and "nan" for any NaN.
std::string format_exact(double value);
// `digits` significant digits (at most 17), or format_exact's shortest round trip when digits <= 0.
std::string format_significant(double value, int digits);
// A number for a message or a file name: "%g".
std::string format_short(double value);
// The shortest text that reads back as exactly `value` (std::to_chars): for file names, where two
// axis values that "%g" prints alike (Fn 0.1 and 0.1000001) must not share a name.
std::string format_round_trip(double value);

// A CSV text cell (hull names, messages; never numbers): text that begins with '=', '+', '-', '@',
// a tab or a carriage return gets a leading single quote, so that a spreadsheet shows it as text
// instead of running it as a formula (the OWASP "CSV injection" rule); then RFC 4180 quoting, for
// a cell with a comma, quote or line break.
std::string csv_text(const std::string& text);

}  // namespace seasweep::io
