#include "io/export/wamit_export.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <numeric>

#include "io/errors.hpp"
#include "io/export/export_support.hpp"

namespace seasweep::io {
namespace {

constexpr int kModes = engine::kDegreesOfFreedom;
constexpr std::size_t kMatrix = kModes * kModes;
// A Froude number this small is zero speed (the axis holds the config's values).
constexpr double kZeroFroude = 1e-12;
// At zero speed the radiation problem does not depend on the heading, so every heading's A and B
// must agree to rounding; a larger difference is reported.
constexpr double kHeadingIndependenceTolerance = 1e-9;
// WAMIT's length scale; with ULEN = 1 m the nondimensional values are the SI ones over rho,
// rho omega or rho g (docs/exports.md).
constexpr double kUlen = 1.0;

using cd = std::complex<double>;

bool finite(double x) { return std::isfinite(x); }
bool finite(cd x) { return std::isfinite(x.real()) && std::isfinite(x.imag()); }
template <typename T>
bool all_finite(const std::vector<T>& v, std::size_t first, std::size_t count) {
  if (v.size() < first + count) return false;
  for (std::size_t i = first; i < first + count; ++i) {
    if (!finite(v[i])) return false;
  }
  return true;
}

// The period and heading columns are written by one function each, so that the .1, .3 and .4
// rows of one period carry the same text (HydroDyn matches the .3 periods to the .1 ones).
std::string period_field(double omega) {
  char b[32];
  std::snprintf(b, sizeof b, "%15.8E", 2.0 * std::numbers::pi / omega);
  return b;
}
std::string heading_field(double beta) {
  char b[32];
  std::snprintf(b, sizeof b, " %10.4f", beta);
  return b;
}
// x + 0.0 writes a negative zero (a sign-flipped 0) as 0.
double plain(double x) { return x + 0.0; }

std::string complex_fields(int mode, cd x) {
  char b[160];
  std::snprintf(b, sizeof b, " %5d %16.9E %11.5f %16.9E %16.9E\n", mode, std::abs(x), phase_lead_deg(x),
                plain(x.real()), plain(x.imag()));
  return b;
}

// WAMIT's length exponents (WAMIT manual §3): A, B and C of mode pair (i, j) scale with ULEN^k,
// k = 3 (both translations), 4 (mixed), 5 (both rotations) for A and B, one less for C; forces
// with ULEN^2, moments ULEN^3; rotational RAOs are per A/ULEN.
int pair_rotations(int i, int j) { return (i >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0); }

std::size_t zero_froude_index(const StoreSpec& spec, const std::string& store_path) {
  std::string values;
  for (std::size_t f = 0; f < spec.froude_numbers.size(); ++f) {
    if (std::abs(spec.froude_numbers[f]) <= kZeroFroude) return f;
    values += (values.empty() ? "" : ", ") + format_short(spec.froude_numbers[f]);
  }
  throw StoreError(
      store_path, "/froude_number",
      "the store has no Froude number 0 (its Froude numbers: " + values +
          "); WAMIT files describe a body at zero speed: add 0 to [conditions] froude_numbers and rerun "
          "the sweep");
}

struct HullSelection {
  std::size_t steepness = 0;
  std::vector<StoredCondition> conditions;  // the headings with data, in store (sweep) order
};

HullSelection select_conditions(const StoreReader& reader, const std::string& store_path, std::size_t h,
                                std::size_t f0, const WamitExportOptions& options,
                                std::vector<std::string>& notes) {
  const StoreSpec& spec = reader.spec();
  const engine::ConditionGrid grid = spec.grid();
  const std::vector<std::uint8_t> done = reader.done();
  const std::string hull = "hull '" + spec.hulls[h].name + "'";
  std::vector<std::size_t> candidates;
  if (options.wave_steepness) {
    candidates.push_back(find_wave_steepness(spec, store_path, *options.wave_steepness));
  } else {
    candidates.resize(spec.wave_steepness.size());
    std::iota(candidates.begin(), candidates.end(), std::size_t{0});
  }
  for (std::size_t s : candidates) {
    HullSelection sel;
    sel.steepness = s;
    std::vector<std::string> left_out;
    for (std::size_t m = 0; m < spec.headings_deg.size(); ++m) {
      const std::size_t id = grid.id({h, m, f0, s});
      const std::string where = hull + ", heading " + format_short(spec.headings_deg[m]) +
                                ", Fn 0, lambda/H " + format_short(spec.wave_steepness[s]);
      if (!done[id]) {
        left_out.push_back(where + ": not computed yet (pending), left out");
        continue;
      }
      StoredCondition c = reader.condition(id);
      if (!holds_data(c)) {
        left_out.push_back(where + ": failed (" + engine::status_name(c.status) + "), left out");
        continue;
      }
      sel.conditions.push_back(std::move(c));
    }
    if (sel.conditions.empty()) continue;
    notes.insert(notes.end(), left_out.begin(), left_out.end());
    if (!options.wave_steepness && spec.wave_steepness.size() > 1) {
      notes.push_back(hull + ": exported the conditions at lambda/H " + format_short(spec.wave_steepness[s]) +
                      " (the roll RAOs depend on it; choose another with --wave-steepness)");
    }
    return sel;
  }
  throw StoreError(
      store_path, "/done",
      "no condition of " + hull + " at Fn = 0" +
          (options.wave_steepness ? " and lambda/H = " + format_short(*options.wave_steepness) : "") +
          " is committed with data (see `seasweep inspect`); run or resume the sweep first");
}

}  // namespace

std::vector<WamitFileSet> make_wamit_files(const StoreReader& reader, const std::string& store_path,
                                           const WamitExportOptions& options,
                                           std::vector<std::string>& notes) {
  const StoreSpec& spec = reader.spec();
  const std::vector<std::size_t> hulls = select_hulls(spec, store_path, options.hull);
  if (!spec.coefficients) {
    throw StoreError(
        store_path, hull_group_path(spec.hulls[hulls[0]].name, "added_mass"),
        "the store has no coefficients (added_mass, damping, excitation, restoring), which the WAMIT "
        "files need: set [outputs] coefficients = true in the sweep config and rerun the sweep");
  }
  const std::size_t f0 = zero_froude_index(spec, store_path);

  std::vector<WamitFileSet> sets;
  for (std::size_t h : hulls) {
    const HullInfo& hull = spec.hulls[h];
    const std::string gpath = hull_group_path(hull.name);
    const HullSelection sel = select_conditions(reader, store_path, h, f0, options, notes);
    const StoredCondition& ref = sel.conditions.front();

    WamitFileSet set;
    set.hull = hull.name;
    set.stem = group_name(hull.name);
    set.water_density = hull_attribute(hull, "water_density", spec.water_density);
    set.gravity = hull_attribute(hull, "gravity", spec.gravity);
    set.origin_from_fp = hull_attribute(hull, "origin_from_fp", std::nan(""));
    set.wave_steepness = spec.wave_steepness[sel.steepness];
    const double rho = set.water_density, rho_g = set.water_density * set.gravity;

    if (!all_finite(ref.restoring, 0, kMatrix)) {
      throw StoreError(store_path, gpath + "/restoring",
                       "the restoring matrix of hull '" + hull.name + "' is not written (fill values)");
    }

    // Headings in ascending WAMIT beta (BEMRosetta and HydroDyn sort them anyway).
    std::vector<const StoredCondition*> headings;
    for (const StoredCondition& c : sel.conditions) headings.push_back(&c);
    std::stable_sort(headings.begin(), headings.end(),
                     [](const StoredCondition* a, const StoredCondition* b) {
                       return forward_port_wave_direction_deg(a->condition.heading_deg) <
                              forward_port_wave_direction_deg(b->condition.heading_deg);
                     });

    // The wavelengths every file can give: HydroDyn needs the same periods in .1 and .3.
    std::vector<std::size_t> rows;
    for (std::size_t w = 0; w < spec.wavelength_ratios.size(); ++w) {
      bool ok = finite(ref.wave_frequency[w]) && ref.wave_frequency[w] > 0.0 &&
                all_finite(ref.added_mass, w * kMatrix, kMatrix) &&
                all_finite(ref.damping, w * kMatrix, kMatrix);
      for (const StoredCondition* c : headings) {
        ok = ok && all_finite(c->excitation, w * kModes, kModes) && all_finite(c->motion, w * kModes, kModes);
      }
      if (ok) {
        rows.push_back(w);
      } else {
        notes.push_back("hull '" + hull.name + "': lambda/L " + format_short(spec.wavelength_ratios[w]) +
                        " has no data in some heading, left out of every file");
      }
    }
    if (rows.empty()) {
      throw StoreError(store_path, gpath + "/added_mass",
                       "hull '" + hull.name + "' has no wavelength with finite coefficients at Fn = 0");
    }
    // Descending period (ascending frequency): HydroDyn sorts the periods itself, and BEMRosetta,
    // without a .cfg, reads a first column that decreases as periods.
    std::sort(rows.begin(), rows.end(),
              [&](std::size_t a, std::size_t b) { return ref.wave_frequency[a] < ref.wave_frequency[b]; });

    double worst = 0.0, scale = 0.0;
    for (std::size_t w : rows) {
      for (std::size_t k = 0; k < kMatrix; ++k) {
        scale = std::max(scale, std::abs(ref.added_mass[w * kMatrix + k]));
        for (const StoredCondition* c : headings) {
          worst = std::max(worst, std::abs(c->added_mass[w * kMatrix + k] - ref.added_mass[w * kMatrix + k]));
        }
      }
    }
    if (worst > kHeadingIndependenceTolerance * scale) {
      notes.push_back("hull '" + hull.name + "': the added mass differs between headings at Fn = 0 (by " +
                      format_short(worst / scale) +
                      " of its largest term); the .1 file has that of heading " +
                      format_short(ref.condition.heading_deg));
    }

    for (std::size_t w : rows) {
      const double omega = ref.wave_frequency[w];
      const std::string per = period_field(omega);
      for (int i = 0; i < kModes; ++i) {
        for (int j = 0; j < kModes; ++j) {
          const std::size_t k = w * kMatrix + static_cast<std::size_t>(i * kModes + j);
          const double sign = kForwardPortSign[i] * kForwardPortSign[j];
          const double length = std::pow(kUlen, 3 + pair_rotations(i, j));
          char b[96];
          std::snprintf(b, sizeof b, " %5d %5d %16.9E %16.9E\n", i + 1, j + 1,
                        plain(sign * ref.added_mass[k] / (rho * length)),
                        plain(sign * ref.damping[k] / (rho * omega * length)));
          set.added_mass_damping += per + b;
        }
      }
      for (const StoredCondition* c : headings) {
        const std::string beta = heading_field(forward_port_wave_direction_deg(c->condition.heading_deg));
        for (int i = 0; i < kModes; ++i) {
          const double length = std::pow(kUlen, i < 3 ? 2 : 3);
          set.excitation +=
              per + beta +
              complex_fields(i + 1, kForwardPortSign[i] * c->excitation[w * kModes + i] / (rho_g * length));
          // Rotations are stored per wave slope k zeta_a; WAMIT's per A / ULEN is k ULEN times that.
          const double per_amplitude = i < 3 ? 1.0 : c->wavenumber[w] * kUlen;
          set.motions +=
              per + beta +
              complex_fields(i + 1, kForwardPortSign[i] * per_amplitude * c->motion[w * kModes + i]);
        }
      }
    }
    for (int i = 0; i < kModes; ++i) {
      for (int j = 0; j < kModes; ++j) {
        const double sign = kForwardPortSign[i] * kForwardPortSign[j];
        const double length = std::pow(kUlen, 2 + pair_rotations(i, j));
        char b[64];
        std::snprintf(
            b, sizeof b, " %5d %5d %16.9E\n", i + 1, j + 1,
            plain(sign * ref.restoring[static_cast<std::size_t>(i * kModes + j)] / (rho_g * length)));
        set.restoring += b;
      }
    }
    set.periods = rows.size();
    set.headings = headings.size();
    sets.push_back(std::move(set));
  }
  return sets;
}

}  // namespace seasweep::io
