#pragma once
// A small synthetic store layout and synthetic condition results with known numbers, shared by
// the store's unit tests and the store_fixture helper that the Python tests run.
//
// Every floating-point value is exact in binary: element e (row-major over the variable's
// trailing dimensions, re/im interleaved) of kind k for key n is 1000 k + n + e / 1024, where n
// is the condition id (motion k=1, load k=2, pressure k=3, point_motion k=7, relative_motion k=8,
// added_resistance k=9), the (hull, heading, Fn) triple index (encounter_frequency k=4) or the hull
// index (wave_frequency k=5, wavenumber k=6).
// tests/python/store_expected.py repeats these formulas.
#include <cmath>
#include <complex>
#include <cstdint>
#include <string>

#include "engine/strip/condition_result.hpp"
#include "io/store/schema.hpp"

namespace seasweep::testing {

inline double synthetic_value(int kind, std::size_t key, std::size_t element) {
  return 1000.0 * kind + static_cast<double>(key) + static_cast<double>(element) / 1024.0;
}

// splitmix64: incompressible noise for the full-disk test.
inline double noise(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) / 9007199254740992.0;
}

// 2 hulls x 3 headings x 2 Froude numbers x 2 steepnesses = 24 conditions, 4 wavelength ratios,
// loads at 3 cuts, pressures at 4 points; two [[points]] on the first hull, none on the second (which
// then stores no point variables). `variant` changes the config text and hash.
// `pressure_points` enlarges the pressure slab (the full-disk test uses it).
inline io::StoreSpec synthetic_spec(int variant = 0, std::size_t pressure_points = 4) {
  io::StoreSpec s;
  s.config_text =
      "# synthetic sweep config, variant " + std::to_string(variant) +
      "\n# wave steepness \u03bb/H, amplitude \u03b6a (UTF-8 text)\n[sweep]\nheadings = [180, 135, 90]\n";
  s.config_sha256 = variant == 0 ? std::string(64, 'a') : std::string(63, 'a') + std::to_string(variant % 10);
  s.seasweep_version = "0.1.0-test";
  s.headings_deg = {180.0, 135.0, 90.0};
  s.froude_numbers = {0.0, 0.2};
  s.wave_steepness = {50.0, 100.0};
  s.wavelength_ratios = {0.5, 1.0, 1.5, 2.0};
  s.loads = true;
  s.pressures = true;
  const char* names[] = {"wigley_I", "box barge"};
  for (int h = 0; h < 2; ++h) {
    io::HullInfo hull;
    hull.name = names[h];
    hull.title = std::string("synthetic hull ") + names[h];
    hull.input_file = std::string("configs/hulls/") + names[h] + ".toml";
    hull.input_sha256 = std::string(64, static_cast<char>('b' + h));
    hull.attributes = {{"Lpp", 100.0 + 10 * h, "m"},      {"beam", 10.0 + h, "m"}, {"draft", 6.25, "m"},
                       {"displacement", 3.0e6 + h, "kg"}, {"LCB", -0.5, "m"},      {"GM", 1.25 + h, "m"}};
    for (int i = 0; i <= 5; ++i) hull.station_x.push_back(-50.0 + 20.0 * i);
    hull.cut_x = {-30.0, 0.0, 30.0};
    for (std::size_t p = 0; p < pressure_points; ++p) {
      hull.pressure_point_x.push_back(-10.0 + static_cast<double>(p));
      hull.pressure_point_y.push_back(0.5 * static_cast<double>(p));
      hull.pressure_point_z.push_back(-1.0 - 0.25 * static_cast<double>(p));
    }
    if (h == 0) {
      hull.point_name = {"bridge", "bow keel"};
      hull.point_x = {-40.0, -49.5};
      hull.point_y = {2.5, 0.0};
      hull.point_z = {12.0, -6.25};
      hull.point_roles = {"motion", "motion relative"};
    }
    s.hulls.push_back(hull);
  }
  return s;
}

inline engine::ConditionResult synthetic_result(const io::StoreSpec& spec, std::size_t id,
                                                bool noisy = false) {
  const engine::ConditionGrid g = spec.grid();
  const engine::ConditionIndex c = g.index(id);
  const std::size_t nw = spec.wavelength_ratios.size();
  const io::HullInfo& hull = spec.hulls[c.hull];
  const std::size_t triple = (c.hull * g.headings() + c.heading) * g.froude_numbers() + c.froude;
  auto v = [&](int kind, std::size_t key, std::size_t e) {
    return synthetic_value(kind, key, e) + (noisy ? noise(id * 1000003ULL + e * 7919ULL + kind) : 0.0);
  };
  engine::ConditionResult r;
  r.condition_id = id;
  r.condition = {spec.headings_deg[c.heading], spec.froude_numbers[c.froude],
                 spec.wave_steepness[c.steepness]};
  static const engine::ConditionStatus kCycle[] = {engine::ConditionStatus::ok,
                                                   engine::ConditionStatus::ok_with_warnings,
                                                   engine::ConditionStatus::numerical_failure};
  r.status = kCycle[id % 3];
  r.message = "condition " + std::to_string(id);
  for (std::size_t w = 0; w < nw; ++w) {
    r.wave_frequency.push_back(synthetic_value(5, c.hull, w));
    r.wavenumber.push_back(synthetic_value(6, c.hull, w));
    r.encounter_frequency.push_back(synthetic_value(4, triple, w));
    r.low_encounter_frequency.push_back(static_cast<std::uint8_t>((id + w) % 2));
  }
  for (std::size_t e = 0; e < nw * engine::kDegreesOfFreedom; ++e)
    r.motion.push_back({v(1, id, 2 * e), v(1, id, 2 * e + 1)});
  r.n_cuts = hull.cut_x.size();
  for (std::size_t e = 0; e < nw * r.n_cuts * engine::kLoadComponents; ++e)
    r.load.push_back({v(2, id, 2 * e), v(2, id, 2 * e + 1)});
  r.n_pressure_points = hull.pressure_point_x.size();
  for (std::size_t e = 0; e < nw * r.n_pressure_points; ++e)
    r.pressure.push_back({v(3, id, 2 * e), v(3, id, 2 * e + 1)});
  r.n_points = hull.point_name.size();
  for (std::size_t e = 0; e < nw * r.n_points * engine::kPointMotionComponents; ++e)
    r.point_motion.push_back({v(7, id, 2 * e), v(7, id, 2 * e + 1)});
  for (std::size_t e = 0; e < nw * r.n_points; ++e)
    r.relative_motion.push_back({v(8, id, 2 * e), v(8, id, 2 * e + 1)});
  for (std::size_t w = 0; w < nw; ++w) r.added_resistance.push_back(v(9, id, w));
  r.roll.iterations = static_cast<int>(id % 7);
  r.roll.max_roll_amplitude = 0.001 * static_cast<double>(id);
  r.roll.b44_equivalent = 7000.0 + static_cast<double>(id);
  r.roll.converged = id % 2 == 0;
  return r;
}

}  // namespace seasweep::testing
