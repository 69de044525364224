#include "io/config/sweep_config.hpp"

#include <glob.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>

#include "io/axis_match.hpp"
#include "io/config/decimal_range.hpp"
#include "io/config/points_table.hpp"
#include "io/config/sweep_units.hpp"
#include "io/config/toml_fields.hpp"
#include "io/deck/fixed_field.hpp"
#include "io/errors.hpp"
#include "io/hash/sha256.hpp"
#include "io/input_file.hpp"
#include "io/input_limits.hpp"
#include "io/name_check.hpp"

namespace seasweep::io {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> expand(const std::string& pattern) {
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(pattern.c_str(), GLOB_NOSORT, nullptr, &g) == 0) {
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  }
  ::globfree(&g);
  std::sort(out.begin(), out.end());
  return out;
}

std::string axis_limit() {
  return "at most " + std::to_string(kMaxAxisValues) +
         " values per axis (kMaxAxisValues, docs/sweep-config.md \"Limits\")";
}

// A list of numbers, or a range table {start, stop, step} or {start, stop, count} (stop included).
// The number of values is checked against kMaxAxisValues before any is made.
std::vector<double> read_axis(TomlTable& t, const std::string& key, bool positive) {
  std::vector<double> v;
  if (t.holds_table(key)) {
    auto r = t.table(key, true);
    const auto start = r->number("start", true), stop = r->number("stop", true);
    const auto step = r->number("step", false);
    const auto count = r->integer("count", false);
    r->reject_unknown_keys();
    if (!start || !stop) return v;
    if (step.has_value() == count.has_value()) {
      r->problem("step", "give exactly one of step and count");
    } else if (step) {
      if (!(*step > 0.0) || !(*stop >= *start)) {
        r->problem("step", "expected step > 0 and stop >= start");
      } else if (const double n = std::floor((*stop - *start) / *step + 1e-9) + 1.0; !(n <= kMaxAxisValues)) {
        r->problem("step", "found step = " + toml_number(*step) + ", which gives " + toml_number(n) +
                               " values; expected " + axis_limit());
      } else {
        v = range_by_step(*start, *stop, *step);
      }
    } else if (*count < 1 || (*count == 1 && *stop != *start)) {
      r->problem("count", "expected count >= 2 (or 1 with stop = start)");
    } else if (static_cast<unsigned long long>(*count) > kMaxAxisValues) {
      r->problem("count", "found count = " + std::to_string(*count) + "; expected " + axis_limit());
    } else {
      v = range_by_count(*start, *stop, *count);
    }
  } else {
    v = t.numbers(key, true).value_or(std::vector<double>{});
    if (v.empty() && t.numbers(key, false)) t.problem(key, "is empty; expected at least one value");
    if (v.size() > kMaxAxisValues) {
      t.problem(key, "has " + std::to_string(v.size()) + " values; expected " + axis_limit());
      return {};
    }
  }
  std::set<double> seen;
  for (double x : v) {
    if (positive && !(x > 0.0)) t.problem(key, "found " + toml_number(x) + "; expected values > 0");
    if (!seen.insert(x).second) t.problem(key, "repeats " + toml_number(x) + "; expected distinct values");
  }
  return v;
}

const char* treatment_name(engine::IrregularFrequencyMode t) {
  switch (t) {
    case engine::IrregularFrequencyMode::lid:
      return "lid";
    case engine::IrregularFrequencyMode::interpolate:
      return "interpolate";
    case engine::IrregularFrequencyMode::none:
      return "none";
  }
  return "lid";
}

