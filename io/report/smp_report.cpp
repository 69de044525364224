#include "io/report/smp_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <optional>
#include <variant>
#include <vector>

#include "engine/hull/hydrostatics.hpp"
#include "engine/hull/mass.hpp"
#include "engine/loads/hull_pressure.hpp"
#include "engine/strip/strip_model.hpp"
#include "engine/sweep/condition_grid.hpp"
#include "io/deck/deck_reader.hpp"

namespace seasweep::io {
namespace {

using cd = std::complex<double>;

constexpr int kPageWidth = 132;  // a line-printer page, as SMP's printout had
// Below this fraction of its scale a value is the round-off of one that vanishes by symmetry (sway in
// head seas, sin 180 deg = 1.2e-16; C35 of a fore-and-aft symmetric hull): printed as 0, phase 0.
constexpr double kRoundOff = 1e-9;
constexpr double kKnot = 1852.0 / 3600.0;  // m/s: the international knot
constexpr std::size_t kPressureWavelengthsPerBlock = 3;
constexpr double kDeg = 180.0 / std::numbers::pi;

std::string format(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* f, ...) {
  va_list a;
  va_start(a, f);
  va_list b;
  va_copy(b, a);
  const int n = std::vsnprintf(nullptr, 0, f, a);
  va_end(a);
  std::string s(static_cast<std::size_t>(n > 0 ? n : 0), '\0');
  std::vsnprintf(s.data(), s.size() + 1, f, b);
  va_end(b);
  return s;
}

std::string centred(const std::string& s, int width) {
  const int pad = width - static_cast<int>(s.size());
  if (pad <= 0) return s;
  return std::string(static_cast<std::size_t>(pad - pad / 2), ' ') + s +
         std::string(static_cast<std::size_t>(pad / 2), ' ');
}

// A value that is not finite prints as NAN (a wavelength that was not computed), right-aligned.
std::optional<std::string> not_finite(double v, int width) {
  if (std::isfinite(v)) return std::nullopt;
  return format("%*s", width, std::isnan(v) ? "NAN" : (v > 0 ? "INF" : "-INF"));
}

// Fixed decimals; never "-0.000".
std::string fixed(double v, int width, int decimals) {
  if (auto s = not_finite(v, width)) return *s;
  std::string s = format("%*.*f", width, decimals, v);
  if (s.find_first_not_of(" -0.") == std::string::npos) s = format("%*.*f", width, decimals, 0.0);
  return s;
}
// FORTRAN's E format: 1.2345E-03.
std::string sci(double v, int width) {
  if (auto s = not_finite(v, width)) return *s;
  return format("%*.4E", width, v == 0.0 ? 0.0 : v);
}
// Six significant digits, fixed or E as the magnitude needs (FORTRAN's G).
std::string general(double v, int width) {
  if (auto s = not_finite(v, width)) return *s;
  return format("%#*.6G", width, v == 0.0 ? 0.0 : v);
}

double cleaned(double v, double scale) { return std::abs(v) < kRoundOff * scale ? 0.0 : v; }
cd cleaned(cd x, double scale = 1.0) { return std::abs(x) < kRoundOff * scale ? cd(0.0) : x; }

// SMP's phase angle (manual II-A, eq. 1): eta_j = |eta_j| cos(omega_e t - eps_j), the lag behind the
// wave crest at the origin, in SMP's frame (x aft, y starboard, z up). That frame is the program frame
// of docs/conventions.md and the lag its -arg X, so these are the store's phases, printed in
// (-180, 180] and 0 for a zero amplitude.
double lag_deg(cd x) {
  if (x == cd(0.0)) return 0.0;
  double d = -std::arg(x) * kDeg;
  if (d <= -179.95) d += 360.0;  // one decimal is printed: never -180.0
  return d;
}

// SMP prints in capitals: the store's status name with spaces.
std::string status_text(engine::ConditionStatus s) {
  std::string t = engine::status_name(s);
  for (char& c : t) c = c == '_' ? ' ' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return t;
}

bool has_results(const engine::ConditionResult& r) {
  return r.status == engine::ConditionStatus::ok || r.status == engine::ConditionStatus::ok_with_warnings;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    begin = end + 1;
  }
  return lines;
}

// The deck units and derived unit names of one ship.
struct Units {
  ReportUnits words;
  std::string length, force, moment;
  std::string mass, density, area, volume, pressure;
  double l = 1.0, f = 1.0, m = 1.0, mo = 1.0;  // SI per deck unit
};

Units units_of(UnitSystem system) {
  Units u;
  u.words = report_units(system);
  u.length = u.words.length;
  u.force = u.words.force;
  u.moment = u.words.moment;
  u.mass = u.force + "-SEC**2/" + u.length;  // TONS-SEC**2/FEET (manual III-C, Set 9)
  if (system != UnitSystem::feet_long_tons)
    u.mass += system == UnitSystem::meters_kilonewtons ? " (TONNES)" : " (KG)";
  u.density = u.force + "-SEC**2/" + u.length + "**4";
  u.area = u.length + "**2";
  u.volume = u.length + "**3";
  u.pressure = u.force + "/" + u.length + "**2";
  u.l = u.words.si.length;
  u.f = u.words.si.force;
  u.m = u.words.si.mass();
  u.mo = u.words.si.moment();
  return u;
}

// Everything the report prints about one ship that does not depend on the condition.
struct ShipReport {
  const SweepHull* hull = nullptr;
  const engine::ShipModel* model = nullptr;
  Units u;
  std::size_t index = 0, count = 1;
  double station_length = 0.0;  // m: Lpp / 20 (manual III-A.1)
  std::vector<double> cuts_from_fp;
  std::vector<engine::PressurePoint> pressure_points;
  std::string pressure_problem;  // why the pressure points are unknown, when they are
};

class Report {
 public:
  Report(const SweepConfig& config, const std::map<std::size_t, engine::ConditionResult>& results)
      : config_(config),
        results_(results),
        lines_(split_lines(config.text)),
        is_deck_(hull_file_format(config.path) == HullFileFormat::deck) {
    if (is_deck_) {
      try {
        deck_ = read_deck_text(config.text, config.path);
      } catch (const std::exception&) {
        deck_.reset();  // the echo then lists the whole file
      }
    }
  }

