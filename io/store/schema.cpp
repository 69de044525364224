#include "io/store/schema.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

namespace seasweep::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> complex_values(const std::vector<std::complex<double>>& v) {
  // std::complex<double> is laid out as double[2] (re, im): the trailing `complex` dimension.
  std::vector<double> out(v.size() * 2);
  for (std::size_t i = 0; i < v.size(); ++i) {
    out[2 * i] = v[i].real();
    out[2 * i + 1] = v[i].imag();
  }
  return out;
}

template <typename T>
std::vector<double> as_doubles(const std::vector<T>& v) {
  return std::vector<double>(v.begin(), v.end());
}

std::vector<VariableDescriptor> make_condition_variables() {
  using engine::ConditionResult;
  using h5::ElementType;
  std::vector<VariableDescriptor> t;

  t.push_back(
      {"motion",
       Placement::root,
       Scope::condition,
       {"wavelength_ratio", "dof", "complex"},
       ElementType::f64,
       kNaN,
       "1",
       "motion transfer function: surge, sway, heave per wave amplitude; roll, pitch, yaw per wave slope",
       {},
       {},
       nullptr,
       [](const ConditionResult& r) { return complex_values(r.motion); },
       nullptr});
  t.push_back({"encounter_frequency",
               Placement::root,
               Scope::hull_heading_froude,
               {"wavelength_ratio"},
               ElementType::f64,
               kNaN,
               "rad s-1",
               "encounter frequency omega_e = omega - omega^2 V cos(heading) / g, with its sign",
               {},
               {},
               nullptr,
               [](const ConditionResult& r) { return r.encounter_frequency; },
               nullptr});
  t.push_back({"wave_frequency",
               Placement::root,
               Scope::hull,
               {"wavelength_ratio"},
               ElementType::f64,
               kNaN,
               "rad s-1",
               "wave frequency omega",
               {},
               {},
               nullptr,
               [](const ConditionResult& r) { return r.wave_frequency; },
               nullptr});
  t.push_back({"wavenumber",
               Placement::root,
               Scope::hull,
               {"wavelength_ratio"},
               ElementType::f64,
               kNaN,
               "rad m-1",
               "wavenumber k = omega^2 / g",
               {},
               {},
               nullptr,
               [](const ConditionResult& r) { return r.wavenumber; },
               nullptr});
  t.push_back({"low_encounter_frequency",
               Placement::root,
               Scope::condition,
               {"wavelength_ratio"},
               ElementType::u8,
               0.0,
               "",
               "1 where |omega_e| is below the validity threshold of strip theory",
               {{"flag_meanings", "valid low_encounter_frequency"}},
               {0.0, 1.0},
               nullptr,
               [](const ConditionResult& r) { return as_doubles(r.low_encounter_frequency); },
               nullptr});
  t.push_back({"roll_amplitude",
               Placement::root,
               Scope::condition,
               {},
               ElementType::f64,
               kNaN,
               "rad",
               "converged maximum roll amplitude of the quasi-linear roll iteration",
               {},
               {},
               nullptr,
               [](const ConditionResult& r) { return std::vector<double>{r.roll.max_roll_amplitude}; },
               nullptr});
  t.push_back({"roll_damping_equivalent",
               Placement::root,
               Scope::condition,
               {},
               ElementType::f64,
               kNaN,
               "N m s",
               "linearised viscous roll damping B44 used in the last roll iteration",
               {},
               {},
               nullptr,
               [](const ConditionResult& r) { return std::vector<double>{r.roll.b44_equivalent}; },
               nullptr});
  t.push_back(
      {"roll_iterations",
       Placement::root,
       Scope::condition,
       {},
       ElementType::i32,
       0.0,
       "1",
       "iterations of the quasi-linear roll iteration",
       {},
       {},
       nullptr,
       [](const ConditionResult& r) { return std::vector<double>{static_cast<double>(r.roll.iterations)}; },
       nullptr});
  t.push_back({"roll_converged",
               Placement::root,
               Scope::condition,
               {},
               ElementType::u8,
               0.0,
               "",
               "1 if the quasi-linear roll iteration converged",
               {{"flag_meanings", "not_converged converged"}},
               {0.0, 1.0},
               nullptr,
               [](const ConditionResult& r) { return std::vector<double>{r.roll.converged ? 1.0 : 0.0}; },
               nullptr});
  t.push_back(
      {"status",
       Placement::root,
       Scope::condition,
       {},
       ElementType::i8,
       0.0,
       "",
       "condition status: 0 not computed, 1 ok, 2 ok with warnings, negative failed (-4: roll iteration not "
       "converged, roll-coupled data NaN)",
       {{"flag_meanings", status_flag_meanings()}},
       status_flag_values(),
       nullptr,
       [](const ConditionResult& r) { return std::vector<double>{static_cast<double>(r.status)}; },
       nullptr});
  t.push_back({"message",
               Placement::root,
               Scope::condition,
               {},
               ElementType::text,
               0.0,
               "",
               "why the condition failed, or its warnings joined",
               {},
               {},
               nullptr,
               nullptr,
               [](const ConditionResult& r) { return r.message; }});
  t.push_back({"sectional_load",
               Placement::hull_group,
               Scope::condition,
               {"wavelength_ratio", "cut", "load_component", "complex"},
               ElementType::f64,
               kNaN,
               "1",
               "sectional load on the part forward of the cut: shear / (rho g zeta_a B Lpp), "
               "moments / (rho g zeta_a B Lpp^2)",
               {},
               {},
               [](const StoreSpec& s) { return s.loads; },
               [](const ConditionResult& r) { return complex_values(r.load); },
               nullptr});
  t.push_back({"pressure",
               Placement::hull_group,
               Scope::condition,
               {"wavelength_ratio", "pressure_point", "complex"},
               ElementType::f64,
               kNaN,
               "1",
               "hull pressure p / (rho g zeta_a)",
               {},
               {},
               [](const StoreSpec& s) { return s.pressures; },
               [](const ConditionResult& r) { return complex_values(r.pressure); },
               nullptr});
  // The equations of motion (ConditionResult): [-omega_e^2 (M + A) + i omega_e B + C] eta = F.
  auto coefficients = [](const StoreSpec& s) { return s.coefficients; };
  const std::vector<std::string> matrix_dims = {"wavelength_ratio", "dof", "dof_j"};
  t.push_back(
      {"added_mass",
       Placement::hull_group,
       Scope::condition,
       matrix_dims,
       ElementType::f64,
       kNaN,
       "kg, kg m, kg m2 by mode pair",
       "added mass A_ij at the encounter frequency (force of mode dof per acceleration of mode dof_j), "
       "with the speed terms, program frame, about the origin",
       {},
       {},
       coefficients,
       [](const ConditionResult& r) { return r.added_mass; },
       nullptr});
  t.push_back({"damping",
               Placement::hull_group,
               Scope::condition,
               matrix_dims,
               ElementType::f64,
               kNaN,
               "kg s-1, kg m s-1, kg m2 s-1 by mode pair",
               "potential damping B_ij at the encounter frequency, with the speed terms, without the viscous "
               "roll damping (roll_damping_equivalent), program frame, about the origin",
               {},
               {},
               coefficients,
               [](const ConditionResult& r) { return r.damping; },
               nullptr});
  t.push_back({"excitation",
               Placement::hull_group,
               Scope::condition,
               {"wavelength_ratio", "dof", "complex"},
               ElementType::f64,
               kNaN,
               "N m-1, N m m-1 by mode",
               "wave exciting force and moment per unit wave amplitude (Froude-Krylov + diffraction), "
               "program frame, about the origin",
               {},
               {},
               coefficients,
               [](const ConditionResult& r) { return complex_values(r.excitation); },
               nullptr});
  t.push_back({"viscous_roll_damping",
               Placement::hull_group,
               Scope::condition,
               {"wavelength_ratio"},
               ElementType::f64,
               kNaN,
               "N m s",
               "linearised viscous roll damping added to B44 at this wavelength in the final solve",
               {},
               {},
               coefficients,
               [](const ConditionResult& r) { return r.viscous_roll_damping; },
               nullptr});
  t.push_back({"restoring",
               Placement::hull_group,
               Scope::hull,
               {"dof", "dof_j"},
               ElementType::f64,
               kNaN,
               "N m-1, N, N m by mode pair",
               "hydrostatic restoring matrix C_ij about the origin",
               {},
               {},
               coefficients,
               [](const ConditionResult& r) { return r.restoring; },
               nullptr});
  t.push_back({"mass_matrix",
               Placement::hull_group,
               Scope::hull,
               {"dof", "dof_j"},
               ElementType::f64,
               kNaN,
               "kg, kg m, kg m2 by mode pair",
               "rigid-body mass matrix M_ij about the origin",
               {},
               {},
               coefficients,
               [](const ConditionResult& r) { return r.mass_matrix; },
               nullptr});
  // The motions of the hull's [[points]] (docs/theory/point-motion.md), and the added resistance.
  auto points = [](const StoreSpec& s) {
    return std::any_of(s.hulls.begin(), s.hulls.end(),
                       [](const HullInfo& h) { return !h.point_name.empty(); });
  };
  t.push_back({"point_motion",
               Placement::hull_group,
               Scope::condition,
               {"wavelength_ratio", "point", "point_component", "complex"},
               ElementType::f64,
               kNaN,
               "m m-1, m s-1 m-1, m s-2 m-1 by point_component",
               "rigid-body displacement, velocity and acceleration of the point per wave amplitude, program "
               "frame axes (x aft, y to starboard, z up); NaN for a point without the motion role",
               {},
               {},
               points,
               [](const ConditionResult& r) { return complex_values(r.point_motion); },
               nullptr});
  t.push_back(
      {"relative_motion",
       Placement::hull_group,
       Scope::condition,
       {"wavelength_ratio", "point", "complex"},
       ElementType::f64,
       kNaN,
       "m m-1",
       "vertical motion of the local wave relative to the point per wave amplitude, positive when the "
       "water rises past the point; NaN for a point without the relative role",
       {{"relative_motion_wave",
         "incident; incident + radiated + diffracted where the hull group attribute "
         "model_relative_motion_radiated_diffracted is 1"}},
       {},
       points,
       [](const ConditionResult& r) { return complex_values(r.relative_motion); },
       nullptr});
  t.push_back(
      {"added_resistance",
       Placement::root,
       Scope::condition,
       {"wavelength_ratio"},
       ElementType::f64,
       kNaN,
       "1",
       "mean added resistance in regular waves R_aw / (rho g zeta_a^2 B^2 / Lpp), Gerritsma-Beukelman "
       "radiated energy; NaN in following to quartering seas (heading below 90 or above 270)",
       {},
       {},
       nullptr,
       [](const ConditionResult& r) { return r.added_resistance; },
       nullptr});
  return t;
}

}  // namespace