void check_hull_outputs(const SweepConfig& c, TomlProblems& problems) {
  std::map<std::string, std::string> names;
  for (const SweepHull& h : c.hulls) {
    if (auto [it, fresh] = names.emplace(h.name, h.file); !fresh) {
      problems.add("hull name '" + h.name + "' appears twice (" + it->second + " and " + h.file +
                   "); hull names must be unique in a sweep (rename a file or a TOML `name`)");
    }
    if (c.outputs.loads && std::holds_alternative<engine::WholeShipMass>(h.ship.model.mass)) {
      problems.add(
          h.file + ": hull '" + h.name +
          "': outputs.loads needs sectional mass data (Data Card Sets 10-14, IT = 0; "
          "[mass] kind = \"sectional\" in TOML); this hull has whole-ship mass only (Data Card Set 9)");
    }
    if (const auto n = h.ship.model.options.frequency_grid.count;
        n && !c.frequency_count && *n > kMaxFrequencyCount) {
      problems.add(h.file + ": hull '" + h.name + "': " + std::to_string(*n) +
                   " grid frequencies (Data Card Set 21 NFR; "
                   "options.frequency_count in TOML); expected at most " +
                   std::to_string(kMaxFrequencyCount) +
                   " (kMaxFrequencyCount, docs/sweep-config.md \"Limits\")");
    }
    // Option 2's totals B2, B3 are per Froude number of the hull file (Set 32), matched by the axis
    // rule (io/axis_match.hpp) as condition_inputs matches them: another Fn would fail every condition
    // of the hull, after its section table is built.
    if (h.ship.model.roll_damping.model == engine::RollDampingModel::smp_option2) {
      const std::vector<double>& own = h.ship.model.conditions.froude_numbers;
      std::string listed;
      for (double fn : own) listed += (listed.empty() ? "" : ", ") + toml_number(fn);
      for (double fn : c.matrix.froude_numbers) {
        if (axis_position(own, fn)) continue;
        problems.add(
            h.file + ": hull '" + h.name +
            "': viscous roll damping Option 2 (IDAMP = 2; roll_damping = \"smp-option2\" in "
            "TOML) gives B2, B3 per Froude number of the hull file (Data Card Sets 19 and 32: Fn = " +
            listed + "); the sweep's Froude number " + toml_number(fn) + " is not one of them");
      }
    }
    // The strip waves of the relative motion are for zero speed only (docs/theory/point-motion.md §5).
    if (c.model.relative_motion_wave.value_or(h.ship.model.model.relative_motion_wave) ==
        engine::RelativeMotionWave::incident_radiated_diffracted) {
      for (double fn : c.matrix.froude_numbers) {
        if (fn == 0.0) continue;
        problems.add(h.file + ": hull '" + h.name +
                     "': [model] relative_motion_wave = \"incident_radiated_diffracted\" "
                     "is available at Fn 0 only (at speed the strip waves do not vanish in long waves, "
                     "docs/theory/point-motion.md §5); the sweep's Froude number " +
                     toml_number(fn) + " is not 0: sweep it with relative_motion_wave = \"incident\"");
      }
    }
    if (c.outputs.pressures && h.ship.model.options.pressure_sections.empty()) {
      problems.add(h.file + ": hull '" + h.name +
                   "': outputs.pressures needs the sections to evaluate (Data Card Set 29 STPR; "
                   "options.pressure_sections in TOML); none are given");
    }
  }
}

}  // namespace

