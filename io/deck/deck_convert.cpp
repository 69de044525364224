#include "io/deck/deck_convert.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "engine/errors.hpp"
#include "engine/hull/hydrostatics.hpp"
#include "engine/hull/section_shape.hpp"
#include "io/deck/deck_reader.hpp"
#include "io/deck/fixed_field.hpp"
#include "io/errors.hpp"
#include "io/name_check.hpp"

namespace seasweep::io {
namespace {

// Exact by definition: 1 ft = 0.3048 m; 1 lbf = 4.4482216152605 N; 1 long ton = 2240 lb.
constexpr double kFoot = 0.3048;
constexpr double kLongTonForce = 2240.0 * 4.4482216152605;

// SMP lists each section's mass in the deck order of Set 10; this maps a station index to it.
std::size_t deck_mass_index(std::size_t station, std::size_t nmas) {
  if (station == 0) return nmas - 2;
  if (station == nmas - 1) return nmas - 1;
  return station - 1;
}

InputLocation at(const std::string& file, int line, int card_set, const std::string& field) {
  return InputLocation{file, line, card_set, field, 0, 0};
}

// The nearest value an F10 field of a deck holds exactly (about 8 significant digits): converting a
// model to a deck rounds every real to it, as SMP's own cards would (docs/deck-format.md).
double fit_f10(double v) {
  if (!std::isfinite(v) || v == 0.0) return v;
  const Field field{"", 1, 10, 4};
  for (int digits = 17; digits >= 1; --digits) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    const double rounded = std::strtod(buf, nullptr);
    if (format_real(rounded, field)) return rounded;
  }
  return v;
}

void fit_all(std::vector<double>& values) {
  for (double& v : values) v = fit_f10(v);
}

// Rounds every real field of a converted ship to what its card can hold.
void fit_to_cards(Ship& d) {
  for (double* v : {&d.ell, &d.beam, &d.tmass, &d.e144, &d.e155, &d.e166, &d.e146, &d.zg, &d.vny, &d.grav,
                    &d.amodl, &d.akell, &d.beamkl}) {
    *v = fit_f10(*v);
  }
  for (auto* list : {&d.st1, &d.pmas, &d.xmas, &d.ymas, &d.zmas, &d.rrg, &d.hdg, &d.fn, &d.bam, &d.rd,
                     &d.stpr, &d.stld, &d.b2, &d.b3}) {
    fit_all(*list);
  }
  for (auto* table : {&d.y, &d.z, &d.pb2, &d.pb3}) {
    for (auto& row : *table) fit_all(row);
  }
  for (BilgeKeel& b : d.bilge_keel) {
    for (double* v : {&b.rfd, &b.deltad, &b.rkcd, &b.sd, &b.cosphd, &b.phid}) *v = fit_f10(*v);
  }
  for (auto& t : d.thmd) {
    if (t) t = fit_f10(*t);
  }
  if (d.omin) d.omin = fit_f10(*d.omin);
  if (d.omax) d.omax = fit_f10(*d.omax);
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace

UnitFactors unit_factors(DeckUnits units) {
  switch (units) {
    case DeckUnits::kFeetTons:
      return {kFoot, kLongTonForce};
    case DeckUnits::kMetersNewtons:
      return {1.0, 1.0};
    case DeckUnits::kMetersKilonewtons:
      return {1.0, 1000.0};
  }
  return {1.0, 1.0};
}

UnitSystem unit_system(DeckUnits units) {
  switch (units) {
    case DeckUnits::kFeetTons:
      return UnitSystem::feet_long_tons;
    case DeckUnits::kMetersNewtons:
      return UnitSystem::meters_newtons;
    case DeckUnits::kMetersKilonewtons:
      return UnitSystem::meters_kilonewtons;
  }
  return UnitSystem::si;
}

LoadedShip ship_from_deck(const Ship& d, const std::string& file, const std::string& name,
                          double water_density) {
  const UnitFactors u = unit_factors(d.units);
  const double lpp = d.ell * u.length;
  const double station_length = lpp / 20.0;  // SMP's stations: FP 0, AP 20 (manual III-A.1)
  const auto& first = d.lines.first;
  if (auto c = control_character(name)) {
    throw InputError(InputLocation{file, 0, 0, "hull name", 0, 0},
                     "'" + printable(name) + "', which holds " + *c,
                     "a hull name (the deck's file name) without control characters");
  }

  std::vector<engine::Station> stations;
  for (std::size_t i = 0; i < d.st1.size(); ++i) {
    engine::Station s;
    s.x_from_fp = d.st1[i] * station_length;
    const bool interior = i > 0 && i + 1 < d.st1.size();
    if (interior) {
      const std::size_t k = i - 1;
      for (std::size_t j = 0; j < d.y[k].size(); ++j)
        s.offsets.push_back({d.y[k][j] * u.length, d.z[k][j] * u.length});
      s.kind = engine::classify_contour(s.offsets);
      try {
        engine::validate_contour(s.offsets, s.kind);
      } catch (const engine::ModelError& e) {
        const int line = k < d.lines.y.size() ? d.lines.y[k] : first[8];
        throw InputError(at(file, line, 8, "Y, Z"), "the offsets of station ST1 = " + number_text(d.st1[i]),
                         "a valid section contour: " + e.detail());
      }
    }
    stations.push_back(std::move(s));
  }

  engine::MassModel mass;
  if (d.it != 0) {
    for (const auto& [v, field] :
         {std::pair{d.e144, "E144"}, std::pair{d.e155, "E155"}, std::pair{d.e166, "E166"}}) {
      if (v < 0.0)
        throw InputError(at(file, first[9], 9, field), number_text(v), "a squared radius ratio >= 0");
    }
    engine::WholeShipMass w;
    w.mass = d.tmass * u.mass();
    w.roll_radius = lpp * std::sqrt(d.e144);
    w.pitch_radius = lpp * std::sqrt(d.e155);
    w.yaw_radius = lpp * std::sqrt(d.e166);
    w.product_xz = d.e146 * w.mass * lpp * lpp;
    w.zg = d.zg * u.length;
    if (!(w.mass > 0.0))
      throw InputError(at(file, first[9], 9, "TMASS"), number_text(d.tmass), "a positive total mass");
    mass = w;
  } else {
    const std::size_t nmas = d.pmas.size();
    if (nmas != d.st1.size()) {
      throw InputError(at(file, first[5], 5, "NMAS"), std::to_string(nmas),
                       "NMAS = NST = " + std::to_string(d.st1.size()) + " when IT = 0");
    }
    std::vector<engine::SectionMass> sections(nmas);
    const double reference_x = d.st1.front() * station_length;
    for (std::size_t s = 0; s < nmas; ++s) {
      const std::size_t p = deck_mass_index(s, nmas);
      sections[s] = {d.pmas[p] * u.mass(), reference_x + d.xmas[p] * u.length, d.ymas[p] * u.length,
                     d.zmas[p] * u.length, d.rrg[p] * u.length};
    }
    mass = sections;
  }

  engine::RollDampingInput r;
  r.model = d.idamp == 2 ? engine::RollDampingModel::smp_option2 : engine::RollDampingModel::smp_option1;
  // With ML = 1 there is no Set 33 (docs/deck-format.md): the sectional split of Option 2 is not used.
  r.option2_method = d.idamp == 2 && d.iprcnt == 1 && !card_set_present(d, 33) ? 0 : d.iprcnt;
  r.kinematic_viscosity = d.vny * u.length * u.length;
  r.submerged_length = d.amodl * u.length;
  r.flow = d.mod == 1 ? engine::FlowRegime::laminar : engine::FlowRegime::turbulent;
  r.eddy_shape_class = d.its;
  for (double v : d.rd) r.bilge_radius.push_back(v * u.length);
  r.bilge_keels = d.ibilge == 1;
  r.bilge_keel_length = d.akell * u.length;
  r.bilge_keel_width = d.beamkl * u.length;
  for (const BilgeKeel& b : d.bilge_keel) {
    r.bilge_keel_sections.push_back(
        {b.rfd * u.length, b.deltad * u.length, b.rkcd * u.length, b.sd * u.length, b.cosphd, b.phid});
  }
  for (std::size_t j = 0; j < d.b2.size(); ++j)
    r.totals_per_froude.push_back({d.b2[j] * u.moment(), d.b3[j] * u.moment()});
  for (std::size_t k = 0; k < d.pb2.size(); ++k) {
    std::vector<engine::RollDampingPair> row;
    for (std::size_t j = 0; j < d.pb2[k].size(); ++j) row.push_back({d.pb2[k][j], d.pb3[k][j]});
    r.percentages.push_back(row);
  }

  engine::ConditionMatrix c;
  c.headings_deg = d.hdg;
  for (double h : d.hdg) {
    if (!(h >= 0.0 && h < 360.0))
      throw InputError(at(file, first[18], 18, "HDG"), number_text(h), "headings in [0, 360) degrees");
  }
  c.froude_numbers = d.fn;
  for (int v : d.inwstp) c.wave_steepness.push_back(v);
  c.wavelength_ratios = d.bam;

  engine::AnalysisOptions o;
  o.loads = d.ml == 2;
  o.end_terms = d.iend == 1;
  o.transom_section = d.ixast;
  for (std::size_t k = 0; k < d.stpr.size(); ++k) {
    if (d.stpr[k] != 0.0) o.pressure_sections.push_back(static_cast<int>(k) + 1);
  }
  o.frequency_grid = {d.nfr, d.omin, d.omax};
  // IRR = 2 asks for SMP's interpolation; IRR = 1 ("none exist") and blank get the lid, which is
  // exact where there are none and removes them where there are (docs/deck-format.md).
  o.irregular_frequencies =
      d.irr == 2 ? engine::IrregularFrequencyMode::interpolate : engine::IrregularFrequencyMode::lid;

  const double gravity = d.grav * u.length;
  try {
    engine::Hull hull(name, lpp, d.beam * u.length, std::move(stations), water_density, gravity);
    engine::ShipModel model{
        d.title, std::move(hull), std::move(mass), std::move(r), std::move(c), std::move(o), {}, {}};
    engine::compute_hydrostatics(model.hull, model.mass);  // validates the buoyancy and the mass data
    ReportOptions report;
    report.print = d.prntop == "MIN" ? PrintOption::min : PrintOption::max;
    for (std::size_t k = 0; k < d.stld.size(); ++k) {
      if (d.stld[k] != 0.0) report.printed_cuts.push_back(static_cast<int>(k) + 1);
    }
    return {std::move(model), unit_system(d.units), std::move(report), d.thmd};
  } catch (const engine::ModelError& e) {
    const bool mass_problem =
        e.field().find("mass") != std::string::npos || e.field().find("radius") != std::string::npos;
    const int set = mass_problem ? (d.it != 0 ? 9 : 10) : (e.field() == "stations" ? 6 : 7);
    throw InputError(at(file, first[set], set, e.field()), e.detail(), "valid ship data");
  }
}

std::vector<LoadedShip> load_deck_ships(const std::string& path, double water_density) {
  const Deck deck = read_deck(path);
  const std::string stem = std::filesystem::path(path).stem().string();
  std::vector<LoadedShip> ships;
  for (std::size_t i = 0; i < deck.ships.size(); ++i) {
    const std::string name = i == 0 ? stem : stem + "-" + std::to_string(i + 1);
    ships.push_back(ship_from_deck(deck.ships[i], path, name, water_density));
  }
  return ships;
}

Ship deck_ship_from_model(const LoadedShip& ship, DeckUnits units, const std::string& source) {
  const engine::ShipModel& m = ship.model;
  const UnitFactors u = unit_factors(units);
  const engine::Hull& h = m.hull;
  const double station_length = h.lpp() / 20.0;
  auto fail = [&](const std::string& field, const std::string& found, const std::string& expected) {
    throw InputError(InputLocation{source, 0, 0, field, 0, 0}, found,
                     expected + " to be written as an SMP deck");
  };

  if (!(m.model == engine::ModelOptions{})) {
    fail("model", "switches other than the defaults",
         "the default [model] switches (a deck has no cards for them; "
         "docs/theory/model-switches.md)");
  }
  if (!m.points.empty()) {
    fail("points", std::to_string(m.points.size()) + " [[points]]",
         "no [[points]] (a deck has no cards for them; give them in a sweep config's [[points]] instead)");
  }

  Ship d;
  d.prntop = ship.report.print == PrintOption::min ? "MIN" : "MAX";
  d.title = m.title;
  const UnitWords words = unit_words(units);
  d.word = words.word;
  d.word2 = words.word2;
  d.word3 = words.word3;
  d.units = units;
  d.nst = static_cast<int>(h.stations().size());
  d.ell = h.lpp() / u.length;
  d.beam = h.beam() / u.length;
  for (const engine::Station& s : h.stations()) d.st1.push_back(s.x_from_fp / station_length);
  for (std::size_t i = 1; i + 1 < h.stations().size(); ++i) {
    const engine::HalfContour& c = h.stations()[i].offsets;
    if (d.nut == 0) d.nut = static_cast<int>(c.size());
    if (static_cast<int>(c.size()) != d.nut) {
      fail("stations[" + std::to_string(i) + "]", std::to_string(c.size()) + " offsets",
           "the same number of offsets on every station (NUT = " + std::to_string(d.nut) + ")");
    }
    std::vector<double> y, z;
    for (const engine::Point2& p : c) {
      y.push_back(p.y / u.length);
      z.push_back(p.z / u.length);
    }
    d.y.push_back(y);
    d.z.push_back(z);
  }

  if (const auto* w = std::get_if<engine::WholeShipMass>(&m.mass)) {
    if (w->lcg_from_fp) {
      const double lcb = engine::compute_buoyancy(h).lcb_from_fp;
      if (std::abs(*w->lcg_from_fp - lcb) > 1e-9 * h.lpp()) {
        fail("mass.lcg_from_fp_m", number_text(*w->lcg_from_fp),
             "an LCG equal to the LCB " + number_text(lcb) + " m (Data Card Set 9 has no LCG)");
      }
    }
    d.it = 1;
    d.nmas = 1;
    d.tmass = w->mass / u.mass();
    const double l2 = h.lpp() * h.lpp();
    d.e144 = w->roll_radius * w->roll_radius / l2;
    d.e155 = w->pitch_radius * w->pitch_radius / l2;
    d.e166 = w->yaw_radius * w->yaw_radius / l2;
    d.e146 = w->product_xz / (w->mass * l2);
    d.zg = w->zg / u.length;
  } else {
    const auto& sections = std::get<std::vector<engine::SectionMass>>(m.mass);
    if (sections.size() != h.stations().size()) {
      fail("mass.sections", std::to_string(sections.size()) + " mass points",
           "one mass point per station (NMAS = NST = " + std::to_string(h.stations().size()) + ")");
    }
    d.it = 0;
    d.nmas = d.nst;
    const std::size_t n = sections.size();
    d.pmas.resize(n);
    d.xmas.resize(n);
    d.ymas.resize(n);
    d.zmas.resize(n);
    d.rrg.resize(n);
    const double reference_x = h.stations().front().x_from_fp;
    for (std::size_t s = 0; s < n; ++s) {
      const std::size_t p = deck_mass_index(s, n);
      d.pmas[p] = sections[s].mass / u.mass();
      d.xmas[p] = (sections[s].x_from_fp - reference_x) / u.length;
      d.ymas[p] = sections[s].yaw_radius / u.length;
      d.zmas[p] = sections[s].z / u.length;
      d.rrg[p] = sections[s].roll_radius / u.length;
    }
  }

  const engine::ConditionMatrix& c = m.conditions;
  if (c.headings_deg.empty() || c.froude_numbers.empty() || c.wave_steepness.empty() ||
      c.wavelength_ratios.empty()) {
    fail("conditions", "an empty list",
         "headings, Froude numbers, wave steepnesses and wavelength ratios (Data Card Sets 16-20)");
  }
  d.nok = static_cast<int>(c.wavelength_ratios.size());
  d.nob = static_cast<int>(c.froude_numbers.size());
  d.noh = static_cast<int>(c.headings_deg.size());
  d.nwstp = static_cast<int>(c.wave_steepness.size());
  for (double v : c.wave_steepness) {
    if (v != std::round(v))
      fail("conditions.wave_steepness", number_text(v), "integer lambda/H values (INWSTP is an I6 field)");
    d.inwstp.push_back(static_cast<int>(v));
  }
  d.hdg = c.headings_deg;
  d.fn = c.froude_numbers;
  d.bam = c.wavelength_ratios;

  const engine::AnalysisOptions& o = m.options;
  d.ixast = o.transom_section;
  d.nfr = o.frequency_grid.count;
  d.omin = o.frequency_grid.min_nondimensional;
  d.omax = o.frequency_grid.max_nondimensional;
  switch (o.irregular_frequencies) {
    case engine::IrregularFrequencyMode::lid:
      d.irr = std::nullopt;
      break;
    case engine::IrregularFrequencyMode::interpolate:
      d.irr = 2;
      break;
    case engine::IrregularFrequencyMode::none:
      d.irr = 1;
      break;
  }
  d.ml = o.loads ? 2 : 1;
  d.iend = o.end_terms ? 1 : 2;
  d.ipres = o.pressure_sections.empty() ? 2 : 1;
  const std::size_t nsec = h.stations().size() - 2;
  if (d.ipres == 1) {
    d.stpr.assign(nsec, 0.0);
    for (int k : o.pressure_sections) {
      if (k < 1 || static_cast<std::size_t>(k) > nsec)
        fail("options.pressure_sections", std::to_string(k), "section numbers 1.." + std::to_string(nsec));
      d.stpr[static_cast<std::size_t>(k - 1)] = 1.0;
    }
  }
  if (d.it == 0) {
    d.stld.assign(nsec - 1, 0.0);
    for (int k : ship.report.printed_cuts) {
      if (k < 1 || static_cast<std::size_t>(k) > nsec - 1)
        fail("options.printed_cuts", std::to_string(k), "cut numbers 1.." + std::to_string(nsec - 1));
      d.stld[static_cast<std::size_t>(k - 1)] = 1.0;
    }
  }

  const engine::RollDampingInput& r = m.roll_damping;
  if (r.model == engine::RollDampingModel::ikeda) {
    fail("options.roll_damping", "\"ikeda\"",
         "SMP roll damping (Option 1 or 2); Ikeda's method exists only in TOML hulls");
  }
  d.ibilge = r.bilge_keels ? 1 : 2;
  d.vny = r.kinematic_viscosity / (u.length * u.length);
  d.grav = h.gravity() / u.length;
  d.amodl = r.submerged_length / u.length;
  d.mod = r.flow == engine::FlowRegime::laminar ? 1 : 2;
  if (r.model == engine::RollDampingModel::none) {
    // Option 2, Method 1 with zero totals spread evenly (Sets 32-33): no viscous damping.
    d.idamp = 2;
    d.iprcnt = 1;
    d.b2.assign(c.froude_numbers.size(), 0.0);
    d.b3.assign(c.froude_numbers.size(), 0.0);
    if (card_set_present(d, 33)) {
      d.pb2.assign(nsec, std::vector<double>(c.froude_numbers.size(), 100.0 / static_cast<double>(nsec)));
      d.pb3 = d.pb2;
    }
  } else {
    d.idamp = r.model == engine::RollDampingModel::smp_option2 ? 2 : 1;
    d.iprcnt = r.option2_method;
    if (d.idamp == 2 && d.iprcnt == 0) {
      // Motions only: IPRCNT = 1 without Set 33. Loads need the sectional split.
      if (d.ml == 2)
        fail("viscous_roll_damping.option2_method", "0",
             "1 (Set 33 percentages) or 2 (from Option 1) with loads");
      d.iprcnt = 1;
    }
    d.its = r.eddy_shape_class;
    for (double v : r.bilge_radius) d.rd.push_back(v / u.length);
    d.akell = r.bilge_keel_length / u.length;
    d.beamkl = r.bilge_keel_width / u.length;
    for (const engine::BilgeKeelSection& b : r.bilge_keel_sections) {
      d.bilge_keel.push_back({b.deadrise / u.length, b.length_on_section / u.length,
                              b.distance_to_cg_axis / u.length, b.root_girth_from_waterline / u.length,
                              b.cos_angle, b.angle});
    }
    d.thmd = ship.roll_amplitude_estimates;
    for (const engine::RollDampingPair& p : r.totals_per_froude) {
      d.b2.push_back(p.linear / u.moment());
      d.b3.push_back(p.quadratic / u.moment());
    }
    for (const auto& row :
         card_set_present(d, 33) ? r.percentages : std::vector<std::vector<engine::RollDampingPair>>{}) {
      std::vector<double> a, b;
      for (const auto& p : row) {
        a.push_back(p.linear);
        b.push_back(p.quadratic);
      }
      d.pb2.push_back(a);
      d.pb3.push_back(b);
    }
    if (computes_roll_damping(d)) {
      if (d.its.size() != nsec)
        fail("viscous_roll_damping.eddy_shape_class", std::to_string(d.its.size()) + " values",
             std::to_string(nsec) + " values, one per section (Data Card Set 25)");
      if (d.rd.size() != nsec)
        fail("viscous_roll_damping.bilge_radius_m", std::to_string(d.rd.size()) + " values",
             std::to_string(nsec) + " values, one per section (Data Card Set 26)");
      if (d.ibilge == 1 && d.bilge_keel.size() != nsec)
        fail("viscous_roll_damping.bilge_keel_sections", std::to_string(d.bilge_keel.size()) + " rows",
             std::to_string(nsec) + " rows (Data Card Set 28)");
      const std::size_t nhf = c.headings_deg.size() * c.froude_numbers.size() * c.wave_steepness.size();
      if (d.thmd.empty()) d.thmd.assign(nhf, std::nullopt);
      if (d.thmd.size() != nhf)
        fail("viscous_roll_damping.roll_amplitude_estimates_rad", std::to_string(d.thmd.size()) + " values",
             std::to_string(nhf) + " values, NOH x NOB x NWSTP (Data Card Set 31)");
    }
    if (d.idamp == 2 && d.b2.size() != c.froude_numbers.size()) {
      fail("viscous_roll_damping.totals_per_froude", std::to_string(d.b2.size()) + " entries",
           "one per Froude number (Data Card Set 32)");
    }
  }
  fit_to_cards(d);
  return d;
}

}  // namespace seasweep::io
