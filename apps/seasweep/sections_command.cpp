// seasweep sections CONFIG --cache DIR [--threads N]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "apps/seasweep/commands.hpp"
#include "engine/errors.hpp"
#include "engine/sweep/section_cells.hpp"
#include "io/config/sweep_config.hpp"
#include "io/errors.hpp"
#include "io/sweep/section_cache.hpp"

namespace seasweep::apps {

void add_sections_command(CLI::App& app) {
  struct Options {
    std::string config;
    std::string cache;
    int threads = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("sections",
                                     "Solve each hull's section table of a sweep config once, into a cache "
                                     "the shards read (--sections-cache)");
  cmd->add_option("config", o->config, "Sweep config (TOML)")->required();
  cmd->add_option("--cache", o->cache, "Cache folder: one <hull>.sections file per hull (created if missing)")
      ->required();
  cmd->add_option("--threads", o->threads, "Worker threads (default: every core)")
      ->check(CLI::NonNegativeNumber);
  cmd->footer(
      "A table is keyed by the hull file's content, the [numerics] and the program version; one already in "
      "the cache\n"
      "under the same key is kept, any other is rebuilt. `seasweep sweep --sections-cache DIR` refuses a "
      "table of\n"
      "another key. Example (scripts/slurm/submit does this as its first job):\n"
      "  seasweep sections big.toml --cache tables\n"
      "  seasweep sweep big.toml --shard 1/3 --sections-cache tables --out big.shard-1-of-3.h5");
  cmd->callback([o] {
    const io::SweepConfig config = io::read_sweep_config(o->config);
    const std::vector<engine::ShipModel> ships = io::sweep_ships(config);
    std::error_code ec;
    std::filesystem::create_directories(o->cache, ec);
    if (ec) throw io::OutputError(o->cache + ": cannot create the cache folder: " + ec.message());
    for (std::size_t h = 0; h < ships.size(); ++h) {
      const io::SweepHull& hull = config.hulls[h];
      const std::string path = io::section_cache_path(o->cache, hull.name);
      const std::string key = io::section_cache_key(ships[h], hull.file_sha256, config.section_options);
      try {
        const engine::SectionTableBuilder builder =
            engine::section_table_builder(ships[h], config.section_options);
        const std::size_t count = builder.section_count() * builder.frequency_count();
        try {
          (void)io::read_section_cache(path, hull.name, key, count);
          std::printf("%s: %s is up to date\n", hull.name.c_str(), path.c_str());
          continue;
        } catch (const io::ConfigError&) {  // missing, stale or damaged: rebuilt below
        }
        const auto t0 = std::chrono::steady_clock::now();
        const std::vector<engine::SectionCell> cells =
            engine::solve_section_cells(ships[h], config.section_options, o->threads);
        io::write_section_cache(path, hull.name, key, cells);
        std::printf("%s: %zu cells (%zu sections x %zu frequencies) in %.1f s -> %s\n", hull.name.c_str(),
                    cells.size(), builder.section_count(), builder.frequency_count(),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                    path.c_str());
      } catch (const engine::ModelError& e) {
        // As in a sweep without the cache, where its conditions fail with this message.
        std::printf("%s: no section table (%s): a sweep records its conditions as invalid input\n",
                    hull.name.c_str(), e.what());
      }
    }
  });
}

}  // namespace seasweep::apps