  std::string text() {
    for (std::size_t i = 0; i < config_.hulls.size(); ++i) ship(i);
    return out_;
  }

 private:
  void line(const std::string& s = "") {
    const std::size_t end = s.find_last_not_of(' ');
    out_ += (end == std::string::npos ? std::string() : s.substr(0, end + 1)) + "\n";
  }
  void rule(char c) { line(std::string(kPageWidth, c)); }

  void ship(std::size_t i) {
    ShipReport s;
    s.hull = &config_.hulls[i];
    s.model = &s.hull->ship.model;
    s.u = units_of(s.hull->ship.units);
    s.index = i;
    s.count = config_.hulls.size();
    s.station_length = s.model->hull.lpp() / 20.0;
    s.cuts_from_fp = s.model->hull.cuts_from_fp();
    if (!s.model->options.pressure_sections.empty()) {
      try {
        s.pressure_points = engine::pressure_points(engine::make_strip_model(*s.model), s.model->hull,
                                                    s.model->options.pressure_sections);
      } catch (const std::exception& e) {
        s.pressure_problem = e.what();
      }
    }
    header(s);
    input_echo(s);
    const bool max = s.hull->ship.report.print == PrintOption::max;
    if (max) {
      hydrostatics(s);
      conditions(s);
    } else {
      minimum_printout(s);
    }
    line();
    line(format(" END OF SHIP %zu OF %zu (%s)", s.index + 1, s.count, s.hull->name.c_str()));
    rule('=');
    line();
  }

  void header(const ShipReport& s) {
    const engine::ShipModel& m = *s.model;
    rule('=');
    line(
        " NSRDC SHIP-MOTION AND SEA-LOAD COMPUTER PROGRAM (NSRDC REPORT 3376, 1975): CLASSIC REPORT, WRITTEN "
        "BY SEASWEEP");
    line(format(" FILE %s   SHIP %zu OF %zu (%s)",
                std::filesystem::path(config_.path).filename().string().c_str(), s.index + 1, s.count,
                s.hull->name.c_str()));
    if (deck_) {
      line(format(" USER %s   CODE %s   EXTENSION %s   (DATA CARD SET 1)", deck_->name1.c_str(),
                  deck_->name2.c_str(), deck_->name3.c_str()));
    }
    line(" TITLE " + m.title);
    line(format(" UNITS: LENGTH %s, FORCE %s, MOMENT %s%s   PRNTOP = %s", s.u.length.c_str(),
                s.u.force.c_str(), s.u.moment.c_str(), is_deck_ ? " (DATA CARD SET 4)" : " (SI: A TOML HULL)",
                s.hull->ship.report.print == PrintOption::max ? "MAX" : "MIN"));
    rule('=');
  }

