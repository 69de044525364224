#pragma once
// The [model] table of a hull TOML or a sweep config: the model switches of engine::ModelOptions
// (docs/theory/model-switches.md). Each key given overrides one switch; a sweep config's keys are
// applied over the hull file's, key by key.
#include <optional>
#include <string>

#include "engine/model_options.hpp"
#include "io/config/toml_fields.hpp"

namespace seasweep::io {

struct ModelOverrides {
  std::optional<bool> surge_pressure_pitch_moment;
  std::optional<bool> pitch_restoring_volume_term;
  std::optional<engine::RadiiOfGyrationAxis> radii_of_gyration_axis;
  std::optional<engine::StripEnds> strip_ends;
  std::optional<engine::DiffractionSpeedTerms> diffraction_speed_terms;
  std::optional<engine::SurgeModel> surge;
  std::optional<engine::RelativeMotionWave> relative_motion_wave;
  // Sets the switches that are given and leaves the others.
  void apply_to(engine::ModelOptions& options) const;
  friend bool operator==(const ModelOverrides&, const ModelOverrides&) = default;
};

// Reads `root`'s [model] table if there is one; every bad key or value is added to the problems
// with its file, line, key, the value found and what was expected.
ModelOverrides read_model_table(TomlTable& root);

// The TOML spelling of the radii axis: "cg" or "origin".
const char* radii_axis_name(engine::RadiiOfGyrationAxis axis);
const char* strip_ends_name(engine::StripEnds ends);
const char* diffraction_speed_terms_name(engine::DiffractionSpeedTerms terms);
const char* surge_model_name(engine::SurgeModel model);
const char* relative_motion_wave_name(engine::RelativeMotionWave wave);

// The [model] table that reads back to `options` (every key written).
std::string write_model_table(const engine::ModelOptions& options);

}  // namespace seasweep::io
