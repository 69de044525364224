#include "io/export/rao_table_export.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numeric>

#include "io/errors.hpp"
#include "io/export/export_support.hpp"
#include "io/export/orcaflex_rao.hpp"

namespace seasweep::io {

const char* const kRaoTableColumns =
    "          WP            XA        XP            YA        YP            ZA        ZP           RXA      "
    " RXP"
    "           RYA       RYP           RZA       RZP";

namespace {

std::string line(const char* format, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

// The file's preamble: what the numbers are (docs/exports.md, "rao-table").
std::string preamble(const std::string& store_path, const HullInfo& hull, double fn, double speed,
                     double steepness) {
  const double lpp = hull_attribute(hull, "Lpp", std::nan(""));
  const double origin = hull_attribute(hull, "origin_from_fp", std::nan(""));
  std::string s;
  s += "# SeaSweep displacement RAOs (seasweep export --format rao-table; conventions in docs/exports.md)\n";
  s += "# store " + store_path + ", hull " + hull.name + " (Lpp " + format_short(lpp) + " m)\n";
  s += "# Froude number " + format_short(fn) + " (V = " + line("%.4g", speed) +
       " m/s), wave steepness lambda/H = " + format_short(steepness) + "\n";
  s += "# axes: x forward, y port, z up (OrcaFlex vessel axes); RAO origin and phase origin on the "
       "centreline in the\n";
  s += "#   waterline, " + format_short(origin) +
       " m aft of the FP (SeaSweep's origin, vertically below the CG)\n";
  s += "# wave direction: where the waves travel, from the x axis towards port: 180 head seas, 90 waves\n";
  s += "#   travelling to port (from starboard), 0 following seas (SeaSweep's heading)\n";
  s += "# WP wave period 2 pi/omega in s (not the encounter period); XA YA ZA surge, sway, heave in m/m;\n";
  s += "#   RXA RYA RZA roll, pitch, yaw in deg/m (per unit wave amplitude): roll positive starboard down,\n";
  s += "#   pitch positive bow down, yaw positive bow to port (right-handed about x, y, z)\n";
  s += "# XP ... RZP phase lags in deg behind the wave crest at the phase origin: x(t) = A cos(omega_e t - "
       "P)\n";
  s += "#   for the wave elevation zeta_a cos(omega_e t) there\n";
  s +=
      "# OrcaFlex vessel type conventions for these data: RAOResponseUnits degrees, RAOWaveUnit amplitude,\n";
  s += "#   WavesReferredToBy period (s), RAOPhaseConvention lags, RAOPhaseUnitsConvention degrees,\n";
  s +=
      "#   RAOPhaseRelativeToConvention crest, SurgePositive forward, SwayPositive port, HeavePositive up,\n";
  s += "#   RollPositiveStarboard down, PitchPositiveBow down, YawPositiveBow port\n";
  return s;
}

// One heading's table: rows by ascending period; wavelengths without data are left out.
std::string table(const StoredCondition& c, const std::vector<double>& ratios, std::vector<double>& skipped) {
  const double mu = c.condition.heading_deg;
  std::string s = "\n# direction " + format_short(forward_port_wave_direction_deg(mu)) +
                  " deg (SeaSweep heading " + format_short(mu) + " deg)\n";
  s += kRaoTableColumns;
  s += '\n';
  for (const OrcaFlexRaoRow& row : orcaflex_rao_rows(c, ratios, skipped)) {
    s += line("%12.6f", row.period_s);
    for (const std::complex<double>& x : row.rao) s += line("  %12.6e %9.3f", std::abs(x), phase_lag_deg(x));
    s += '\n';
  }
  return s;
}

}  // namespace

std::vector<RaoTableFile> make_rao_tables(const StoreReader& reader, const std::string& store_path,
                                          const RaoTableOptions& options, std::vector<std::string>& notes) {
  const StoreSpec& spec = reader.spec();
  const std::vector<std::size_t> hulls = select_hulls(spec, store_path, options.hull);
  std::vector<std::size_t> steepnesses;
  if (options.wave_steepness) {
    steepnesses.push_back(find_wave_steepness(spec, store_path, *options.wave_steepness));
  } else {
    steepnesses.resize(spec.wave_steepness.size());
    std::iota(steepnesses.begin(), steepnesses.end(), std::size_t{0});
  }
  std::vector<std::size_t> froude_numbers;
  if (options.froude_number) {
    froude_numbers.push_back(find_froude_number(spec, store_path, *options.froude_number));
  } else {
    froude_numbers.resize(spec.froude_numbers.size());
    std::iota(froude_numbers.begin(), froude_numbers.end(), std::size_t{0});
  }
  const engine::ConditionGrid grid = spec.grid();
  const std::vector<std::uint8_t> done = reader.done();

  std::vector<RaoTableFile> files;
  for (std::size_t h : hulls) {
    const HullInfo& hull = spec.hulls[h];
    const double g = hull_attribute(hull, "gravity", spec.gravity);
    const double lpp = hull_attribute(hull, "Lpp", std::nan(""));
    for (std::size_t f : froude_numbers) {
      for (std::size_t s : steepnesses) {
        RaoTableFile file;
        file.hull = hull.name;
        file.froude_number = spec.froude_numbers[f];
        file.wave_steepness = spec.wave_steepness[s];
        file.file_name = group_name(hull.name) + "_Fn" + format_round_trip(file.froude_number) +
                         "_steepness" + format_round_trip(file.wave_steepness) + ".txt";
        const std::string label = "hull '" + hull.name + "', Fn " + format_short(file.froude_number) +
                                  ", lambda/H " + format_short(file.wave_steepness);
        std::string tables;
        for (std::size_t m = 0; m < spec.headings_deg.size(); ++m) {
          const std::size_t id = grid.id({h, m, f, s});
          const std::string where = label + ", heading " + format_short(spec.headings_deg[m]);
          if (!done[id]) {
            notes.push_back(where + ": not computed yet (pending), left out");
            continue;
          }
          const StoredCondition c = reader.condition(id);
          if (!holds_data(c)) {
            notes.push_back(where + ": failed (" + engine::status_name(c.status) + "), left out");
            continue;
          }
          std::vector<double> skipped;
          tables += table(c, spec.wavelength_ratios, skipped);
          ++file.tables;
          for (double r : skipped)
            notes.push_back(where + ": lambda/L " + format_short(r) + " has no data, left out");
        }
        if (file.tables == 0) continue;
        file.text = preamble(store_path, hull, file.froude_number, file.froude_number * std::sqrt(g * lpp),
                             file.wave_steepness) +
                    tables;
        files.push_back(std::move(file));
      }
    }
  }
  if (files.empty()) {
    std::string why;
    for (const std::string& n : notes) why += "\n  " + n;
    throw StoreError(store_path, "/done",
                     "no condition of the selection is committed with data (see `seasweep inspect`); run or "
                     "resume the sweep first" +
                         why);
  }
  return files;
}

}  // namespace seasweep::io