  // The cards as read (manual III-C): for a deck the Set 1 card and the ship's cards from its Set 2 card
  // to the next ship's (or the STOP card), each with its line and Data Card Set; a TOML hull's lines.
  void input_echo(const ShipReport& s) {
    line();
    const std::string ruler =
        "----+----1----+----2----+----3----+----4----+----5----+----6----+----7----+----8";
    if (!deck_ || deck_->ships.size() != config_.hulls.size()) {
      line(std::string(" INPUT FILE, AS READ") +
           (is_deck_ ? "" : " (TOML HULL, SI UNITS; docs/hull-format.md)"));
      line("   LINE  " + ruler);
      for (std::size_t n = 0; n < lines_.size(); ++n) line(format("  %5zu  %s", n + 1, lines_[n].c_str()));
      return;
    }
    line(" INPUT DATA CARDS, AS READ (SMP MANUAL III-C)");
    line("   LINE SET  " + ruler);
    const Deck& d = *deck_;
    const Ship& ship = d.ships[s.index];
    auto card = [&](int n, int set) {
      if (n >= 1 && static_cast<std::size_t>(n) <= lines_.size()) {
        line(format("  %5d  %2d  %s", n, set, lines_[static_cast<std::size_t>(n - 1)].c_str()));
      }
    };
    card(d.name_line, 1);
    const int first = ship.lines.first[2];
    const int last = s.index + 1 < d.ships.size() ? d.ships[s.index + 1].lines.first[2] - 1 : d.stop_line;
    for (int n = first; n <= last; ++n) {
      int set = 2;
      if (n != d.stop_line) {
        for (int k = 2; k < static_cast<int>(ship.lines.first.size()); ++k) {
          if (ship.lines.first[static_cast<std::size_t>(k)] != 0 &&
              ship.lines.first[static_cast<std::size_t>(k)] <= n)
            set = k;
        }
      }
      card(n, set);
    }
  }

  void row(const char* label, const char* symbol, const std::string& value, const std::string& unit = "") {
    line(format("   %-46s %-12s%14s  %s", label, symbol, value.c_str(), unit.c_str()));
  }

  std::string station_note(const ShipReport& s, double x_from_fp) {
    return format("(STATION %.3f)", x_from_fp / s.station_length);
  }

