#include "io/config/hull_toml.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "engine/errors.hpp"
#include "engine/hull/hydrostatics.hpp"
#include "engine/hull/section_shape.hpp"
#include "io/config/model_table.hpp"
#include "io/config/points_table.hpp"
#include "io/config/toml_fields.hpp"
#include "io/errors.hpp"
#include "io/name_check.hpp"

namespace seasweep::io {
namespace {

using engine::RollDampingModel;

constexpr const char* kSchema = "seasweep-hull-1";

struct NamedModel {
  const char* name;
  RollDampingModel model;
};
constexpr NamedModel kRollModels[] = {{"none", RollDampingModel::none},
                                      {"smp-option1", RollDampingModel::smp_option1},
                                      {"smp-option2", RollDampingModel::smp_option2},
                                      {"ikeda", RollDampingModel::ikeda}};

struct NamedTreatment {
  const char* name;
  engine::IrregularFrequencyMode value;
};
constexpr NamedTreatment kTreatments[] = {{"lid", engine::IrregularFrequencyMode::lid},
                                          {"interpolate", engine::IrregularFrequencyMode::interpolate},
                                          {"none", engine::IrregularFrequencyMode::none}};

std::vector<int> to_ints(const std::vector<long long>& v) { return {v.begin(), v.end()}; }

std::vector<engine::Station> read_stations(TomlTable& root) {
  std::vector<engine::Station> stations;
  for (TomlTable& t : root.tables("stations", true)) {
    engine::Station s;
    s.x_from_fp = t.number("x_from_fp_m", true).value_or(0.0);
    auto y = t.numbers("y_m", false);
    auto z = t.numbers("z_m", false);
    if (y.has_value() != z.has_value()) {
      t.problem(y ? "z_m" : "y_m",
                "missing; y_m and z_m come together (both absent on the two extreme stations)");
    } else if (y && y->size() != z->size()) {
      t.problem("z_m", "has " + std::to_string(z->size()) + " values but y_m has " +
                           std::to_string(y->size()) + "; expected one z per y");
    } else if (y) {
      for (std::size_t i = 0; i < y->size(); ++i) s.offsets.push_back({(*y)[i], (*z)[i]});
    }
    s.kind = engine::classify_contour(s.offsets);
    if (auto kind = t.string("kind", false)) {
      if (*kind == "surface-piercing")
        s.kind = engine::SectionKind::surface_piercing;
      else if (*kind == "submerged")
        s.kind = engine::SectionKind::submerged;
      else
        t.problem("kind", "found '" + *kind + "'; expected \"surface-piercing\" or \"submerged\"");
    }
    t.reject_unknown_keys();
    stations.push_back(std::move(s));
  }
  return stations;
}

engine::MassModel read_mass(TomlTable& root) {
  auto t = root.table("mass", true);
  if (!t) return engine::WholeShipMass{};
  const std::string kind = t->string("kind", true).value_or("whole-ship");
  engine::MassModel mass;
  if (kind == "whole-ship") {
    engine::WholeShipMass w;
    w.mass = t->number("mass_kg", true).value_or(0.0);
    w.zg = t->number("zg_m", true).value_or(0.0);
    w.roll_radius = t->number("roll_radius_m", true).value_or(0.0);
    w.pitch_radius = t->number("pitch_radius_m", true).value_or(0.0);
    w.yaw_radius = t->number("yaw_radius_m", true).value_or(0.0);
    w.product_xz = t->number("product_xz_kg_m2", false).value_or(0.0);
    w.lcg_from_fp = t->number("lcg_from_fp_m", false);
    mass = w;
  } else if (kind == "sectional") {
    std::vector<engine::SectionMass> sections;
    for (TomlTable& s : t->tables("sections", true)) {
      engine::SectionMass m;
      m.mass = s.number("mass_kg", true).value_or(0.0);
      m.x_from_fp = s.number("x_from_fp_m", true).value_or(0.0);
      m.z = s.number("z_m", true).value_or(0.0);
      m.roll_radius = s.number("roll_radius_m", true).value_or(0.0);
      m.yaw_radius = s.number("yaw_radius_m", false).value_or(0.0);
      s.reject_unknown_keys();
      sections.push_back(m);
    }
    mass = sections;
  } else {
    t->problem("kind", "found '" + kind + "'; expected \"whole-ship\" or \"sectional\"");
  }
  t->reject_unknown_keys();
  return mass;
}

engine::ConditionMatrix read_conditions(TomlTable& root) {
  engine::ConditionMatrix c;
  auto t = root.table("conditions", false);
  if (!t) return c;
  c.headings_deg = t->numbers("headings_deg", false).value_or(std::vector<double>{});
  for (double v : c.headings_deg) {
    if (!(v >= 0.0 && v < 360.0))
      t->problem("headings_deg", "found " + toml_number(v) + "; expected headings in [0, 360) degrees");
  }
  c.froude_numbers = t->numbers("froude_numbers", false).value_or(std::vector<double>{});
  c.wave_steepness = t->numbers("wave_steepness", false).value_or(std::vector<double>{});
  c.wavelength_ratios = t->numbers("wavelength_ratios", false).value_or(std::vector<double>{});
  for (double v : c.froude_numbers) {
    if (v < 0.0) t->problem("froude_numbers", "found " + toml_number(v) + "; expected Froude numbers >= 0");
  }
  for (double v : c.wave_steepness) {
    if (!(v > 0.0)) t->problem("wave_steepness", "found " + toml_number(v) + "; expected lambda/H > 0");
  }
  for (double v : c.wavelength_ratios) {
    if (!(v > 0.0)) t->problem("wavelength_ratios", "found " + toml_number(v) + "; expected lambda/Lpp > 0");
  }
  t->reject_unknown_keys();
  return c;
}

engine::AnalysisOptions read_options(TomlTable& root, RollDampingModel& roll_model, ReportOptions& report,
                                     std::size_t stations) {
  engine::AnalysisOptions o;
  auto t = root.table("options", false);
  if (!t) return o;
  o.loads = t->boolean("loads", false).value_or(false);
  o.end_terms = t->boolean("end_terms", false).value_or(false);
  const std::optional<long long> transom = t->integer("transom_section", false);
  const int last_section = stations >= 2 ? static_cast<int>(stations) - 2 : 0;
  // SMP manual III-C, Data Card Set 15: with the end terms on, the transom is the last section
  // (IXAST = NST-2); another would count the stern twice. Omitted: the last section.
  o.transom_section = static_cast<int>(transom.value_or(o.end_terms ? last_section : 0));
  if (o.end_terms && transom && *transom != last_section) {
    t->problem("transom_section",
               "found " + std::to_string(*transom) + "; expected " + std::to_string(last_section) +
                   ", the last section (end_terms = true; another section would count the stern twice)");
  }
  o.pressure_sections = to_ints(t->integers("pressure_sections", false).value_or(std::vector<long long>{}));
  report.printed_cuts = to_ints(t->integers("printed_cuts", false).value_or(std::vector<long long>{}));
  if (auto irr = t->string("irregular_frequencies", false)) {
    bool known = false;
    for (const auto& n : kTreatments) {
      if (*irr == n.name) {
        o.irregular_frequencies = n.value;
        known = true;
      }
    }
    if (!known)
      t->problem("irregular_frequencies",
                 "found '" + *irr + "'; expected \"lid\", \"interpolate\" or \"none\"");
  }
  if (auto p = t->string("print", false)) {
    if (*p == "max")
      report.print = PrintOption::max;
    else if (*p == "min")
      report.print = PrintOption::min;
    else
      t->problem("print", "found '" + *p + "'; expected \"max\" or \"min\"");
  }
  if (auto r = t->string("roll_damping", false)) {
    bool known = false;
    for (const auto& n : kRollModels) {
      if (*r == n.name) {
        roll_model = n.model;
        known = true;
      }
    }
    if (!known)
      t->problem("roll_damping",
                 "found '" + *r + "'; expected \"none\", \"smp-option1\", \"smp-option2\" or \"ikeda\"");
  }
  if (auto g = t->table("frequency_grid", false)) {
    if (auto n = g->integer("count", false)) o.frequency_grid.count = static_cast<int>(*n);
    o.frequency_grid.min_nondimensional = g->number("min_nondimensional", false);
    o.frequency_grid.max_nondimensional = g->number("max_nondimensional", false);
    g->reject_unknown_keys();
  }
  t->reject_unknown_keys();
  return o;
}

engine::RollDampingPair read_pair(TomlTable& t, const char* linear, const char* quadratic) {
  return {t.number(linear, true).value_or(0.0), t.number(quadratic, true).value_or(0.0)};
}

void read_roll_damping(TomlTable& root, engine::RollDampingInput& r,
                       std::vector<std::optional<double>>& roll_amplitude_estimates) {
  auto t = root.table("viscous_roll_damping", false);
  if (!t) return;
  r.option2_method = static_cast<int>(t->integer("option2_method", false).value_or(0));
  r.kinematic_viscosity = t->number("kinematic_viscosity_m2_s", false).value_or(r.kinematic_viscosity);
  r.submerged_length = t->number("submerged_length_m", false).value_or(0.0);
  if (auto f = t->string("flow", false)) {
    if (*f == "laminar")
      r.flow = engine::FlowRegime::laminar;
    else if (*f == "turbulent")
      r.flow = engine::FlowRegime::turbulent;
    else
      t->problem("flow", "found '" + *f + "'; expected \"laminar\" or \"turbulent\"");
  }
  r.eddy_shape_class = to_ints(t->integers("eddy_shape_class", false).value_or(std::vector<long long>{}));
  r.bilge_radius = t->numbers("bilge_radius_m", false).value_or(std::vector<double>{});
  r.bilge_keels = t->boolean("bilge_keels", false).value_or(false);
  r.bilge_keel_length = t->number("bilge_keel_length_m", false).value_or(0.0);
  r.bilge_keel_width = t->number("bilge_keel_width_m", false).value_or(0.0);
  for (TomlTable& b : t->tables("bilge_keel_sections", false)) {
    engine::BilgeKeelSection s;
    s.deadrise = b.number("deadrise_m", true).value_or(0.0);
    s.length_on_section = b.number("length_on_section_m", true).value_or(0.0);
    s.distance_to_cg_axis = b.number("distance_to_cg_axis_m", true).value_or(0.0);
    s.root_girth_from_waterline = b.number("root_girth_from_waterline_m", true).value_or(0.0);
    s.cos_angle = b.number("cos_angle", true).value_or(0.0);
    s.angle = b.number("angle_rad", true).value_or(0.0);
    b.reject_unknown_keys();
    r.bilge_keel_sections.push_back(s);
  }
  if (auto est = t->numbers("roll_amplitude_estimates_rad", false, true)) {
    for (double v : *est)
      roll_amplitude_estimates.push_back(std::isnan(v) ? std::nullopt : std::optional<double>(v));
  }
  for (TomlTable& p : t->tables("totals_per_froude", false)) {
    r.totals_per_froude.push_back(read_pair(p, "linear_N_m_s", "quadratic_N_m_s2"));
    p.reject_unknown_keys();
  }
  for (TomlTable& station : t->tables("percentages", false)) {
    std::vector<engine::RollDampingPair> row;
    auto lin = station.numbers("linear_percent", true).value_or(std::vector<double>{});
    auto quad = station.numbers("quadratic_percent", true).value_or(std::vector<double>{});
    if (lin.size() != quad.size())
      station.problem("quadratic_percent", "expected as many values as linear_percent");
    for (std::size_t i = 0; i < std::min(lin.size(), quad.size()); ++i) row.push_back({lin[i], quad[i]});
    station.reject_unknown_keys();
    r.percentages.push_back(row);
  }
  t->reject_unknown_keys();
}

}  // namespace

LoadedShip load_hull_toml_text(std::string_view text, const std::string& file_name) {
  const toml::table doc = parse_toml_text(text, file_name);
  TomlProblems problems(file_name);
  TomlTable root(doc, "", problems);

  if (auto schema = root.string("schema", true); schema && *schema != kSchema) {
    root.problem("schema", "found '" + *schema + "'; expected \"" + std::string(kSchema) + "\"");
  }
  const std::string name = root.string("name", true).value_or("");
  const std::string title = root.string("title", false).value_or("");
  for (const auto& [key, text] :
       {std::pair<const char*, const std::string&>{"name", name}, {"title", title}}) {
    if (auto c = control_character(text)) root.problem(key, "holds " + *c + "; expected printable text");
  }
  const double lpp = root.number("lpp_m", true).value_or(0.0);
  const double beam = root.number("beam_m", true).value_or(0.0);
  const double rho = root.number("water_density_kg_m3", false).value_or(engine::kSeawaterDensity);
  const double g = root.number("gravity_m_s2", false).value_or(engine::kStandardGravity);
  std::vector<engine::Station> stations = read_stations(root);
  engine::MassModel mass = read_mass(root);
  engine::ConditionMatrix conditions = read_conditions(root);
  engine::RollDampingInput roll;
  ReportOptions report;
  std::vector<std::optional<double>> roll_amplitude_estimates;
  engine::AnalysisOptions options = read_options(root, roll.model, report, stations.size());
  read_roll_damping(root, roll, roll_amplitude_estimates);
  engine::ModelOptions model;
  read_model_table(root).apply_to(model);
  std::vector<engine::ShipPointRequest> points = read_points_table(root);
  root.reject_unknown_keys();
  problems.throw_if_any();

  try {
    // The strip-ends switch shapes the hull's strips, which the motions and the loads share.
    engine::Hull hull =
        engine::Hull(name, lpp, beam, std::move(stations), rho, g).with_strip_ends(model.strip_ends);
    engine::ShipModel ship{title,           std::move(hull),       std::move(mass),
                           std::move(roll), std::move(conditions), std::move(options),
                           model,           std::move(points)};
    engine::compute_hydrostatics(ship.hull, ship.mass,
                                 ship.model);  // validates the mass data, the beam and GM before any work
    return {std::move(ship), UnitSystem::si, std::move(report), std::move(roll_amplitude_estimates)};
  } catch (const engine::ModelError& e) {
    throw ConfigError(file_name + ": " + e.what());
  }
}

LoadedShip load_hull_toml(const std::string& path) { return load_hull_toml_text(read_text_file(path), path); }

engine::ShipModel read_hull_toml_text(std::string_view text, const std::string& file_name) {
  return load_hull_toml_text(text, file_name).model;
}

engine::ShipModel read_hull_toml(const std::string& path) { return load_hull_toml(path).model; }

namespace {

template <class T, class F>
std::string array(const std::vector<T>& v, F format) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format(v[i]);
  return s + "]";
}

std::string numbers(const std::vector<double>& v) { return array(v, toml_number); }
std::string ints(const std::vector<int>& v) {
  return array(v, [](int i) { return std::to_string(i); });
}

}  // namespace