const std::vector<VariableDescriptor>& condition_variables() {
  static const std::vector<VariableDescriptor> table = make_condition_variables();
  return table;
}

std::string stored_name(const VariableDescriptor& v, std::int64_t schema_version) {
  // Renames by the version that made them; a store older than the rename has the old name.
  struct Rename {
    std::int64_t since;
    const char* name;
    const char* before;
  };
  static constexpr Rename kRenames[] = {{2, "sectional_load", "load"}};
  for (const Rename& r : kRenames)
    if (v.name == r.name && schema_version < r.since) return r.before;
  return v.name;
}

bool stored_in_version(const VariableDescriptor& v, std::int64_t schema_version) {
  static constexpr std::pair<const char*, std::int64_t> kIntroduced[] = {
      {"point_motion", 2}, {"relative_motion", 2}, {"added_resistance", 2}};
  for (const auto& [name, since] : kIntroduced)
    if (v.name == name) return schema_version >= since;
  return true;
}

std::vector<std::string> hull_group_axes(const StoreSpec& spec) {
  std::vector<std::string> axes = {"heading", "froude_number", "wave_steepness", "wavelength_ratio", "dof"};
  if (spec.coefficients) axes.push_back("dof_j");
  axes.push_back("complex");
  return axes;
}

std::vector<NumericAttribute> hull_attributes(const engine::Hull& hull, const engine::Hydrostatics& hs,
                                              const engine::ModelOptions& model) {
  const auto flag = [](bool on) { return on ? 1.0 : 0.0; };
  return {
      {"Lpp", hull.lpp(), "m"},
      {"beam", hull.beam(), "m"},
      {"draft", hs.draft, "m"},
      {"water_density", hull.water_density(), "kg m-3"},
      {"gravity", hull.gravity(), "m s-2"},
      {"volume", hs.volume, "m3"},
      {"displacement", hs.displacement_mass, "kg"},
      {"mass", hs.mass, "kg"},
      {"origin_from_fp", hs.origin_from_fp, "m"},
      {"LCB", hs.lcb, "m"},
      {"LCG", hs.lcg, "m"},
      {"LCF", hs.lcf, "m"},
      {"ZB", hs.zb, "m"},
      {"ZG", hs.zg, "m"},
      {"KB", hs.kb, "m"},
      {"waterplane_area", hs.waterplane_area, "m2"},
      {"BM_T", hs.bm_t, "m"},
      {"BM_L", hs.bm_l, "m"},
      {"GM", hs.gm_t, "m"},
      {"GM_L", hs.gm_l, "m"},
      {"C33", hs.c33, "N m-1"},
      {"C35", hs.c35, "N"},
      {"C44", hs.c44, "N m"},
      {"C55", hs.c55, "N m"},
      // docs/theory/model-switches.md
      {"model_surge_pressure_pitch_moment", flag(model.surge_pressure_pitch_moment), ""},
      {"model_pitch_restoring_volume_term", flag(model.pitch_restoring_volume_term), ""},
      {"model_radii_of_gyration_about_origin",
       flag(model.radii_of_gyration_axis == engine::RadiiOfGyrationAxis::origin), ""},
      {"model_strip_ends_at_extreme_stations", flag(model.strip_ends == engine::StripEnds::extreme_stations),
       ""},
      {"model_no_diffraction_speed_terms",
       flag(model.diffraction_speed_terms == engine::DiffractionSpeedTerms::none), ""},
      {"model_surge_soding_uncoupled", flag(model.surge == engine::SurgeModel::soding_uncoupled), ""},
      {"model_relative_motion_radiated_diffracted",
       flag(model.relative_motion_wave == engine::RelativeMotionWave::incident_radiated_diffracted), ""},
  };
}

