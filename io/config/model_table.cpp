#include "io/config/model_table.hpp"

namespace seasweep::io {

void ModelOverrides::apply_to(engine::ModelOptions& o) const {
  if (surge_pressure_pitch_moment) o.surge_pressure_pitch_moment = *surge_pressure_pitch_moment;
  if (pitch_restoring_volume_term) o.pitch_restoring_volume_term = *pitch_restoring_volume_term;
  if (radii_of_gyration_axis) o.radii_of_gyration_axis = *radii_of_gyration_axis;
  if (strip_ends) o.strip_ends = *strip_ends;
  if (diffraction_speed_terms) o.diffraction_speed_terms = *diffraction_speed_terms;
  if (surge) o.surge = *surge;
  if (relative_motion_wave) o.relative_motion_wave = *relative_motion_wave;
}

const char* relative_motion_wave_name(engine::RelativeMotionWave wave) {
  return wave == engine::RelativeMotionWave::incident_radiated_diffracted ? "incident_radiated_diffracted"
                                                                          : "incident";
}

const char* surge_model_name(engine::SurgeModel model) {
  return model == engine::SurgeModel::soding_uncoupled ? "soding_uncoupled" : "strip_pressure";
}

const char* strip_ends_name(engine::StripEnds ends) {
  return ends == engine::StripEnds::extreme_stations ? "extreme_stations" : "midpoints";
}

const char* diffraction_speed_terms_name(engine::DiffractionSpeedTerms terms) {
  return terms == engine::DiffractionSpeedTerms::none ? "none" : "stf";
}

const char* radii_axis_name(engine::RadiiOfGyrationAxis axis) {
  return axis == engine::RadiiOfGyrationAxis::origin ? "origin" : "cg";
}

ModelOverrides read_model_table(TomlTable& root) {
  ModelOverrides m;
  auto t = root.table("model", false);
  if (!t) return m;
  m.surge_pressure_pitch_moment = t->boolean("surge_pressure_pitch_moment", false);
  m.pitch_restoring_volume_term = t->boolean("pitch_restoring_volume_term", false);
  if (auto axis = t->string("radii_of_gyration_axis", false)) {
    if (*axis == "cg")
      m.radii_of_gyration_axis = engine::RadiiOfGyrationAxis::centre_of_gravity;
    else if (*axis == "origin")
      m.radii_of_gyration_axis = engine::RadiiOfGyrationAxis::origin;
    else
      t->problem("radii_of_gyration_axis", "found '" + *axis + "'; expected \"cg\" or \"origin\"");
  }
  if (auto ends = t->string("strip_ends", false)) {
    if (*ends == "midpoints")
      m.strip_ends = engine::StripEnds::midpoints;
    else if (*ends == "extreme_stations")
      m.strip_ends = engine::StripEnds::extreme_stations;
    else
      t->problem("strip_ends", "found '" + *ends + "'; expected \"midpoints\" or \"extreme_stations\"");
  }
  if (auto terms = t->string("diffraction_speed_terms", false)) {
    if (*terms == "stf")
      m.diffraction_speed_terms = engine::DiffractionSpeedTerms::stf;
    else if (*terms == "none")
      m.diffraction_speed_terms = engine::DiffractionSpeedTerms::none;
    else
      t->problem("diffraction_speed_terms", "found '" + *terms + "'; expected \"stf\" or \"none\"");
  }
  if (auto surge = t->string("surge", false)) {
    if (*surge == "strip_pressure")
      m.surge = engine::SurgeModel::strip_pressure;
    else if (*surge == "soding_uncoupled")
      m.surge = engine::SurgeModel::soding_uncoupled;
    else
      t->problem("surge", "found '" + *surge + "'; expected \"strip_pressure\" or \"soding_uncoupled\"");
  }
  if (auto wave = t->string("relative_motion_wave", false)) {
    if (*wave == "incident")
      m.relative_motion_wave = engine::RelativeMotionWave::incident;
    else if (*wave == "incident_radiated_diffracted")
      m.relative_motion_wave = engine::RelativeMotionWave::incident_radiated_diffracted;
    else
      t->problem("relative_motion_wave",
                 "found '" + *wave + "'; expected \"incident\" or \"incident_radiated_diffracted\"");
  }
  t->reject_unknown_keys();
  return m;
}

std::string write_model_table(const engine::ModelOptions& o) {
  std::string s = "\n[model]\n";
  s += std::string("surge_pressure_pitch_moment = ") + (o.surge_pressure_pitch_moment ? "true" : "false") +
       "\n";
  s += std::string("pitch_restoring_volume_term = ") + (o.pitch_restoring_volume_term ? "true" : "false") +
       "\n";
  s += std::string("radii_of_gyration_axis = \"") + radii_axis_name(o.radii_of_gyration_axis) + "\"\n";
  s += std::string("strip_ends = \"") + strip_ends_name(o.strip_ends) + "\"\n";
  s += std::string("diffraction_speed_terms = \"") + diffraction_speed_terms_name(o.diffraction_speed_terms) +
       "\"\n";
  s += std::string("surge = \"") + surge_model_name(o.surge) + "\"\n";
  s += std::string("relative_motion_wave = \"") + relative_motion_wave_name(o.relative_motion_wave) + "\"\n";
  return s;
}

}  // namespace seasweep::io
