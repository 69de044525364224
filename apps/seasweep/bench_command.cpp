// seasweep bench: the benchmarks of issues #4, #7 and #17 (section table, time per condition,
// sweep throughput, the whole job of a deck). Every figure is the median of --repeats runs.
#include <sys/resource.h>

#include <algorithm>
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

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The figures `seasweep bench` ends with (issue #17 item 4).
struct Figures {
  double cell_ms = 0.0, table_s = 0.0, condition_ms = 0.0, job_wall_s = 0.0, job_cpu_s = 0.0, speedup = 0.0;
  std::size_t cells = 0, job_conditions = 0, job_wavelengths = 0;
};

// The first hull's SectionTable on one thread, CPU time (the machine is shared): per cell and for
// the whole table, with the fast solver (median of `repeats`) and once with the reference solver (issue #17).
void section_benchmark(const io::SweepConfig& config, int repeats, Figures& figures) {
  const std::vector<engine::ShipModel> ships = io::sweep_ships(config);
  std::printf("section benchmark: %s, 1 thread, CPU time\n", ships.front().hull.name().c_str());
  for (const engine::CloseFitMethod method :
       {engine::CloseFitMethod::fast, engine::CloseFitMethod::reference}) {
    const bool fast = method == engine::CloseFitMethod::fast;
    engine::CloseFitOptions options = config.section_options;
    options.method = method;
    std::vector<double> times;
    std::size_t sections = 0, frequencies = 0, hull_panels = 0, lid_panels = 0;
    for (int r = 0; r < (fast ? repeats : 1); ++r) {
      const engine::SectionTableBuilder builder = engine::section_table_builder(ships.front(), options);
      const std::clock_t t0 = std::clock();
      std::vector<engine::SectionCell> cells;
      for (std::size_t s = 0; s < builder.section_count(); ++s)
        for (std::size_t f = 0; f < builder.frequency_count(); ++f) cells.push_back(builder.solve_cell(s, f));
      const engine::SectionTable table = builder.assemble(std::move(cells));
      times.push_back(cpu_since(t0));
      sections = builder.section_count();
      frequencies = builder.frequency_count();
      hull_panels = table.panels(table.section_count() / 2).size();
      lid_panels = table.cell(table.section_count() / 2, frequencies - 1).solution.lid.size();
    }
    const double cpu = median(times), n = static_cast<double>(sections * frequencies);
    std::printf(
        "  %-9s: %zu sections x %zu frequencies, %zu hull + %zu lid panels (mid-ship): table %.3f s, %.3f ms "
        "per cell%s\n",
        fast ? "fast" : "reference", sections, frequencies, hull_panels, lid_panels, cpu, 1e3 * cpu / n,
        fast ? " (median)" : "");
    if (fast) {
      figures.cell_ms = 1e3 * cpu / n;
      figures.table_s = cpu;
      figures.cells = sections * frequencies;
    }
  }
}

// CPU time per condition (30 wavelengths) on one thread, split into interpolation of the section
// table, assembly of coefficients and forces, and the 3x3 solves (issue #4); then the whole
// solve_condition with the config's outputs (loads at every cut, pressures), CPU time, the median
// over `repeats` passes through the config's headings and Froude numbers (issue #17).
void condition_benchmark(const io::SweepConfig& config, int repeats, Figures& figures) {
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
        std::clock_t t = std::clock();
        for (double ratio : config.matrix.wavelength_ratios) {
          const double k = 2.0 * std::numbers::pi / (ratio * hull.model.lpp),
                       w0 = std::sqrt(hull.model.gravity * k);
          const double we = std::abs(w0 - k * fn * std::sqrt(hull.model.gravity * hull.model.lpp) *
                                              std::cos(heading * std::numbers::pi / 180.0));
          for (std::size_t s = 0; s < hull.table.section_count(); ++s) {
            const engine::SectionState st = hull.table.at(s, std::max(we, 1e-3));
            if (st.omega < 0.0) std::printf(" ");  // keeps the call from being optimised away
          }
        }
        interpolation += cpu_since(t);
        t = std::clock();
        std::vector<std::string> warnings;
        std::vector<engine::WavelengthState> states = engine::assemble_wavelengths(
            hull.model, hull.table, c, config.matrix.wavelength_ratios, {}, warnings);
        const double assembled = cpu_since(t);
        t = std::clock();
        for (engine::WavelengthState& s : states) {
          if (!s.computed) continue;
          engine::solve_vertical(s);
          engine::solve_lateral(s, 0.0);
        }
        solve += cpu_since(t);
        assembly += assembled;
        ++conditions;
      }
    }
  }
  // assemble_wavelengths interpolates the table itself; the assembly share is what remains.
  assembly -= interpolation;
  const double per = 1e3 / static_cast<double>(conditions);
  engine::SolveOptions options = config.solve_options;
  options.loads = config.outputs.loads;
  options.pressures = config.outputs.pressures;
  options.coefficients = config.outputs.coefficients;
  std::vector<double> passes;
  std::size_t cuts = 0;
  for (int r = 0; r < repeats; ++r) {
    const std::clock_t c0 = std::clock();
    std::size_t n = 0;
    for (double heading : config.matrix.headings_deg) {
      for (double fn : config.matrix.froude_numbers) {
        const engine::ConditionResult result =
            engine::solve_condition(hull, {heading, fn, config.matrix.wave_steepness.front()},
                                    config.matrix.wavelength_ratios, options);
        cuts = result.n_cuts;
        ++n;
      }
    }
    passes.push_back(1e3 * cpu_since(c0) / static_cast<double>(n));
  }
  figures.condition_ms = median(passes);
  std::printf("condition benchmark: %s, %zu sections, %zu wavelengths, 1 thread\n",
              ships.front().hull.name().c_str(), hull.table.section_count(),
              config.matrix.wavelength_ratios.size());
  std::printf("  section table: %.2f s (serial)\n", table_seconds);
  std::printf(
      "  per condition: %.2f ms = interpolation %.2f ms + assembly %.2f ms + solve %.3f ms (%zu conditions "
      "timed)\n",
      (interpolation + assembly + solve) * per, interpolation * per, assembly * per, solve * per, conditions);
  std::printf("  solve_condition with %s: %.2f ms CPU per condition (median of %d passes)\n",
              options.loads ? ("loads at " + std::to_string(cuts) + " cuts" +
                               (options.pressures ? " and pressures" : ""))
                                  .c_str()
                            : "motions only",
              figures.condition_ms, repeats);
}

