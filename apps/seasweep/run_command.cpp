// seasweep run FILE: the file's own conditions (Data Card Sets 16-20), serially.
#include <fstream>
#include <iostream>
#include <memory>

#include "apps/seasweep/commands.hpp"
#include "engine/condition/prepared_hull.hpp"
#include "io/errors.hpp"
#include "io/hull_file.hpp"
#include "io/report/motion_table.hpp"

namespace seasweep::apps {
namespace {

struct RunOptions {
  std::string file;
  std::string csv;
  bool quiet = false;
  std::optional<double> water_density;
};

void require_conditions(const std::string& file, const engine::ShipModel& m) {
  const engine::ConditionMatrix& c = m.conditions;
  std::string missing;
  if (c.headings_deg.empty()) missing += " headings_deg";
  if (c.froude_numbers.empty()) missing += " froude_numbers";
  if (c.wave_steepness.empty()) missing += " wave_steepness";
  if (c.wavelength_ratios.empty()) missing += " wavelength_ratios";
  if (!missing.empty()) {
    throw io::ConfigError(file + ": " + m.hull.name() + ": no conditions to run; [conditions] lacks" + missing +
                          " (Data Card Sets 16-20 in a deck)");
  }
}

int run(const RunOptions& o) {
  const auto ships = io::load_hull_file(o.file, o.water_density);
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    if (!csv) throw io::ConfigError(o.csv + ": cannot open the CSV file for writing");
  }
  bool header = true, any_failed = false;
  for (const io::LoadedShip& ship : ships) {
    const engine::ShipModel& m = ship.model;
    require_conditions(o.file, m);
    const engine::PreparedHull prepared = engine::prepare_hull(m, m.conditions);
    for (double heading : m.conditions.headings_deg) {
      for (double fn : m.conditions.froude_numbers) {
        for (double steepness : m.conditions.wave_steepness) {
          const engine::ConditionResult r =
              engine::solve_condition(prepared, {heading, fn, steepness}, m.conditions.wavelength_ratios);
          if (static_cast<int>(r.status) < 0) any_failed = true;
          if (!o.quiet) io::print_motion_table(std::cout, m.hull.name(), r, m.conditions.wavelength_ratios);
          if (csv.is_open()) io::write_motion_csv(csv, m.hull.name(), r, m.conditions.wavelength_ratios, header);
          header = false;
        }
      }
    }
  }
  if (csv.is_open()) {
    csv.flush();
    if (!csv) throw io::ConfigError(o.csv + ": write error");
  }
  return any_failed ? kExitConditionsFailed : kExitOk;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Solve the conditions a deck or TOML hull file asks for (Data Card Sets 16-20)");
  cmd->add_option("file", opts->file, "SMP card deck or TOML hull file")->required();
  cmd->add_option("--csv", opts->csv, "Also write the motions as tidy CSV (one row per value)");
  cmd->add_flag("-q,--quiet", opts->quiet, "Do not print the motion tables");
  cmd->add_option("--water-density", opts->water_density, "Water density in kg/m^3 (default: the file's, or 1025)");
  cmd->footer("Example:\n  seasweep run configs/hulls/wigley-1.toml --csv wigley-1.csv");
  cmd->callback([opts] {
    const int code = run(*opts);
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace seasweep::apps