  // Manual II-B: "volume, LCB, GM, and restoring coefficients", then the mass, LCG and radii of gyration.
  void hydrostatics(const ShipReport& s) {
    const engine::ShipModel& m = *s.model;
    const engine::Hull& hull = m.hull;
    const Units& u = s.u;
    const engine::Hydrostatics h = engine::compute_hydrostatics(hull, m.mass, m.model);
    const double lcb_from_fp = h.origin_from_fp + h.lcb;
    const engine::MassProperties mp =
        engine::mass_properties(m.mass, lcb_from_fp, m.model.radii_of_gyration_axis);
    const double g = hull.gravity(), lpp = hull.lpp();
    const std::string L = u.length, F = u.force;
    line();
    line(
        format(" HYDROSTATICS (LENGTH %s, FORCE %s, MOMENT %s; X AFT OF THE FP, HEIGHTS ABOVE THE WATERLINE)",
               L.c_str(), F.c_str(), u.moment.c_str()));
    row("LENGTH BETWEEN PERPENDICULARS", "LPP", general(lpp / u.l, 14), L);
    row("BEAM AT MIDSHIPS", "BEAM", general(hull.beam() / u.l, 14), L);
    row("DRAFT (DEEPEST OFFSET POINT)", "T", general(h.draft / u.l, 14), L);
    row("WATER DENSITY", "RHO", general(hull.water_density() / (u.m / (u.l * u.l * u.l)), 14), u.density);
    row("GRAVITATIONAL ACCELERATION", "G", general(g / u.l, 14), L + "/SEC**2");
    row("DISPLACED VOLUME", "VOL", general(h.volume / (u.l * u.l * u.l), 14), u.volume);
    row("DISPLACEMENT (RHO G VOL)", "DISPL", general(h.displacement_mass * g / u.f, 14), F);
    row("DISPLACEMENT MASS (RHO VOL)", "RHO VOL", general(h.displacement_mass / u.m, 14), u.mass);
    row("BLOCK COEFFICIENT", "CB", fixed(h.volume / (lpp * hull.beam() * h.draft), 14, 6));
    row("LCB, AFT OF THE FP", "LCB", general(lcb_from_fp / u.l, 14), L + " " + station_note(s, lcb_from_fp));
    row("CENTRE OF BUOYANCY ABOVE THE WATERLINE", "ZB", general(h.zb / u.l, 14), L);
    row("CENTRE OF BUOYANCY ABOVE THE KEEL", "KB", general(h.kb / u.l, 14), L);
    row("WATERPLANE AREA", "AWP", general(h.waterplane_area / (u.l * u.l), 14), u.area);
    const double lcf_from_fp = h.origin_from_fp + cleaned(h.lcf, lpp);
    row("LCF, AFT OF THE FP", "LCF", general(lcf_from_fp / u.l, 14), L + " " + station_note(s, lcf_from_fp));
    row("TRANSVERSE METACENTRIC RADIUS", "BMT", general(h.bm_t / u.l, 14), L);
    row("LONGITUDINAL METACENTRIC RADIUS", "BML", general(h.bm_l / u.l, 14), L);
    row("TRANSVERSE METACENTRIC HEIGHT", "GMT", general(h.gm_t / u.l, 14), L);
    row("LONGITUDINAL METACENTRIC HEIGHT", "GML", general(h.gm_l / u.l, 14), L);
    row("HEAVE RESTORING COEFFICIENT", "C33", general(h.c33 / (u.f / u.l), 14), F + "/" + L);
    row("HEAVE-PITCH RESTORING COEFFICIENT", "C35 = C53", general(cleaned(h.c35, h.c33 * lpp) / u.f, 14), F);
    row("ROLL RESTORING COEFFICIENT", "C44", general(h.c44 / u.mo, 14), u.moment + "/RAD");
    row("PITCH RESTORING COEFFICIENT", "C55", general(h.c55 / u.mo, 14), u.moment + "/RAD");
    row("ORIGIN OF THE AXES (AT THE LCG), AFT OF THE FP", "X0", general(h.origin_from_fp / u.l, 14),
        L + " " + station_note(s, h.origin_from_fp));

    line();
    const bool sectional = std::holds_alternative<std::vector<engine::SectionMass>>(m.mass);
    line(std::string(" MASS PROPERTIES ") + (sectional ? "(FROM THE SECTIONAL MASSES, DATA CARD SETS 10-14)"
                                                       : "(THE SHIP AS A WHOLE, DATA CARD SET 9)"));
    row("MASS", "M", general(mp.mass / u.m, 14), u.mass);
    row("WEIGHT (M G)", "W", general(mp.mass * g / u.f, 14), F);
    row("MASS / DISPLACEMENT MASS", "M/RHO VOL", fixed(mp.mass / h.displacement_mass, 14, 6));
    row("LCG, AFT OF THE FP", "LCG", general(mp.lcg_from_fp / u.l, 14),
        L + " " + station_note(s, mp.lcg_from_fp));
    row("(LCG - LCB) / LPP", "", fixed(cleaned((mp.lcg_from_fp - lcb_from_fp) / lpp, 1.0), 14, 6));
    row("CG ABOVE THE WATERLINE", "ZG", general(mp.zg / u.l, 14), L);
    row("CG ABOVE THE KEEL", "KG", general((mp.zg - h.keel_z) / u.l, 14), L);
    row("ROLL RADIUS OF GYRATION ABOUT THE CG", "KXX", general(mp.roll_radius / u.l, 14), L);
    row("PITCH RADIUS OF GYRATION ABOUT THE CG", "KYY", general(mp.pitch_radius / u.l, 14), L);
    row("YAW RADIUS OF GYRATION ABOUT THE CG", "KZZ", general(mp.yaw_radius / u.l, 14), L);
    row("KXX / BEAM", "", fixed(mp.roll_radius / hull.beam(), 14, 6));
    row("KYY / LPP", "", fixed(mp.pitch_radius / lpp, 14, 6));
    row("KZZ / LPP", "", fixed(mp.yaw_radius / lpp, 14, 6));
    row("ROLL-YAW PRODUCT OF INERTIA ABOUT THE ORIGIN", "I46",
        general(cleaned(mp.i46, mp.mass * lpp * lpp) / (u.m * u.l * u.l), 14), u.force + "-SEC**2-" + L);
    for (const std::string& w : h.warnings) line("   NOTE: " + w);
  }

