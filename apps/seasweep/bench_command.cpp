// seasweep bench: the benchmarks of issues #4, #7 and #17 (section table, time per condition,
// sweep throughput).
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <numbers>

#include "apps/seasweep/commands.hpp"
#include "apps/seasweep/sweep_execution.hpp"
#include "engine/condition/prepared_hull.hpp"
#include "engine/condition/solve_condition.hpp"
#include "io/config/sweep_config.hpp"

namespace seasweep::apps {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double cpu_since(std::clock_t t0) { return static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC; }

// The first hull's SectionTable on one thread, CPU time (the machine is shared): per cell and for
// the whole table, with the fast solver and the reference solver (issue #17).
void section_benchmark(const io::SweepConfig& config) {
  const std::vector<engine::ShipModel> ships = io::sweep_ships(config);
  std::printf("section benchmark: %s, 1 thread, CPU time\n", ships.front().hull.name().c_str());
  for (const engine::CloseFitMethod method : {engine::CloseFitMethod::fast, engine::CloseFitMethod::reference}) {
    engine::CloseFitOptions options = config.section_options;
    options.method = method;
    const engine::SectionTableBuilder builder = engine::section_table_builder(ships.front(), options);
    const std::clock_t t0 = std::clock();
    std::vector<engine::SectionCell> cells;
    for (std::size_t s = 0; s < builder.section_count(); ++s)
      for (std::size_t f = 0; f < builder.frequency_count(); ++f) cells.push_back(builder.solve_cell(s, f));
    const engine::SectionTable table = builder.assemble(std::move(cells));
    const double cpu = cpu_since(t0);
    const double n = static_cast<double>(builder.section_count() * builder.frequency_count());
    std::printf("  %-9s: %zu sections x %zu frequencies, %zu hull + %zu lid panels (mid-ship): table %.3f s, %.3f ms per cell\n",
                method == engine::CloseFitMethod::fast ? "fast" : "reference", builder.section_count(),
                builder.frequency_count(), table.panels(table.section_count() / 2).size(),
                table.cell(table.section_count() / 2, builder.frequency_count() - 1).solution.lid.size(), cpu, 1e3 * cpu / n);
  }
}

// Time per condition (30 wavelengths) on one thread, split into interpolation of the section
// table, assembly of coefficients and forces, and the 3x3 solves (issue #4).
void condition_benchmark(const io::SweepConfig& config, int repeats) {
  const std::vector<engine::ShipModel> ships = io::sweep_ships(config);
  const Clock::time_point t0 = Clock::now();
  const engine::PreparedHull hull = engine::prepare_hull(ships.front(), config.section_options);
  const double table_seconds = since(t0);
  double interpolation = 0.0, assembly = 0.0, solve = 0.0;
  std::size_t conditions = 0;
  for (int r = 0; r < repeats; ++r) {
    for (double heading : config.matrix.headings_deg) {
      for (double fn : config.matrix.froude_numbers) {
        const engine::Condition c{heading, fn, config.matrix.wave_steepness.front()};
        Clock::time_point t = Clock::now();
        for (double ratio : config.matrix.wavelength_ratios) {
          const double k = 2.0 * std::numbers::pi / (ratio * hull.model.lpp), w0 = std::sqrt(hull.model.gravity * k);
          const double we = std::abs(w0 - k * fn * std::sqrt(hull.model.gravity * hull.model.lpp) * std::cos(heading * std::numbers::pi / 180.0));
          for (std::size_t s = 0; s < hull.table.section_count(); ++s) {
            const engine::SectionState st = hull.table.at(s, std::max(we, 1e-3));
            if (st.omega < 0.0) std::printf(" ");  // keeps the call from being optimised away
          }
        }
        interpolation += since(t);
        t = Clock::now();
        std::vector<std::string> warnings;
        std::vector<engine::WavelengthState> states =
            engine::assemble_wavelengths(hull.model, hull.table, c, config.matrix.wavelength_ratios, {}, warnings);
        const double assembled = since(t);
        t = Clock::now();
        for (engine::WavelengthState& s : states) {
          if (!s.computed) continue;
          engine::solve_vertical(s);
          engine::solve_lateral(s, 0.0);
        }
        solve += since(t);
        assembly += assembled;
        ++conditions;
      }
    }
  }
  // assemble_wavelengths interpolates the table itself; the assembly share is what remains.
  assembly -= interpolation;
  const double per = 1e3 / static_cast<double>(conditions);
  std::printf("condition benchmark: %s, %zu sections, %zu wavelengths, 1 thread\n", ships.front().hull.name().c_str(),
              hull.table.section_count(), config.matrix.wavelength_ratios.size());
  std::printf("  section table: %.2f s (serial)\n", table_seconds);
  std::printf("  per condition: %.2f ms = interpolation %.2f ms + assembly %.2f ms + solve %.3f ms (%zu conditions timed)\n",
              (interpolation + assembly + solve) * per, interpolation * per, assembly * per, solve * per, conditions);
}

double peak_rss_mib() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux reports KiB
}

