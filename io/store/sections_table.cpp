#include "io/store/sections_table.hpp"

#include <functional>

namespace seasweep::io {

HullTable sections_table(const engine::PreparedHull& hull) {
  const engine::SectionTable& table = hull.table;
  const std::size_t ns = table.section_count(), nf = table.omegas().size();
  HullTable t;
  t.group = kSectionsTable;
  t.dims.push_back({"section", ns, {}, "", ""});
  t.dims.push_back({"section_frequency", nf, table.omegas(), "rad s-1",
                    "frequency of the 2-D section solutions (the encounter-frequency grid)"});
  NamedArray station{
      "section_station", {"section"}, "1", "index of the section's station in `station` (0-based)", {}};
  NamedArray begin{
      "strip_begin_x", {"section"}, "m", "forward end of the section's strip, store frame (x aft)", {}};
  NamedArray end{"strip_end_x", {"section"}, "m", "aft end of the section's strip, store frame (x aft)", {}};
  for (std::size_t s = 0; s < ns; ++s) {
    station.values.push_back(static_cast<double>(hull.hull.strips().at(s).station));
    begin.values.push_back(hull.model.spans.at(s).x_begin);
    end.values.push_back(hull.model.spans.at(s).x_end);
  }
  for (NamedArray* a : {&station, &begin, &end}) t.arrays.push_back(std::move(*a));
  using Coefficients = engine::SectionCoefficients;
  struct Column {
    const char* name;
    const char* units;
    const char* long_name;
    std::function<double(const Coefficients&)> get;
  };
  const Column columns[] = {
      {"a22", "kg m-1", "sway added mass per unit length", [](const Coefficients& c) { return c.a22; }},
      {"a33", "kg m-1", "heave added mass per unit length", [](const Coefficients& c) { return c.a33; }},
      {"a44", "kg m", "roll added moment of inertia per unit length, about O",
       [](const Coefficients& c) { return c.a44; }},
      {"a24", "kg", "sway force per roll acceleration, per unit length, about O",
       [](const Coefficients& c) { return c.a24; }},
      {"a42", "kg", "roll moment per sway acceleration, per unit length, about O",
       [](const Coefficients& c) { return c.a42; }},
      {"b22", "kg m-1 s-1", "sway damping per unit length", [](const Coefficients& c) { return c.b22; }},
      {"b33", "kg m-1 s-1", "heave damping per unit length", [](const Coefficients& c) { return c.b33; }},
      {"b44", "kg m s-1", "roll damping per unit length, about O",
       [](const Coefficients& c) { return c.b44; }},
      {"b24", "kg s-1", "sway force per roll velocity, per unit length, about O",
       [](const Coefficients& c) { return c.b24; }},
      {"b42", "kg s-1", "roll moment per sway velocity, per unit length, about O",
       [](const Coefficients& c) { return c.b42; }},
  };
  for (const Column& col : columns) {
    NamedArray a{col.name, {"section", "section_frequency"}, col.units, col.long_name, {}};
    a.values.reserve(ns * nf);
    for (std::size_t s = 0; s < ns; ++s) {
      // What strip theory reads at the grid frequency (cells of an interpolated band replaced).
      for (std::size_t f = 0; f < nf; ++f)
        a.values.push_back(col.get(table.coefficients(s, table.omegas()[f])));
    }
    t.arrays.push_back(std::move(a));
  }
  NamedArray flag{"interpolated",
                  {"section", "section_frequency"},
                  "1",
                  "1 where the irregular-frequency remedy 'interpolate' replaced the solve by interpolation",
                  {}};
  for (std::size_t s = 0; s < ns; ++s) {
    for (std::size_t f = 0; f < nf; ++f) flag.values.push_back(table.interpolated(s, f) ? 1.0 : 0.0);
  }
  t.arrays.push_back(std::move(flag));
  return t;
}

}  // namespace seasweep::io