double process_cpu_seconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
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

// Conditions per second through the whole engine at 1 and 2 threads (median of `repeats`), with the
// time split and the store size (issue #7).
void sweep_benchmark(const io::SweepConfig& config, const std::string& folder, int max_threads, int repeats,
                     Figures& figures) {
  std::printf(
      "sweep benchmark: %zu hulls x %zu headings x %zu Froude numbers x %zu steepnesses = %zu conditions, "
      "%zu wavelengths\n",
      config.hulls.size(), config.matrix.headings_deg.size(), config.matrix.froude_numbers.size(),
      config.matrix.wave_steepness.size(),
      config.hulls.size() * config.matrix.headings_deg.size() * config.matrix.froude_numbers.size() *
          config.matrix.wave_steepness.size(),
      config.matrix.wavelength_ratios.size());
  double one_thread = 0.0;
  for (int threads = 1; threads <= max_threads; threads *= 2) {
    const std::string store =
        (std::filesystem::path(folder) / ("bench-" + std::to_string(threads) + ".h5")).string();
    std::vector<double> rates;
    engine::SweepSummary s;
    double store_mib = 0.0;
    for (int r = 0; r < repeats; ++r) {
      io::SweepRequest request;
      request.store = store;
      request.overwrite = true;
      request.threads = threads;
      const io::SweepOutcome out = io::run_sweep_to_store(config, request);
      rates.push_back(out.summary.written / out.summary.wall_seconds);
      if (rates.back() == median(rates)) s = out.summary;
      store_mib = std::filesystem::file_size(store) / 1048576.0;
      std::filesystem::remove(store);
    }
    const double rate = median(rates);
    if (threads == 1) one_thread = rate;
    if (threads == 2) figures.speedup = rate / one_thread;
    std::printf(
        "  %d thread%s: %.2f conditions/s (median; %.2f s wall; section tables %.2f s, conditions %.2f s "
        "worker time, writer %.3f s)%s\n",
        threads, threads == 1 ? " " : "s", rate, s.wall_seconds, s.section_seconds, s.solve_seconds,
        s.write_seconds,
        threads > 1 ? (", speed-up " + std::to_string(rate / one_thread).substr(0, 4)).c_str() : "");
    std::printf("    store %s: %.2f MiB\n", store.c_str(), store_mib);
  }
}