SweepConfig read_sweep_config(const std::string& path) {
  SweepConfig c;
  c.path = path;
  c.text = read_text_file(path);
  c.sha256 = sha256_hex(c.text);
  const toml::table doc = parse_toml_text(c.text, path);
  TomlProblems problems(path);
  TomlTable root(doc, "", problems);
  const fs::path folder = fs::path(path).parent_path();
  auto resolve = [&](const std::string& p) {
    return fs::path(p).is_absolute() ? p : (folder / p).lexically_normal().string();
  };

  std::vector<std::string> hull_patterns;
  std::optional<double> density;
  if (auto s = root.table("sweep", true)) {
    c.name = s->string("name", false).value_or(fs::path(path).stem().string());
    if (auto why = not_a_plain_stem(c.name)) {
      s->problem("name", "'" + printable(c.name) + "' is not a plain file name (" + *why +
                             "); the default store is NAME.h5 next to the config");
    }
    hull_patterns = s->strings("hulls", false).value_or(std::vector<std::string>{});
    if (hull_patterns.empty())
      s->problem("hulls", "missing or empty; expected the hull files (decks or TOML, globs allowed)");
    const std::string store = s->string("store", false).value_or(c.name + ".h5");
    c.store = resolve(store);
    if (store.empty()) {
      s->problem(
          "store",
          "is empty; expected the store file (relative to the config's folder): every sweep is stored");
    } else if (auto ctrl = control_character(store)) {
      s->problem("store", "holds " + *ctrl + "; expected a file name");
    } else if (fs::is_directory(c.store)) {
      s->problem("store", "'" + c.store + "' is a folder; expected the store file");
    }
    density = s->number("water_density_kg_m3", false);
    if (density && !(*density > 0.0)) s->problem("water_density_kg_m3", "expected a density > 0");
    s->reject_unknown_keys();
  }
  if (auto m = root.table("conditions", true)) {
    c.matrix.headings_deg = read_axis(*m, "headings_deg", false);
    for (double h : c.matrix.headings_deg) {
      if (!(h >= 0.0 && h < 360.0)) {
        m->problem("headings_deg", "found " + toml_number(h) + "; expected headings in [0, 360) degrees (" +
                                       "180 head seas, 90 beam seas; -90 is written 270)");
      }
    }
    c.user_axes = user_axis_units(*m);  // Fn or a speed, lambda/L or a wave period or frequency
    c.matrix.froude_numbers = read_axis(*m, axis_key(c.user_axes.speed), false);
    for (double fn : c.matrix.froude_numbers) {
      if (fn < 0.0)
        m->problem(axis_key(c.user_axes.speed),
                   "found " + toml_number(fn) + "; expected " +
                       (c.user_axes.speed == SpeedUnit::froude_number ? "Froude numbers" : "speeds") +
                       " >= 0");
    }
    c.matrix.wave_steepness = read_axis(*m, "wave_steepness", true);
    c.matrix.wavelength_ratios = read_axis(*m, axis_key(c.user_axes.wavelength), true);
    m->reject_unknown_keys();
  }
  if (auto o = root.table("outputs", false)) {
    c.outputs.motions = o->boolean("motions", false).value_or(true);
    c.outputs.loads = o->boolean("loads", false).value_or(false);
    c.outputs.pressures = o->boolean("pressures", false).value_or(false);
    c.outputs.coefficients = o->boolean("coefficients", false).value_or(false);
    if (!c.outputs.motions)
      o->problem("motions", "motions are always computed and stored; remove the key or set it to true");
    o->reject_unknown_keys();
  }
  if (auto n = root.table("numerics", false)) {
    if (auto p = n->integer("panels_per_segment", false)) {
      if (*p < 0 || *p > kMaxPanelsPerSegment) {
        n->problem("panels_per_segment", "found " + std::to_string(*p) + "; expected 0 (automatic) to " +
                                             std::to_string(kMaxPanelsPerSegment) +
                                             " (kMaxPanelsPerSegment)");
      }
      c.section_options.panels_per_segment = static_cast<int>(*p);
    }
    if (auto f = n->integer("frequency_count", false)) {
      if (*f < 4 || *f > kMaxFrequencyCount) {
        n->problem("frequency_count",
                   "found " + std::to_string(*f) + "; expected 4 to " + std::to_string(kMaxFrequencyCount) +
                       " grid frequencies (kMaxFrequencyCount, docs/sweep-config.md \"Limits\")");
      } else {
        c.frequency_count = static_cast<int>(*f);
      }
    }
    if (auto irr = n->string("irregular_frequencies", false)) {
      for (auto t : {engine::IrregularFrequencyMode::lid, engine::IrregularFrequencyMode::interpolate,
                     engine::IrregularFrequencyMode::none}) {
        if (*irr == treatment_name(t)) c.irregular = t;
      }
      if (!c.irregular)
        n->problem("irregular_frequencies",
                   "found '" + *irr + "'; expected \"lid\", \"interpolate\" or \"none\"");
    }
    if (auto lin = n->string("roll_linearisation", false)) {
      if (*lin == "smp")
        c.solve_options.roll_linearisation = engine::RollLinearisation::smp_maximum;
      else if (*lin == "per-frequency")
        c.solve_options.roll_linearisation = engine::RollLinearisation::per_frequency;
      else
        n->problem("roll_linearisation", "found '" + *lin + "'; expected \"smp\" or \"per-frequency\"");
    }
    if (auto tol = n->number("roll_tolerance_deg", false)) {
      if (!(*tol > 0.0)) n->problem("roll_tolerance_deg", "expected a tolerance > 0 degrees");
      c.solve_options.roll_tolerance = *tol * std::numbers::pi / 180.0;
    }
    if (auto est = n->number("roll_initial_estimate_deg", false)) {
      const double bound = engine::kMaxRollAmplitudeRad * 180.0 / std::numbers::pi;
      if (!(std::isfinite(*est) && *est > 0.0 && *est < bound)) {
        n->problem("roll_initial_estimate_deg",
                   "found " + toml_number(*est) + "; expected a roll amplitude > 0 and < " +
                       toml_number(bound) + " degrees (the damping models' bound)");
      }
      c.solve_options.roll_initial_estimate = *est * std::numbers::pi / 180.0;
    }
    if (auto it = n->integer("roll_max_iterations", false)) {
      if (*it < 1) n->problem("roll_max_iterations", "expected at least 1");
      c.solve_options.roll_max_iterations = static_cast<int>(*it);
    }
    if (auto low = n->number("low_encounter_frequency", false)) {
      if (!(*low > 0.0))
        n->problem("low_encounter_frequency", "expected a threshold > 0 (nondimensional omega_e sqrt(L/g))");
      c.solve_options.low_encounter_frequency = *low;
    }
    n->reject_unknown_keys();
  }
  c.model = read_model_table(root);
  c.points = read_points_table(root);
  root.reject_unknown_keys();

  for (const std::string& pattern : hull_patterns) {
    const std::vector<std::string> files = expand(resolve(pattern));
    if (files.empty())
      problems.add("sweep.hulls: '" + pattern + "' matches no file (paths are relative to " +
                   (folder.empty() ? std::string(".") : folder.string()) + ")");
    for (const std::string& f : files) {
      if (auto problem = input_file_problem(f)) {
        problems.add("hull file: " + f + ": " + *problem);
        continue;
      }
      try {
        const std::string hash = sha256_file(f);
        for (LoadedShip& s : load_hull_file(f, density))
          c.hulls.push_back({s.model.hull.name(), f, hash, std::move(s)});
      } catch (const std::exception& e) {
        problems.add(std::string("hull file: ") + e.what());
      }
    }
  }
  convert_user_axes(c.user_axes, c.hulls, c.matrix, problems);
  check_hull_outputs(c, problems);
  problems.throw_if_any();
  return c;
}

