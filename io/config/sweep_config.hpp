#pragma once
// The sweep config (configs/sweeps/*.toml; every field in docs/sweep-config.md): hull files,
// the condition matrix, outputs, numerical options and the store path.
#include <optional>
#include <string>
#include <vector>

#include "engine/condition/solve_condition.hpp"
#include "engine/section/close_fit.hpp"
#include "engine/ship_model.hpp"
#include "io/config/model_table.hpp"
#include "io/config/sweep_units.hpp"
#include "io/hull_file.hpp"

namespace seasweep::io {

struct SweepOutputs {
  bool motions = true;
  bool loads = false;
  bool pressures = false;
  bool coefficients = false;
};

struct SweepHull {
  std::string name;  // unique within the sweep: the store's hull coordinate
  std::string file;  // resolved path of the deck or TOML file
  std::string file_sha256;
  LoadedShip ship;
};

struct SweepConfig {
  std::string path;
  std::string text;
  std::string sha256;  // of `text`: a resume must see the same config
  std::string name;
  std::vector<SweepHull> hulls;
  engine::ConditionMatrix matrix;  // overrides the hull files' own conditions
  UserAxes user_axes;              // speeds and wavelengths as given, when not Fn and lambda/L
  SweepOutputs outputs;
  engine::CloseFitOptions section_options;
  engine::SolveOptions solve_options;
  std::optional<int> frequency_count;                       // overrides each hull's Data Card Set 21 count
  std::optional<engine::IrregularFrequencyMode> irregular;  // overrides each hull's
  ModelOverrides model;  // [model]: overrides each hull's model switches, key by key
  std::vector<engine::ShipPointRequest>
      points;         // [[points]]: added to each hull's, replacing those of the same name
  std::string store;  // resolved relative to the config's folder
};

// Reads, resolves (globs, paths relative to the config) and loads every hull, and checks the
// whole config before any work starts. Every problem found is listed in one ConfigError.
SweepConfig read_sweep_config(const std::string& path);

// The config of `seasweep run FILE`: the file's own conditions (Data Card Sets 16-20) for each of
// its ships, which must then agree on the axes.
SweepConfig single_file_config(const std::string& hull_file, std::optional<double> water_density);

// The ship models with the sweep's overrides applied (frequency count, irregular treatment, the
// [model] switches, the [[points]] merged by name: io/config/points_table.hpp).
std::vector<engine::ShipModel> sweep_ships(const SweepConfig& config);

}  // namespace seasweep::io