  const engine::ConditionResult* result(std::size_t id) const {
    auto it = results_.find(id);
    return it == results_.end() ? nullptr : &it->second;
  }

  struct ConditionLabel {
    std::size_t number = 0, count = 0;
    engine::Condition condition;
  };

  template <typename F>
  void for_each_condition(const ShipReport& s, F&& f) {
    const engine::ConditionMatrix& cm = config_.matrix;
    const engine::ConditionGrid grid(config_.hulls.size(), cm.headings_deg.size(), cm.froude_numbers.size(),
                                     cm.wave_steepness.size());
    std::size_t number = 0;
    for (std::size_t a = 0; a < cm.headings_deg.size(); ++a) {
      for (std::size_t b = 0; b < cm.froude_numbers.size(); ++b) {
        for (std::size_t c = 0; c < cm.wave_steepness.size(); ++c) {
          const ConditionLabel label{
              ++number, grid.per_hull(), {cm.headings_deg[a], cm.froude_numbers[b], cm.wave_steepness[c]}};
          f(label, result(grid.id({s.index, a, b, c})));
        }
      }
    }
  }

  std::string condition_title(const ConditionLabel& c) {
    return format("CONDITION %zu OF %zu: HEADING %.2f DEG, FROUDE NUMBER %.4f, LAMBDA/H %g", c.number,
                  c.count, c.condition.heading_deg, c.condition.froude_number, c.condition.wave_steepness);
  }

  std::string status_line(const engine::ConditionResult* r) {
    if (!r) return "STATUS NOT COMPUTED IN THIS RUN";
    std::string s = "STATUS " + status_text(r->status);
    if (!has_results(*r) && !r->message.empty()) s += ": " + r->message;
    return s;
  }

  // PRNTOP = MIN (manual III-C, Set 2): "printing of results suppressed, only data cards listed"; the
  // conditions without results are still named, with their status.
  void minimum_printout(const ShipReport& s) {
    line();
    line(
        " PRNTOP = MIN: PRINTING OF RESULTS SUPPRESSED, ONLY DATA CARDS LISTED (SMP MANUAL III-C, DATA CARD "
        "SET 2)");
    bool any = false;
    for_each_condition(s, [&](const ConditionLabel& c, const engine::ConditionResult* r) {
      if (r && has_results(*r)) return;
      if (!any) line(" CONDITIONS WITHOUT RESULTS:");
      any = true;
      line("   " + condition_title(c) + ": " + status_line(r));
    });
  }

  void conditions(const ShipReport& s) {
    for_each_condition(
        s, [&](const ConditionLabel& c, const engine::ConditionResult* r) { condition(s, c, r); });
  }

  void condition(const ShipReport& s, const ConditionLabel& c, const engine::ConditionResult* r) {
    const engine::Hull& hull = s.model->hull;
    const Units& u = s.u;
    const double g = hull.gravity(), lpp = hull.lpp();
    const double speed = c.condition.froude_number * std::sqrt(g * lpp);
    line();
    rule('-');
    line(" " + condition_title(c));
    line(format("   SPEED %.3f KNOTS (%.3f %s/SEC), WAVE SLOPE 180/(LAMBDA/H) = %.4f DEG, %s", speed / kKnot,
                speed / u.l, u.length.c_str(), 180.0 / c.condition.wave_steepness, status_line(r).c_str()));
    if (!r) return;
    for (const std::string& w : r->warnings) line("   WARNING: " + w);
    if (!has_results(*r)) {
      line("   NO RESULTS FOR THIS CONDITION");
      return;
    }
    if (r->roll.iterations > 0) {
      line(
          format("   ROLL ITERATION (SMP MANUAL II-A): %d ITERATIONS, %s, MAXIMUM ROLL %.3f DEG, VISCOUS B44 "
                 "%s %s-SEC",
                 r->roll.iterations, r->roll.converged ? "CONVERGED" : "NOT CONVERGED",
                 r->roll.max_roll_amplitude * kDeg, sci(r->roll.b44_equivalent / u.mo, 10).c_str(),
                 u.moment.c_str()));
    }
    waves(s, c, *r);
    motions(s, c, *r);
    loads(s, c, *r);
    pressures(s, c, *r);
  }

  double zeta_a_si(const ShipReport& s, const ConditionLabel& c, std::size_t w) const {
    return config_.matrix.wavelength_ratios[w] * s.model->hull.lpp() / (2.0 * c.condition.wave_steepness);
  }