class NullSink : public engine::ResultSink {
 public:
  void write(std::size_t, const engine::ConditionResult&) override {}
};

// Conditions per second through the whole engine at 1 and 2 threads, with the time split and the
// store size (issue #7).
void sweep_benchmark(const io::SweepConfig& config, const std::string& folder, int max_threads) {
  std::printf("sweep benchmark: %zu hulls x %zu headings x %zu Froude numbers x %zu steepnesses = %zu conditions, %zu wavelengths\n",
              config.hulls.size(), config.matrix.headings_deg.size(), config.matrix.froude_numbers.size(),
              config.matrix.wave_steepness.size(),
              config.hulls.size() * config.matrix.headings_deg.size() * config.matrix.froude_numbers.size() *
                  config.matrix.wave_steepness.size(),
              config.matrix.wavelength_ratios.size());
  double one_thread = 0.0;
  for (int threads = 1; threads <= max_threads; threads *= 2) {
    const std::string store = (std::filesystem::path(folder) / ("bench-" + std::to_string(threads) + ".h5")).string();
    io::SweepRequest request;
    request.store = store;
    request.overwrite = true;
    request.threads = threads;
    const io::SweepOutcome out = io::run_sweep_to_store(config, request);
    const engine::SweepSummary& s = out.summary;
    const double rate = s.written / s.wall_seconds;
    if (threads == 1) one_thread = rate;
    std::printf("  %d thread%s: %.2f conditions/s (%.2f s wall; section tables %.2f s, conditions %.2f s worker time, writer %.3f s)%s\n",
                threads, threads == 1 ? " " : "s", rate, s.wall_seconds, s.section_seconds, s.solve_seconds, s.write_seconds,
                threads > 1 ? (", speed-up " + std::to_string(rate / one_thread).substr(0, 4)).c_str() : "");
    std::printf("    store %s: %.2f MiB\n", store.c_str(), std::filesystem::file_size(store) / 1048576.0);
    std::filesystem::remove(store);
  }
  std::printf("  peak RSS: %.1f MiB\n", peak_rss_mib());
}

}  // namespace

void add_bench_command(CLI::App& app) {
  struct Options {
    std::string config;
    std::string kind = "all";
    std::string folder = std::filesystem::temp_directory_path().string();
    int threads = 2;
    int repeats = 3;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("bench", "Benchmarks: section table, time per condition and sweep throughput (not a test)");
  cmd->add_option("config", o->config, "Sweep config to benchmark")->required();
  cmd->add_option("--kind", o->kind, "What to time")->check(CLI::IsMember({"all", "section", "condition", "sweep"}))->capture_default_str();
  cmd->add_option("--threads", o->threads, "Largest thread count for the sweep benchmark (1, 2, 4, ...)")->capture_default_str();
  cmd->add_option("--repeats", o->repeats, "Repetitions of the condition benchmark")->capture_default_str();
  cmd->add_option("--dir", o->folder, "Where the benchmark stores go (removed afterwards)")->capture_default_str();
  cmd->footer("Example:\n  seasweep bench configs/sweeps/90-benchmark.toml --threads 2");
  cmd->callback([o] {
    const io::SweepConfig config = io::read_sweep_config(o->config);
    if (o->kind == "all" || o->kind == "section") section_benchmark(config);
    if (o->kind == "all" || o->kind == "condition") condition_benchmark(config, o->repeats);
    if (o->kind == "all" || o->kind == "sweep") sweep_benchmark(config, o->folder, o->threads);
  });
}

}  // namespace seasweep::apps
