#pragma once
// One function per subcommand; each adds itself to the application and sets its callback.
#include <CLI/CLI.hpp>

#include "apps/seasweep/exit_codes.hpp"

namespace seasweep::apps {

void add_hydrostatics_command(CLI::App& app);
void add_convert_command(CLI::App& app);
void add_section_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_inspect_command(CLI::App& app);
void add_merge_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_operability_command(CLI::App& app);
void add_table_command(CLI::App& app);
void add_sections_command(CLI::App& app);

struct SweepCliOptions;
// The options `sweep` and `run` share: threads, resume, force, overwrite, shard, verbosity.
void add_sweep_options(CLI::App* cmd, SweepCliOptions& options);

}  // namespace seasweep::apps