HullInfo make_hull_info(const std::string& name, const std::string& title, const std::string& input_file,
                        const std::string& input_sha256, const engine::Hull& hull,
                        const engine::Hydrostatics& hs, const engine::ModelOptions& model) {
  HullInfo h;
  h.name = name;
  h.title = title;
  h.input_file = input_file;
  h.input_sha256 = input_sha256;
  h.attributes = hull_attributes(hull, hs, model);
  for (const engine::Station& st : hull.stations()) h.station_x.push_back(st.x_from_fp - hs.origin_from_fp);
  for (double x : hull.cuts_from_fp()) h.cut_x.push_back(x - hs.origin_from_fp);
  return h;
}

std::string group_name(const std::string& hull_name) {
  std::string out;
  for (unsigned char c : hull_name) {
    out += (std::isalnum(c) || c == '_' || c == '.' || c == '+' || c == '-') ? static_cast<char>(c) : '_';
  }
  if (out.empty() || !(std::isalnum(static_cast<unsigned char>(out[0])) || out[0] == '_')) out = "_" + out;
  return out;
}

std::string hull_group_path(const std::string& hull_name) {
  return "/" + std::string(names::kHullsGroup) + "/" + group_name(hull_name);
}

std::string hull_group_path(const std::string& hull_name, const std::string& object) {
  return hull_group_path(hull_name) + "/" + object;
}