  void waves(const ShipReport& s, const ConditionLabel& c, const engine::ConditionResult& r) {
    const Units& u = s.u;
    const auto& ratios = config_.matrix.wavelength_ratios;
    const double lpp = s.model->hull.lpp(), g = s.model->hull.gravity();
    line();
    line(
        "   WAVES: ZETA-A = LAMBDA / (2 LAMBDA/H) (SMP MANUAL III-C, SET 17); WEN = OMEGA-E SQRT(LPP/G) "
        "(TABLE 4)");
    line(format("   %9s%12s%12s%12s%12s%12s%12s", "LAMBDA/L", "LAMBDA", "ZETA-A", "K", "OMEGA", "OMEGA-E",
                "WEN"));
    line(format("   %9s%12s%12s%12s%12s%12s", "", u.length.c_str(), u.length.c_str(),
                ("1/" + u.length).c_str(), "1/SEC", "1/SEC"));
    bool flagged = false;
    for (std::size_t w = 0; w < ratios.size(); ++w) {
      const double we = r.encounter_frequency[w];
      const bool low = w < r.low_encounter_frequency.size() && r.low_encounter_frequency[w] != 0;
      flagged = flagged || low;
      line(format("   %s%s%s%s%s%s%s%s", fixed(ratios[w], 9, 4).c_str(),
                  general(ratios[w] * lpp / u.l, 12).c_str(), general(zeta_a_si(s, c, w) / u.l, 12).c_str(),
                  general(r.wavenumber[w] * u.l, 12).c_str(), fixed(r.wave_frequency[w], 12, 4).c_str(),
                  fixed(we, 12, 4).c_str(), fixed(we * std::sqrt(lpp / g), 12, 4).c_str(), low ? " *" : ""));
    }
    if (flagged)
      line(
          "   * |OMEGA-E| BELOW THE VALIDITY THRESHOLD: THE MANUAL WARNS THAT SUCH RESULTS MAY BE "
          "UNREALISTIC (SECTION I)");
  }

  void motions(const ShipReport& s, const ConditionLabel& c, const engine::ConditionResult& r) {
    static const char* kNames[engine::kDegreesOfFreedom] = {"SURGE", "SWAY", "HEAVE", "ROLL", "PITCH", "YAW"};
    const auto& ratios = config_.matrix.wavelength_ratios;
    line();
    line(
        "   MOTIONS, NONDIMENSIONAL: SURGE, SWAY, HEAVE / ZETA-A; ROLL, PITCH, YAW / (K ZETA-A); PHASE: LAG "
        "(DEG) BEHIND THE CREST AT X = 0");
    std::string h1 = format("   %9s", "LAMBDA/L"), h2 = format("   %9s", "");
    for (const char* n : kNames) {
      h1 += centred(n, 16);
      h2 += format("%9s%7s", "AMPL", "PHASE");
    }
    line(h1);
    line(h2);
    for (std::size_t w = 0; w < ratios.size(); ++w) {
      std::string l = "   " + fixed(ratios[w], 9, 4);
      for (int j = 0; j < engine::kDegreesOfFreedom; ++j) {
        const cd x = cleaned(r.motion[w * engine::kDegreesOfFreedom + static_cast<std::size_t>(j)]);
        l += fixed(std::abs(x), 9, 4) + fixed(lag_deg(x), 7, 1);
      }
      line(l);
    }
    line();
    line(
        format("   MOTIONS FOR THE WAVE AMPLITUDE ZETA-A: SURGE, SWAY, HEAVE IN %s; ROLL, PITCH, YAW IN DEG "
               "(PHASES AS ABOVE)",
               s.u.length.c_str()));
    std::string h = format("   %9s%12s", "LAMBDA/L", "ZETA-A");
    for (const char* n : kNames) h += format("%12s", n);
    line(h);
    for (std::size_t w = 0; w < ratios.size(); ++w) {
      const double zeta = zeta_a_si(s, c, w);
      std::string l = "   " + fixed(ratios[w], 9, 4) + general(zeta / s.u.l, 12);
      for (int j = 0; j < engine::kDegreesOfFreedom; ++j) {
        const double a =
            std::abs(cleaned(r.motion[w * engine::kDegreesOfFreedom + static_cast<std::size_t>(j)]));
        // Translations times zeta_a; rotations times k zeta_a = pi / (lambda/H) (docs/conventions.md).
        l += j < 3 ? fixed(a * zeta / s.u.l, 12, 4) : fixed(a * 180.0 / c.condition.wave_steepness, 12, 4);
      }
      line(l);
    }
  }