std::string write_hull_toml(const LoadedShip& ship) {
  const engine::ShipModel& m = ship.model;
  std::ostringstream o;
  const engine::Hull& h = m.hull;
  o << "# SeaSweep hull file (docs/hull-format.md). SI units; x is measured aft from the FP.\n";
  o << "schema = " << toml_string(kSchema) << "\n";
  o << "name = " << toml_string(h.name()) << "\n";
  o << "title = " << toml_string(m.title) << "\n";
  o << "lpp_m = " << toml_number(h.lpp()) << "\n";
  o << "beam_m = " << toml_number(h.beam()) << "\n";
  o << "water_density_kg_m3 = " << toml_number(h.water_density()) << "\n";
  o << "gravity_m_s2 = " << toml_number(h.gravity()) << "\n";

  o << "\n[options]\n";
  const engine::AnalysisOptions& op = m.options;
  o << "loads = " << (op.loads ? "true" : "false") << "\n";
  o << "end_terms = " << (op.end_terms ? "true" : "false") << "\n";
  o << "transom_section = " << op.transom_section << "\n";
  o << "pressure_sections = " << ints(op.pressure_sections) << "\n";
  o << "printed_cuts = " << ints(ship.report.printed_cuts) << "\n";
  for (const auto& n : kTreatments) {
    if (n.value == op.irregular_frequencies) o << "irregular_frequencies = " << toml_string(n.name) << "\n";
  }
  o << "print = " << toml_string(ship.report.print == PrintOption::max ? "max" : "min") << "\n";
  for (const auto& n : kRollModels) {
    if (n.model == m.roll_damping.model) o << "roll_damping = " << toml_string(n.name) << "\n";
  }
  const engine::FrequencyGridRequest& fg = op.frequency_grid;
  if (fg.count || fg.min_nondimensional || fg.max_nondimensional) {
    o << "\n[options.frequency_grid]\n";
    if (fg.count) o << "count = " << *fg.count << "\n";
    if (fg.min_nondimensional) o << "min_nondimensional = " << toml_number(*fg.min_nondimensional) << "\n";
    if (fg.max_nondimensional) o << "max_nondimensional = " << toml_number(*fg.max_nondimensional) << "\n";
  }

  o << write_model_table(m.model);

  o << "\n[conditions]\n";
  o << "headings_deg = " << numbers(m.conditions.headings_deg) << "\n";
  o << "froude_numbers = " << numbers(m.conditions.froude_numbers) << "\n";
  o << "wave_steepness = " << numbers(m.conditions.wave_steepness) << "\n";
  o << "wavelength_ratios = " << numbers(m.conditions.wavelength_ratios) << "\n";

  o << "\n[mass]\n";
  if (const auto* w = std::get_if<engine::WholeShipMass>(&m.mass)) {
    o << "kind = \"whole-ship\"\n";
    o << "mass_kg = " << toml_number(w->mass) << "\n";
    o << "zg_m = " << toml_number(w->zg) << "\n";
    o << "roll_radius_m = " << toml_number(w->roll_radius) << "\n";
    o << "pitch_radius_m = " << toml_number(w->pitch_radius) << "\n";
    o << "yaw_radius_m = " << toml_number(w->yaw_radius) << "\n";
    o << "product_xz_kg_m2 = " << toml_number(w->product_xz) << "\n";
    if (w->lcg_from_fp) o << "lcg_from_fp_m = " << toml_number(*w->lcg_from_fp) << "\n";
  } else {
    o << "kind = \"sectional\"\n";
    for (const engine::SectionMass& s : std::get<std::vector<engine::SectionMass>>(m.mass)) {
      o << "\n[[mass.sections]]\n";
      o << "mass_kg = " << toml_number(s.mass) << "\n";
      o << "x_from_fp_m = " << toml_number(s.x_from_fp) << "\n";
      o << "z_m = " << toml_number(s.z) << "\n";
      o << "roll_radius_m = " << toml_number(s.roll_radius) << "\n";
      o << "yaw_radius_m = " << toml_number(s.yaw_radius) << "\n";
    }
  }

  const engine::RollDampingInput& r = m.roll_damping;
  o << "\n[viscous_roll_damping]\n";
  o << "option2_method = " << r.option2_method << "\n";
  o << "kinematic_viscosity_m2_s = " << toml_number(r.kinematic_viscosity) << "\n";
  o << "submerged_length_m = " << toml_number(r.submerged_length) << "\n";
  o << "flow = " << toml_string(r.flow == engine::FlowRegime::laminar ? "laminar" : "turbulent") << "\n";
  o << "eddy_shape_class = " << ints(r.eddy_shape_class) << "\n";
  o << "bilge_radius_m = " << numbers(r.bilge_radius) << "\n";
  o << "bilge_keels = " << (r.bilge_keels ? "true" : "false") << "\n";
  o << "bilge_keel_length_m = " << toml_number(r.bilge_keel_length) << "\n";
  o << "bilge_keel_width_m = " << toml_number(r.bilge_keel_width) << "\n";
  std::vector<double> est;
  for (const auto& e : ship.roll_amplitude_estimates) est.push_back(e.value_or(std::nan("")));
  o << "roll_amplitude_estimates_rad = " << numbers(est) << "\n";
  for (const engine::BilgeKeelSection& b : r.bilge_keel_sections) {
    o << "\n[[viscous_roll_damping.bilge_keel_sections]]\n";
    o << "deadrise_m = " << toml_number(b.deadrise) << "\n";
    o << "length_on_section_m = " << toml_number(b.length_on_section) << "\n";
    o << "distance_to_cg_axis_m = " << toml_number(b.distance_to_cg_axis) << "\n";
    o << "root_girth_from_waterline_m = " << toml_number(b.root_girth_from_waterline) << "\n";
    o << "cos_angle = " << toml_number(b.cos_angle) << "\n";
    o << "angle_rad = " << toml_number(b.angle) << "\n";
  }
  for (const engine::RollDampingPair& p : r.totals_per_froude) {
    o << "\n[[viscous_roll_damping.totals_per_froude]]\n";
    o << "linear_N_m_s = " << toml_number(p.linear) << "\nquadratic_N_m_s2 = " << toml_number(p.quadratic)
      << "\n";
  }
  for (const auto& row : r.percentages) {
    std::vector<double> lin, quad;
    for (const auto& p : row) {
      lin.push_back(p.linear);
      quad.push_back(p.quadratic);
    }
    o << "\n[[viscous_roll_damping.percentages]]\n";
    o << "linear_percent = " << numbers(lin) << "\nquadratic_percent = " << numbers(quad) << "\n";
  }

  o << write_points_table(m.points);

  for (const engine::Station& s : h.stations()) {
    o << "\n[[stations]]\n";
    o << "x_from_fp_m = " << toml_number(s.x_from_fp) << "\n";
    if (s.offsets.empty()) continue;
    std::vector<double> y, z;
    for (const auto& p : s.offsets) {
      y.push_back(p.y);
      z.push_back(p.z);
    }
    if (s.kind != engine::classify_contour(s.offsets)) {
      o << "kind = "
        << toml_string(s.kind == engine::SectionKind::submerged ? "submerged" : "surface-piercing") << "\n";
    }
    o << "y_m = " << numbers(y) << "\n";
    o << "z_m = " << numbers(z) << "\n";
  }
  return o.str();
}

}  // namespace seasweep::io