std::vector<double> status_flag_values() {
  std::vector<double> values;
  for (int v = std::numeric_limits<std::int8_t>::min(); v <= std::numeric_limits<std::int8_t>::max(); ++v) {
    if (std::string(engine::status_name(static_cast<engine::ConditionStatus>(v))) != "unknown")
      values.push_back(v);
  }
  return values;
}

std::string status_flag_meanings() {
  std::string meanings;
  for (double v : status_flag_values()) {
    meanings += (meanings.empty() ? "" : " ");
    meanings += engine::status_name(static_cast<engine::ConditionStatus>(static_cast<int>(v)));
  }
  return meanings;
}

std::string condition_label(const StoreSpec& spec, std::size_t id) {
  auto number = [](double x) {
    std::ostringstream s;
    s << x;
    return s.str();
  };
  const engine::ConditionIndex c = spec.grid().index(id);
  return "condition " + std::to_string(id) + " (hull '" + spec.hulls[c.hull].name + "', heading " +
         number(spec.headings_deg[c.heading]) + ", Fn " + number(spec.froude_numbers[c.froude]) +
         ", steepness " + number(spec.wave_steepness[c.steepness]) + ")";
}

void validate_spec(const StoreSpec& spec, const std::string& file) {
  std::vector<std::string> problems;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) problems.push_back(what);
  };
  need(!spec.hulls.empty(), "no hulls");
  need(!spec.headings_deg.empty(), "no headings");
  need(!spec.froude_numbers.empty(), "no Froude numbers");
  need(!spec.wave_steepness.empty(), "no wave steepnesses");
  need(!spec.wavelength_ratios.empty(), "no wavelength ratios");
  std::set<std::string> groups;
  for (const HullInfo& h : spec.hulls) {
    const std::string label = "hull '" + h.name + "'";
    need(!h.name.empty(), "a hull has an empty name");
    need(groups.insert(group_name(h.name)).second,
         label + ": its group name '" + group_name(h.name) + "' is not unique");
    if (spec.loads) need(!h.cut_x.empty(), label + ": loads are stored but cut_x is empty");
    if (spec.pressures) {
      need(!h.pressure_point_x.empty(), label + ": pressures are stored but there are no pressure points");
      need(h.pressure_point_y.size() == h.pressure_point_x.size() &&
               h.pressure_point_z.size() == h.pressure_point_x.size(),
           label + ": pressure_point_x/y/z differ in length");
    }
    need(h.point_x.size() == h.point_name.size() && h.point_y.size() == h.point_name.size() &&
             h.point_z.size() == h.point_name.size() && h.point_roles.size() == h.point_name.size(),
         label + ": point_name, point_x/y/z and point_roles differ in length");
    need(std::set<std::string>(h.point_name.begin(), h.point_name.end()).size() == h.point_name.size(),
         label + ": point names are not unique");
    for (const HullTable& table : h.tables) {
      need(!table.group.empty() && table.group.find('/') == std::string::npos,
           label + ": table group name '" + table.group + "' must be one non-empty name");
    }
  }
  if (problems.empty()) return;
  std::string message = "invalid store layout:";
  for (const std::string& p : problems) message += "\n  " + p;
  throw StoreError(file, "", message);
}