SweepConfig single_file_config(const std::string& hull_file, std::optional<double> water_density) {
  SweepConfig c;
  c.path = hull_file;
  c.text = read_text_file(hull_file);
  c.sha256 = sha256_hex(c.text);
  c.name = fs::path(hull_file).stem().string();
  const std::string hash = c.sha256;
  for (LoadedShip& s : load_hull_file(hull_file, water_density))
    c.hulls.push_back({s.model.hull.name(), hull_file, hash, std::move(s)});
  TomlProblems problems(hull_file);
  for (const SweepHull& h : c.hulls) {
    const engine::ConditionMatrix& m = h.ship.model.conditions;
    if (m.headings_deg.empty() || m.froude_numbers.empty() || m.wave_steepness.empty() ||
        m.wavelength_ratios.empty()) {
      problems.add(
          h.name +
          ": no conditions to run; the file lacks headings, Froude numbers, wave steepnesses or wavelength "
          "ratios (Data Card Sets 16-20; [conditions] in TOML)");
    } else if (const std::size_t most = std::max({m.headings_deg.size(), m.froude_numbers.size(),
                                                  m.wave_steepness.size(), m.wavelength_ratios.size()});
               most > kMaxAxisValues) {
      problems.add(h.name + ": a condition axis (Data Card Sets 16-20; [conditions] in TOML) has " +
                   std::to_string(most) + " values; expected at most " + std::to_string(kMaxAxisValues) +
                   " (kMaxAxisValues, docs/sweep-config.md \"Limits\")");
    } else if (&h == &c.hulls.front()) {
      c.matrix = m;
    } else if (!(m == c.matrix)) {
      problems.add(
          h.name +
          ": its conditions differ from the first ship's; one store holds one condition matrix, so run "
          "such ships from a sweep config or from separate files");
    }
  }
  // A file's own Set 23 (ML = 2, IPRES = 1) asks for its loads and pressures.
  for (const SweepHull& h : c.hulls) {
    c.outputs.loads = c.outputs.loads || h.ship.model.options.loads;
    c.outputs.pressures = c.outputs.pressures || !h.ship.model.options.pressure_sections.empty();
  }
  check_hull_outputs(c, problems);
  problems.throw_if_any();
  c.store = (fs::path(hull_file).parent_path() / (c.name + ".h5")).string();
  return c;
}

std::vector<engine::ShipModel> sweep_ships(const SweepConfig& c) {
  std::vector<engine::ShipModel> ships;
  for (const SweepHull& h : c.hulls) {
    engine::ShipModel m = h.ship.model;
    if (c.frequency_count) m.options.frequency_grid.count = c.frequency_count;
    if (c.irregular) m.options.irregular_frequencies = *c.irregular;
    c.model.apply_to(m.model);
    m.hull = m.hull.with_strip_ends(m.model.strip_ends);
    m.points = merge_points(std::move(m.points), c.points);
    ships.push_back(std::move(m));
  }
  return ships;
}

}  // namespace seasweep::io
