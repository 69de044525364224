// seasweep: ship motions and sea loads by strip theory, as a batch sweep engine.
#include <iostream>

#include "apps/seasweep/commands.hpp"
#include "apps/seasweep/exit_codes.hpp"

int main(int argc, char** argv) {
  using namespace seasweep;
  CLI::App app{
      "SeaSweep: ship motions and sea loads in regular waves (Salvesen-Tuck-Faltinsen strip theory)"};
  app.set_version_flag("--version", std::string(SEASWEEP_VERSION));
  app.require_subcommand(1);
  apps::add_hydrostatics_command(app);
  apps::add_convert_command(app);
  apps::add_section_command(app);
  apps::add_run_command(app);
  apps::add_sweep_command(app);
  apps::add_sections_command(app);
  apps::add_inspect_command(app);
  apps::add_merge_command(app);
  apps::add_bench_command(app);
  apps::add_export_command(app);
  apps::add_plot_command(app);
  apps::add_operability_command(app);
  apps::add_table_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? apps::kExitOk : apps::kExitInputError;
  } catch (const std::exception& e) {
    const int code = apps::exit_code_for(e);
    std::cerr << (code == apps::kExitInternalError ? "seasweep: internal error: " : "") << e.what() << "\n";
    return code;
  } catch (...) {
    std::cerr << "seasweep: internal error: unknown exception\n";
    return apps::kExitInternalError;
  }
  return apps::kExitOk;
}