std::vector<std::string> scope_dims(const VariableDescriptor& v) {
  std::vector<std::string> dims;
  if (v.placement == Placement::root) dims.push_back("hull");
  if (v.scope == Scope::condition || v.scope == Scope::hull_heading_froude) {
    dims.push_back("heading");
    dims.push_back("froude_number");
  }
  if (v.scope == Scope::condition) dims.push_back("wave_steepness");
  return dims;
}

std::vector<hsize_t> slab_of(const VariableDescriptor& v, const engine::ConditionIndex& c) {
  std::vector<hsize_t> start;
  if (v.placement == Placement::root) start.push_back(c.hull);
  if (v.scope != Scope::hull) {
    start.push_back(c.heading);
    start.push_back(c.froude);
  }
  if (v.scope == Scope::condition) start.push_back(c.steepness);
  return start;
}

std::size_t scope_key(const VariableDescriptor& v, const engine::ConditionGrid& g,
                      const engine::ConditionIndex& c) {
  switch (v.scope) {
    case Scope::hull:
      return c.hull;
    case Scope::hull_heading_froude:
      return (c.hull * g.headings() + c.heading) * g.froude_numbers() + c.froude;
    case Scope::condition:
      break;
  }
  return g.id(c);
}

std::vector<std::string> full_dims(const VariableDescriptor& v) {
  std::vector<std::string> dims = scope_dims(v);
  dims.insert(dims.end(), v.trailing_dims.begin(), v.trailing_dims.end());
  return dims;
}

std::size_t dimension_length(const StoreSpec& spec, const std::string& dim, std::size_t hull_index) {
  if (dim == "hull") return spec.hulls.size();
  if (dim == "heading") return spec.headings_deg.size();
  if (dim == "froude_number") return spec.froude_numbers.size();
  if (dim == "wave_steepness") return spec.wave_steepness.size();
  if (dim == "wavelength_ratio") return spec.wavelength_ratios.size();
  if (dim == "dof" || dim == "dof_j") return engine::kDegreesOfFreedom;
  if (dim == "complex") return 2;
  if (dim == "load_component") return engine::kLoadComponents;
  if (dim == "point_component") return engine::kPointMotionComponents;
  const HullInfo& h = spec.hulls.at(hull_index);
  if (dim == "station") return h.station_x.size();
  if (dim == "cut") return h.cut_x.size();
  if (dim == "pressure_point") return h.pressure_point_x.size();
  if (dim == "point") return h.point_name.size();
  throw StoreError("", "", "unknown dimension '" + dim + "'");
}

bool stored_for_hull(const StoreSpec& spec, const VariableDescriptor& v, std::size_t hull) {
  if (v.placement == Placement::root) return true;
  return std::none_of(v.trailing_dims.begin(), v.trailing_dims.end(),
                      [&](const std::string& d) { return dimension_length(spec, d, hull) == 0; });
}

std::vector<hsize_t> chunk_shape(const std::vector<hsize_t>& dims, std::size_t fixed_leading,
                                 std::size_t element_bytes) {
  std::vector<hsize_t> chunk(dims.size(), 1);
  for (std::size_t i = fixed_leading; i < dims.size(); ++i) chunk[i] = dims[i] == 0 ? 1 : dims[i];
  // Shrink the first trailing dimension that makes the chunk too large, then the next.
  for (std::size_t i = fixed_leading; i < dims.size(); ++i) {
    std::size_t rest = element_bytes;
    for (std::size_t j = i + 1; j < dims.size(); ++j) rest *= static_cast<std::size_t>(chunk[j]);
    const std::size_t fit = kMaxChunkBytes / rest;
    if (fit >= chunk[i]) break;
    chunk[i] = fit == 0 ? 1 : fit;
    if (fit > 0) break;
  }
  return chunk;
}

}  // namespace seasweep::io