  // The loads at the cuts Data Card Set 30 selects (STLD; all are computed, manual III-C), on the part
  // forward of the cut (Figure 3, docs/conventions.md). Cut k ends strip k: station numbers 1.5, 2.5, ...
  void loads(const ShipReport& s, const ConditionLabel& c, const engine::ConditionResult& r) {
    const engine::ShipModel& m = *s.model;
    if (!m.options.loads) return;
    line();
    if (r.n_cuts == 0) {
      line("   LOADS WERE NOT COMPUTED FOR THIS CONDITION");
      return;
    }
    const std::vector<int>& printed = s.hull->ship.report.printed_cuts;
    if (printed.empty()) {
      line("   LOADS: NO CUT IS SELECTED FOR PRINTING (DATA CARD SET 30, STLD)");
      return;
    }
    static const char* kNames[engine::kLoadComponents] = {"V2 HOR. SHEAR", "V3 VERT. SHEAR", "V4 TORSION",
                                                          "V5 VERT. BEND.", "V6 HOR. BEND."};
    const Units& u = s.u;
    const auto& ratios = config_.matrix.wavelength_ratios;
    const engine::Hull& hull = m.hull;
    const double rho_g = hull.water_density() * hull.gravity(), b = hull.beam(), lpp = hull.lpp();
    for (int k : printed) {
      if (k < 1 || static_cast<std::size_t>(k) > r.n_cuts ||
          static_cast<std::size_t>(k) > s.cuts_from_fp.size()) {
        line(format("   LOADS AT CUT %d: NO SUCH CUT (THE HULL HAS %zu)", k, r.n_cuts));
        continue;
      }
      const std::size_t cut = static_cast<std::size_t>(k - 1);
      const double x = s.cuts_from_fp[cut];
      line(
          format("   WAVE-INDUCED LOADS AT CUT %d, STATION %.3f (%s %s AFT OF THE FP), ON THE PART FORWARD "
                 "OF THE CUT (SMP MANUAL FIGURE 3)",
                 k, x / s.station_length, general(x / u.l, 1).c_str(), u.length.c_str()));
      line(
          "   NONDIMENSIONAL: V2, V3 / (RHO G ZETA-A B LPP); V4, V5, V6 / (RHO G ZETA-A B LPP**2); V4 ABOUT "
          "THE WATERLINE; V5 HOGGING "
          "POSITIVE");
      std::string h1 = format("   %9s", "LAMBDA/L"), h2 = format("   %9s", "");
      for (const char* n : kNames) {
        h1 += centred(n, 19);
        h2 += format("%12s%7s", "AMPL", "PHASE");
      }
      line(h1);
      line(h2);
      auto value = [&](std::size_t w, int v) {
        return cleaned(r.load[(w * r.n_cuts + cut) * engine::kLoadComponents + static_cast<std::size_t>(v)]);
      };
      for (std::size_t w = 0; w < ratios.size(); ++w) {
        std::string l = "   " + fixed(ratios[w], 9, 4);
        for (int v = 0; v < engine::kLoadComponents; ++v)
          l += sci(std::abs(value(w, v)), 12) + fixed(lag_deg(value(w, v)), 7, 1);
        line(l);
      }
      line(format("   FOR THE WAVE AMPLITUDE ZETA-A: V2, V3 IN %s; V4, V5, V6 IN %s (PHASES AS ABOVE)",
                  u.force.c_str(), u.moment.c_str()));
      std::string h = format("   %9s%12s", "LAMBDA/L", "ZETA-A");
      for (const char* n : {"V2", "V3", "V4", "V5", "V6"}) h += format("%14s", n);
      line(h);
      for (std::size_t w = 0; w < ratios.size(); ++w) {
        const double zeta = zeta_a_si(s, c, w);
        std::string l = "   " + fixed(ratios[w], 9, 4) + general(zeta / u.l, 12);
        for (int v = 0; v < engine::kLoadComponents; ++v) {
          const double force =
              std::abs(value(w, v)) * rho_g * zeta * b * lpp;  // N; the moments are force * Lpp
          l += v < 2 ? sci(force / u.f, 14) : sci(force * lpp / u.mo, 14);
        }
        line(l);
      }
      line();
    }
  }

