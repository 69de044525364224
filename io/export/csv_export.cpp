#include "io/export/csv_export.hpp"

#include <cmath>
#include <complex>

#include "io/export/export_support.hpp"

namespace seasweep::io {

const char* const kCsvExportColumns =
    "hull,heading_deg,froude_number,wave_steepness,wavelength_ratio,wave_frequency,encounter_frequency,"
    "low_encounter_frequency,quantity,component,location,x,unit,amplitude,phase_lag_deg,real,imag,status";

namespace {

constexpr const char* kLoadNames[engine::kLoadComponents] = {"V2", "V3", "V4", "V5", "V6"};

// The unit of each value (docs/exports.md): the store's normalisation, or SI per unit amplitude.
constexpr const char* kMotionUnits[engine::kDegreesOfFreedom] = {"1 (per zeta_a)",   "1 (per zeta_a)",
                                                                 "1 (per zeta_a)",   "1 (per k zeta_a)",
                                                                 "1 (per k zeta_a)", "1 (per k zeta_a)"};
constexpr const char* kExcitationUnits[engine::kDegreesOfFreedom] = {"N/m",   "N/m",   "N/m",
                                                                     "N m/m", "N m/m", "N m/m"};
constexpr const char* kLoadUnits[engine::kLoadComponents] = {
    "1 (per rho g zeta_a B Lpp)", "1 (per rho g zeta_a B Lpp)", "1 (per rho g zeta_a B Lpp^2)",
    "1 (per rho g zeta_a B Lpp^2)", "1 (per rho g zeta_a B Lpp^2)"};
constexpr const char* kPressureUnit = "1 (per rho g zeta_a)";
constexpr const char* kPointComponents[engine::kPointMotionComponents] = {
    "x_displacement", "y_displacement", "z_displacement", "x_velocity",    "y_velocity",
    "z_velocity",     "x_acceleration", "y_acceleration", "z_acceleration"};
constexpr const char* kPointUnits[3] = {"m/m", "m/s per m",
                                        "m/s^2 per m"};  // displacement, velocity, acceleration

class RowWriter {
 public:
  RowWriter(std::ostream& out, const std::string& hull, const StoredCondition& c,
            const std::vector<double>& ratios, int precision)
      : out_(out), c_(c), ratios_(ratios), precision_(precision) {
    prefix_ = csv_text(hull) + "," + format_exact(c.condition.heading_deg) + "," +
              format_exact(c.condition.froude_number) + "," + format_exact(c.condition.wave_steepness) + ",";
    status_ = engine::status_name(c.status);
  }

  void row(std::size_t w, const char* quantity, const char* component, const std::string& location, double x,
           const char* unit, std::complex<double> v) {
    out_ << prefix_ << format_exact(ratios_[w]) << ',' << value(c_.wave_frequency[w]) << ','
         << value(c_.encounter_frequency[w]) << ',' << static_cast<int>(c_.low_encounter_frequency[w]) << ','
         << quantity << ',' << component << ',' << location << ',' << (std::isnan(x) ? "" : format_exact(x))
         << ',' << unit << ',' << value(std::abs(v)) << ',' << value(phase_lag_deg(v)) << ','
         << value(v.real()) << ',' << value(v.imag()) << ',' << status_ << '\n';
    ++rows_;
  }
  std::size_t rows() const { return rows_; }

 private:
  // Coordinates (the prefix, lambda/L, x) stay exact so that they select; --precision rounds the rest.
  std::string value(double v) const { return format_significant(v, precision_); }

  std::ostream& out_;
  const StoredCondition& c_;
  const std::vector<double>& ratios_;
  int precision_;
  std::string prefix_, status_;
  std::size_t rows_ = 0;
};

}  // namespace

CsvExportSummary write_csv_export(const StoreReader& reader, const std::string& store_path, std::ostream& out,
                                  const CsvExportOptions& options) {
  const StoreSpec& spec = reader.spec();
  const std::vector<std::size_t> hulls = select_hulls(spec, store_path, options.hull);
  const engine::ConditionGrid grid = spec.grid();
  const std::vector<std::uint8_t> done = reader.done();
  const std::size_t nw = spec.wavelength_ratios.size();
  constexpr int n = engine::kDegreesOfFreedom;
  const double none = std::nan("");

  CsvExportSummary summary;
  out << kCsvExportColumns << '\n';
  for (std::size_t h : hulls) {
    const HullInfo& hull = spec.hulls[h];
    for (std::size_t k = 0; k < grid.per_hull(); ++k) {
      const std::size_t id = h * grid.per_hull() + k;
      if (!done[id]) {
        ++summary.pending;
        continue;
      }
      const StoredCondition c = reader.condition(id);
      if (!holds_data(c)) {
        ++summary.failed;
        continue;
      }
      ++summary.conditions;
      RowWriter rows(out, hull.name, c, spec.wavelength_ratios, options.precision);
      for (std::size_t w = 0; w < nw; ++w) {
        for (int j = 0; j < n; ++j)
          rows.row(w, "motion", kExportModeNames[j], "", none, kMotionUnits[j], c.motion[w * n + j]);
      }
      if (!c.excitation.empty()) {
        for (std::size_t w = 0; w < nw; ++w) {
          for (int j = 0; j < n; ++j) {
            rows.row(w, "excitation", kExportModeNames[j], "", none, kExcitationUnits[j],
                     c.excitation[w * n + j]);
          }
        }
      }
      if (!c.load.empty()) {
        const std::size_t nc = hull.cut_x.size();
        for (std::size_t w = 0; w < nw; ++w) {
          for (std::size_t cut = 0; cut < nc; ++cut) {
            for (int v = 0; v < engine::kLoadComponents; ++v) {
              rows.row(w, "load", kLoadNames[v], std::to_string(cut + 1), hull.cut_x[cut], kLoadUnits[v],
                       c.load[(w * nc + cut) * engine::kLoadComponents + v]);
            }
          }
        }
      }
      if (!c.pressure.empty()) {
        const std::size_t np = hull.pressure_point_x.size();
        for (std::size_t w = 0; w < nw; ++w) {
          for (std::size_t p = 0; p < np; ++p) {
            rows.row(w, "pressure", "p", std::to_string(p + 1), hull.pressure_point_x[p], kPressureUnit,
                     c.pressure[w * np + p]);
          }
        }
      }
      if (!c.relative_motion.empty()) {
        // Each point's rows for its roles ([[points]] roles: the other output is NaN).
        const std::size_t np = hull.point_name.size();
        for (std::size_t w = 0; w < nw; ++w) {
          for (std::size_t p = 0; p < np; ++p) {
            const std::string& roles = hull.point_roles[p];
            if (roles.find("motion") != std::string::npos) {
              for (int k = 0; k < engine::kPointMotionComponents; ++k) {
                rows.row(w, "point_motion", kPointComponents[k], csv_text(hull.point_name[p]),
                         hull.point_x[p], kPointUnits[k / 3],
                         c.point_motion[(w * np + p) * engine::kPointMotionComponents + k]);
              }
            }
            if (roles.find("relative") != std::string::npos) {
              rows.row(w, "relative_motion", "z", csv_text(hull.point_name[p]), hull.point_x[p], "m/m",
                       c.relative_motion[w * np + p]);
            }
          }
        }
      }
      summary.rows += rows.rows();
    }
  }
  return summary;
}

}  // namespace seasweep::io