// The whole job of issue #17: `seasweep run DECK --threads N` without a store (the deck's own
// conditions, loads and pressures as its Set 23 asks), wall and CPU time of the process, median of `repeats`.
void job_benchmark(const std::string& deck, int threads, int repeats, Figures& figures) {
  const io::SweepConfig config = io::single_file_config(deck, std::nullopt);
  const engine::ConditionMatrix& m = config.matrix;
  figures.job_conditions =
      config.hulls.size() * m.headings_deg.size() * m.froude_numbers.size() * m.wave_steepness.size();
  figures.job_wavelengths = figures.job_conditions * m.wavelength_ratios.size();
  std::vector<double> walls, cpus;
  for (int r = 0; r < repeats; ++r) {
    io::SweepRequest request;
    request.threads = threads;
    NullSink sink;
    request.observer = &sink;
    const double c0 = process_cpu_seconds();
    const Clock::time_point t0 = Clock::now();
    io::run_sweep_to_store(config, request);
    walls.push_back(since(t0));
    cpus.push_back(process_cpu_seconds() - c0);
  }
  figures.job_wall_s = median(walls);
  figures.job_cpu_s = median(cpus);
  std::printf(
      "job benchmark: %s, %zu conditions x %zu wavelengths = %zu wavelength-conditions%s, %d threads\n",
      deck.c_str(), figures.job_conditions, m.wavelength_ratios.size(), figures.job_wavelengths,
      config.outputs.loads ? " with loads" : "", threads);
  std::printf("  %.2f s wall, %.2f s CPU (median of %d)\n", figures.job_wall_s, figures.job_cpu_s, repeats);
}

}  // namespace

void add_bench_command(CLI::App& app) {
  struct Options {
    std::string config;
    std::string kind = "all";
    std::string folder = std::filesystem::temp_directory_path().string();
    std::string job;
    int threads = 2;
    int repeats = 3;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Benchmarks: section table, time per condition, sweep throughput and a whole job (not a test)");
  cmd->add_option("config", o->config, "Sweep config to benchmark")->required();
  cmd->add_option("--kind", o->kind, "What to time")
      ->check(CLI::IsMember({"all", "section", "condition", "sweep", "job"}))
      ->capture_default_str();
  cmd->add_option("--job", o->job,
                  "A deck or TOML hull file whose own conditions are the job to time (`seasweep run FILE`)");
  cmd->add_option("--threads", o->threads,
                  "Largest thread count for the sweep benchmark (1, 2, 4, ...) and the job's threads")
      ->capture_default_str();
  cmd->add_option("--repeats", o->repeats, "Runs of each benchmark; the median is printed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--dir", o->folder, "Where the benchmark stores go (removed afterwards)")
      ->capture_default_str();
  cmd->footer(
      "Examples:\n  seasweep bench configs/sweeps/90-benchmark.toml --kind condition --repeats 1\n"
      "  seasweep bench configs/sweeps/91-job.toml --kind job --job configs/decks/wigley-1-42-loads.dck "
      "--repeats 1\n"
      "Every figure of docs/validation.md (a few minutes):\n"
      "  # seasweep bench configs/sweeps/91-job.toml --job configs/decks/wigley-1-42-loads.dck --threads 2");
  cmd->callback([o] {
    const io::SweepConfig config = io::read_sweep_config(o->config);
    Figures f;
    const bool all = o->kind == "all";
    if (all || o->kind == "section") section_benchmark(config, o->repeats, f);
    if (all || o->kind == "condition") condition_benchmark(config, o->repeats, f);
    if (all || o->kind == "sweep") sweep_benchmark(config, o->folder, o->threads, o->repeats, f);
    if (!o->job.empty() && (all || o->kind == "job")) job_benchmark(o->job, o->threads, o->repeats, f);
    std::printf("figures (median of %d, CPU unless wall):\n", o->repeats);
    if (f.cells > 0)
      std::printf("  section x frequency cell: %.3f ms; section table (%zu cells): %.3f s\n", f.cell_ms,
                  f.cells, f.table_s);
    if (f.condition_ms > 0.0) std::printf("  one condition: %.2f ms\n", f.condition_ms);
    if (f.speedup > 0.0) std::printf("  2 threads against 1 (sweep): %.2fx\n", f.speedup);
    if (f.job_conditions > 0)
      std::printf("  job (%zu wavelength-conditions, %d threads): %.2f s wall, %.2f s CPU\n",
                  f.job_wavelengths, o->threads, f.job_wall_s, f.job_cpu_s);
    std::printf("  peak RSS: %.1f MiB\n", peak_rss_mib());
  });
}

}  // namespace seasweep::apps
