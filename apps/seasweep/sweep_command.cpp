// seasweep sweep CONFIG [--out FILE] [--threads N] [--resume] [--force] [--shard K/N] [--dry-run]
#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/seasweep/commands.hpp"
#include "apps/seasweep/sweep_execution.hpp"
#include "io/config/toml_fields.hpp"
#include "io/errors.hpp"
#include "io/hull_extent.hpp"
#include "io/sweep/sweep_estimate.hpp"

namespace seasweep::apps {
namespace {

std::string axis_text(const std::vector<double>& v) {
  constexpr std::size_t kShown = 8;  // longer axes show their first and last values
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v.size() > kShown && i == kShown / 2) {
      s += ", ...";
      i = v.size() - kShown / 2;
    }
    s += (s.empty() ? "" : ", ") + io::toml_number(v[i]);
  }
  return s;
}

// The plan and its cost, without computing or writing anything; exit 2 when a limit is exceeded.
int dry_run(const io::SweepConfig& c, const SweepCliOptions& o) {
  const io::SweepEstimate e = io::estimate_sweep(c, o.threads);
  const engine::ConditionMatrix& m = c.matrix;
  std::printf("sweep '%s' (%s): dry run, nothing is computed or written\n", c.name.c_str(), c.path.c_str());
  std::printf("  hulls (%zu):", c.hulls.size());
  for (const io::SweepHull& h : c.hulls) std::printf(" %s (%s)", h.name.c_str(), h.file.c_str());
  std::printf("\n  headings_deg (%zu): %s\n", m.headings_deg.size(), axis_text(m.headings_deg).c_str());
  std::printf("  froude_numbers (%zu): %s\n", m.froude_numbers.size(), axis_text(m.froude_numbers).c_str());
  std::printf("  wave_steepness (%zu): %s\n", m.wave_steepness.size(), axis_text(m.wave_steepness).c_str());
  std::printf("  wavelength_ratios (%zu): %s\n", m.wavelength_ratios.size(),
              axis_text(m.wavelength_ratios).c_str());
  std::printf("  outputs: motions%s%s%s\n", c.outputs.loads ? ", loads" : "",
              c.outputs.pressures ? ", pressures" : "", c.outputs.coefficients ? ", coefficients" : "");
  std::printf(
      "  conditions: %zu = %zu hulls x %zu headings x %zu Froude numbers x %zu steepnesses, %zu wavelengths "
      "each\n",
      e.conditions, e.hulls, m.headings_deg.size(), m.froude_numbers.size(), m.wave_steepness.size(),
      e.wavelengths);
  if (!o.shard.empty()) {
    const io::Shard shard = io::parse_shard(o.shard);
    const std::size_t mine = e.conditions / shard.count + (shard.index < e.conditions % shard.count ? 1 : 0);
    std::printf("  shard %zu/%zu: %zu of them\n", shard.index + 1, shard.count, mine);
  }
  std::printf("  section tables: %zu cells (sections x grid frequencies, over the hulls)\n", e.section_cells);
  std::printf("  store: %s, at most %s (uncompressed, every condition computed)\n",
              (o.out.empty() ? c.store : o.out).c_str(), io::byte_text(e.store_bytes).c_str());
  std::printf("  peak memory: about %s on %d thread%s\n", io::byte_text(e.memory_bytes).c_str(), e.threads,
              e.threads == 1 ? "" : "s");
  std::printf(
      "  time: about %.3g s on %d thread%s (%.3g CPU-s at %.1f ms per section-table cell and %.1f us per "
      "section and\n"
      "        wavelength of a condition, the `seasweep bench` figures of docs/validation.md on a 2-core "
      "machine)\n",
      e.cpu_seconds / e.threads, e.threads, e.threads == 1 ? "" : "s", e.cpu_seconds,
      io::kBenchSecondsPerSectionCell * 1e3, io::kBenchSecondsPerSectionWavelength * 1e6);
  const std::vector<std::string> problems = io::limit_problems(e);
  for (const std::string& p : problems)
    std::fprintf(stderr, "%s: exceeds a size limit: %s\n", c.path.c_str(), p.c_str());
  return problems.empty() ? kExitOk : kExitInputError;
}

}  // namespace

void add_sweep_options(CLI::App* cmd, SweepCliOptions& o) {
  cmd->add_option("--threads", o.threads, "Worker threads (default: every core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--resume", o.resume,
                "Continue an interrupted store: compute only the conditions whose done flag is 0");
  cmd->add_flag("--force", o.force,
                "With --resume: accept a changed config or hull file (the store keeps its axes)");
  cmd->add_flag("--overwrite", o.overwrite, "Replace an existing store instead of refusing to");
  cmd->add_option("--shard", o.shard,
                  "Compute shard K of N (1-based), condition ids with id % N == K-1; default from "
                  "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT when set");
  cmd->add_option(
      "--sections-cache", o.sections_cache,
      "Read each hull's section table from DIR (written by `seasweep sections CONFIG --cache DIR`) "
      "instead of solving it: shards then share one table per hull");
  cmd->add_flag_callback(
      "-q,--quiet", [&o] { o.verbosity = Verbosity::quiet; }, "No progress or summary");
  cmd->add_flag_callback(
      "-v,--verbose", [&o] { o.verbosity = Verbosity::verbose; }, "Timing details in the summary");
}

void add_sweep_command(CLI::App& app) {
  auto config_path = std::make_shared<std::string>();
  auto opts = std::make_shared<SweepCliOptions>();
  auto dry = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a sweep config: hulls x headings x Froude numbers x wave steepnesses into one store");
  cmd->add_option("config", *config_path, "Sweep config (TOML, configs/sweeps/*.toml)")->required();
  cmd->add_option("-o,--out", opts->out, "Store file (default: the config's [sweep] store)");
  add_sweep_options(cmd, *opts);
  cmd->add_flag(
      "--dry-run", *dry,
      "Print the matrix, the number of conditions, the estimated store size, memory and time; compute and "
      "write nothing");
  cmd->footer(
      "Examples:\n"
      "  seasweep sweep configs/sweeps/01-quickstart.toml --threads 2\n"
      "  seasweep sweep configs/sweeps/01-quickstart.toml --resume        # after Ctrl-C or a crash\n"
      "  seasweep sweep big.toml --shard 2/3 --out big.shard-2.h5           # one of three shards\n"
      "  seasweep sections big.toml --cache tables                          # each hull's section table, "
      "once\n"
      "  seasweep sweep big.toml --shard 2/3 --sections-cache tables --out big.shared-2.h5   # a shard "
      "reading them\n"
      "  seasweep sweep big.toml --dry-run                                  # its size and time, computing "
      "nothing");
  cmd->callback([config_path, opts, dry] {
    const io::SweepConfig config = io::read_sweep_config(*config_path);
    for (const io::SweepHull& h : config.hulls)
      for (const std::string& w : io::hull_extent_warnings(h.ship.model.hull))
        std::cerr << h.file << ": warning: " << h.name << ": " << w << "\n";
    if (*dry) {
      const int code = dry_run(config, *opts);
      if (code != kExitOk) throw CLI::RuntimeError(code);
      return;
    }
    opts->rerun = "seasweep sweep " + *config_path + (opts->out.empty() ? "" : " --out " + opts->out) +
                  (opts->shard.empty() ? "" : " --shard " + opts->shard) +
                  (opts->sections_cache.empty() ? "" : " --sections-cache " + opts->sections_cache);
    const int code = execute_sweep(config, *opts, true, nullptr);
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace seasweep::apps
