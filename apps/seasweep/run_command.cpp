// seasweep run FILE: the file's own conditions (Data Card Sets 16-20), on the sweep engine.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include "apps/seasweep/commands.hpp"
#include "apps/seasweep/sweep_execution.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/hash/sha256.hpp"
#include "io/report/motion_table.hpp"
#include "io/report/smp_report.hpp"

namespace seasweep::apps {
namespace {

struct RunOptions {
  std::string file;
  std::string csv;
  std::string report;  // "-": standard output
  bool quiet_tables = false;
  bool coefficients = false;
  std::optional<double> water_density;
  SweepCliOptions sweep;
};

// Keeps every result so that the tables come out in condition order, whatever the thread count.
class Collector : public engine::ResultSink {
 public:
  void write(std::size_t hull, const engine::ConditionResult& r) override {
    results[r.condition_id] = r;
    hulls[r.condition_id] = hull;
  }
  std::map<std::size_t, engine::ConditionResult> results;
  std::map<std::size_t, std::size_t> hulls;
};

int run(RunOptions& o) {
  io::SweepConfig config = io::single_file_config(o.file, o.water_density);
  if (o.coefficients) {
    // Part of the stored config, so that a --resume without the flag (or with it, on a store
    // without coefficients) is refused like any other change of outputs.
    config.outputs.coefficients = true;
    config.text += "\n# seasweep run --coefficients\n";
    config.sha256 = io::sha256_hex(config.text);
  }
  const bool report_to_stdout = o.report == "-";
  if (!o.report.empty() && !report_to_stdout) {
    const std::filesystem::path folder = std::filesystem::path(o.report).parent_path();
    if (!folder.empty() && !std::filesystem::is_directory(folder)) {
      throw io::ConfigError(o.report + ": cannot write the report: no folder " + folder.string());
    }
  }
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    if (!csv) throw io::ConfigError(o.csv + ": cannot open the CSV file for writing");
  }
  o.sweep.rerun = "seasweep run " + o.file + (o.sweep.out.empty() ? "" : " --out " + o.sweep.out);
  Collector collected;
  const int code = execute_sweep(config, o.sweep, !o.sweep.out.empty(), &collected);
  bool header = true;
  for (const auto& [id, result] : collected.results) {
    const std::string& hull = config.hulls[collected.hulls[id]].name;
    if (!o.quiet_tables && !report_to_stdout)
      io::print_motion_table(std::cout, hull, result, config.matrix.wavelength_ratios);
    if (csv.is_open()) io::write_motion_csv(csv, hull, result, config.matrix.wavelength_ratios, header);
    header = false;
  }
  if (csv.is_open()) {
    csv.flush();
    if (!csv) throw io::ConfigError(o.csv + ": write error");
  }
  if (!o.report.empty()) {
    // Only a finished run gets a report: after an interrupt the conditions in it would be a partial set.
    if (code == kExitInterrupted) {
      std::cerr << "the report was not written: the run was interrupted\n";
    } else if (report_to_stdout) {
      std::cout << io::smp_report(config, collected.results) << std::flush;
    } else {
      io::write_file_atomically(o.report, io::smp_report(config, collected.results));
    }
  }
  return code;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Solve the conditions a deck or TOML hull file asks for (Data Card Sets 16-20)");
  cmd->add_option("file", opts->file, "SMP card deck or TOML hull file")->required();
  cmd->add_option("--csv", opts->csv, "Also write the motions as tidy CSV (one row per value)");
  cmd->add_option(
      "--report", opts->report,
      "Also write the classic SMP report (input echo, hydrostatics, motions, loads, pressures; in the deck's "
      "units) to this file once every condition is done; '-' prints it instead of the motion tables");
  cmd->add_option("-o,--out", opts->sweep.out, "Also write the results into this store (HDF5)");
  cmd->add_flag("--no-tables", opts->quiet_tables, "Do not print the motion tables");
  cmd->add_flag("--coefficients", opts->coefficients,
                "Also store the 6x6 added mass, damping, restoring and mass matrices and the exciting forces "
                "(with --out; "
                "`seasweep export --format wamit` needs them)");
  cmd->add_option("--water-density", opts->water_density,
                  "Water density in kg/m^3 (default: the file's, or 1025)");
  add_sweep_options(cmd, opts->sweep);
  cmd->footer(
      "Examples:\n"
      "  seasweep run configs/hulls/wigley-1.toml --csv wigley-1.csv\n"
      "  seasweep run configs/decks/wigley-1.dck --out wigley-1.h5 --threads 2\n"
      "  seasweep run configs/decks/box-barge.dck --report box-barge.txt\n"
      "  seasweep run configs/decks/box-barge.dck --report - | less");
  cmd->callback([opts] {
    const int code = run(*opts);
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace seasweep::apps