  // The pressures at the offset points of the Data Card Set 29 sections (STPR): starboard points in the
  // manual's order, then the port mirror images off the centreplane (docs/conventions.md).
  void pressures(const ShipReport& s, const ConditionLabel& c, const engine::ConditionResult& r) {
    const engine::ShipModel& m = *s.model;
    if (m.options.pressure_sections.empty()) return;
    line();
    if (r.n_pressure_points == 0) {
      line("   PRESSURES WERE NOT COMPUTED FOR THIS CONDITION");
      return;
    }
    if (!s.pressure_problem.empty() || r.n_pressure_points != s.pressure_points.size()) {
      line("   PRESSURES: THE POINTS ARE UNKNOWN " +
           (s.pressure_problem.empty() ? std::string("(COUNT MISMATCH)") : s.pressure_problem));
      return;
    }
    const Units& u = s.u;
    const auto& ratios = config_.matrix.wavelength_ratios;
    const engine::Hull& hull = m.hull;
    const double rho_g = hull.water_density() * hull.gravity();
    const double pressure_unit = u.f / (u.l * u.l);
    std::size_t first = 0;
    while (first < s.pressure_points.size()) {
      const std::size_t strip = s.pressure_points[first].strip;
      std::size_t end = first;
      while (end < s.pressure_points.size() && s.pressure_points[end].strip == strip) ++end;
      const double x = hull.stations()[hull.strips()[strip].station].x_from_fp;
      line(format("   PRESSURES AT SECTION %zu, STATION %.3f (%s %s AFT OF THE FP; SMP MANUAL III-C, SET 29)",
                  strip + 1, x / s.station_length, general(x / u.l, 1).c_str(), u.length.c_str()));
      line(
          format("   P / (RHO G ZETA-A) AND PHASE LAG IN DEG; P IN %s FOR THE WAVE AMPLITUDE ZETA-A; DYNAMIC "
                 "PART ONLY (NO -RHO G Z)",
                 u.pressure.c_str()));
      for (std::size_t w0 = 0; w0 < ratios.size(); w0 += kPressureWavelengthsPerBlock) {
        const std::size_t w1 = std::min(ratios.size(), w0 + kPressureWavelengthsPerBlock);
        std::string h1 = format("   %6s%5s%10s%10s", "POINT", "SIDE", "Y", "Z"),
                    h2 = format("   %6s%5s%10s%10s", "", "", u.length.c_str(), u.length.c_str());
        for (std::size_t w = w0; w < w1; ++w) {
          h1 += centred(format("LAMBDA/L = %.4f", ratios[w]), 30);
          h2 += format("%10s%7s%13s", "P/RGZA", "PHASE", "P");
        }
        line(h1);
        line(h2);
        for (std::size_t p = first; p < end; ++p) {
          const engine::PressurePoint& pt = s.pressure_points[p];
          std::string l = format("   %6zu%5s", p - first + 1, pt.port ? "PORT" : "STBD") +
                          fixed(pt.y / u.l, 10, 3) + fixed(pt.z / u.l, 10, 3);
          for (std::size_t w = w0; w < w1; ++w) {
            const cd v = cleaned(r.pressure[w * r.n_pressure_points + p]);
            l += " " + fixed(std::abs(v), 9, 4) + fixed(lag_deg(v), 7, 1) +
                 sci(std::abs(v) * rho_g * zeta_a_si(s, c, w) / pressure_unit, 13);
          }
          line(l);
        }
      }
      line();
      first = end;
    }
  }

  const SweepConfig& config_;
  const std::map<std::size_t, engine::ConditionResult>& results_;
  std::vector<std::string> lines_;
  bool is_deck_ = false;
  std::optional<Deck> deck_;
  std::string out_;
};

}  // namespace

ReportUnits report_units(UnitSystem units) {
  DeckUnits d = DeckUnits::kMetersNewtons;  // SI: m, N, N m, kg
  if (units == UnitSystem::feet_long_tons) d = DeckUnits::kFeetTons;
  if (units == UnitSystem::meters_kilonewtons) d = DeckUnits::kMetersKilonewtons;
  const UnitWords w = unit_words(d);
  return {w.word, w.word2, w.word3, unit_factors(d)};
}

std::string smp_report(const SweepConfig& config,
                       const std::map<std::size_t, engine::ConditionResult>& results) {
  return Report(config, results).text();
}

}  // namespace seasweep::io
