#include "io/sweep/sweep_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "engine/section/close_fit.hpp"
#include "engine/section/frequency_grid.hpp"
#include "io/errors.hpp"
#include "io/input_limits.hpp"
#include "io/store/schema.hpp"
#include "io/sweep/sweep_runner.hpp"

namespace seasweep::io {
namespace {

// Bytes of one stored section-table cell: ten coefficients and the `interpolated` flag, f64 each
// (io/store/sections_table.cpp).
constexpr std::uint64_t kStoredSectionCellBytes = 11 * 8;
// HDF5's own bytes per dataset (object header, attributes, chunk index, dimension scale): about
// 2.2 KiB measured on a one-hull store of 40 datasets (376 KB file, 289 KB of data); rounded up.
constexpr std::uint64_t kDatasetOverheadBytes = 4096;
// Datasets besides the per-condition variables: the root's coordinates, and per hull its
// coordinates, positions and section table (io/store/schema.cpp, sections_table.cpp).
constexpr std::uint64_t kRootDatasets = 12;
constexpr std::uint64_t kHullDatasets = 24;
// A text element (`message`): the variable-length heap entry and a short message.
constexpr std::uint64_t kTextElementBytes = 64;
// Lid panels added to a section's hull panels, at most (close_fit.hpp LidOptions::panels).
constexpr std::uint64_t kMaxLidPanels = 64;
// Bytes per panel of a section solution held in memory: three complex mode potentials (sway, heave,
// roll), plus as much again for the solver's per-panel geometry and the offset-point potentials.
constexpr std::uint64_t kBytesPerPanelSolution = 2 * 3 * 16;
// The sweep graph's bounds on work in flight (engine::SweepControl defaults).
constexpr std::uint64_t kHullsInFlight = 2;
constexpr std::uint64_t kResultsInFlightPerThread = 4;

std::uint64_t element_bytes(h5::ElementType t) {
  switch (t) {
    case h5::ElementType::f64:
      return 8;
    case h5::ElementType::f32:
    case h5::ElementType::i32:
      return 4;
    case h5::ElementType::u8:
    case h5::ElementType::i8:
      return 1;
    case h5::ElementType::text:
      return kTextElementBytes;
  }
  return 8;
}

// Hull and solution panels of the hull's widest-sampled section (close_fit.hpp: each offset segment
// gets panels_per_segment panels, or they share about kDefaultHullPanels, at least one each).
std::uint64_t section_panels(const engine::ShipModel& m, const engine::CloseFitOptions& options) {
  std::uint64_t segments = 1;
  for (const engine::Station& s : m.hull.stations())
    segments = std::max<std::uint64_t>(segments, s.offsets.size() > 1 ? s.offsets.size() - 1 : 1);
  const std::uint64_t hull = options.panels_per_segment > 0
                                 ? segments * static_cast<std::uint64_t>(options.panels_per_segment)
                                 : std::max<std::uint64_t>(segments, engine::kDefaultHullPanels);
  return hull + kMaxLidPanels;
}

}  // namespace

SweepEstimate estimate_sweep(const SweepConfig& config, int threads) {
  SweepEstimate e;
  e.threads = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const engine::ConditionMatrix& m = config.matrix;
  e.hulls = config.hulls.size();
  e.wavelengths = m.wavelength_ratios.size();
  e.conditions = e.hulls * m.headings_deg.size() * m.froude_numbers.size() * m.wave_steepness.size();

  const std::vector<engine::ShipModel> ships = sweep_ships(config);
  const StoreSpec spec = store_spec(config, ships, ship_records(config, ships));
  const std::uint64_t per_hull_conditions =
      m.headings_deg.size() * m.froude_numbers.size() * m.wave_steepness.size();
  std::uint64_t datasets = kRootDatasets + kHullDatasets * e.hulls;
  for (const VariableDescriptor& v : condition_variables()) {
    if (v.is_enabled(spec)) datasets += v.placement == Placement::hull_group ? e.hulls : 1;
  }
  e.store_bytes = datasets * kDatasetOverheadBytes + config.text.size();
  std::uint64_t largest_table = 0, largest_condition = 0, largest_working = 0;
  double cpu = 0.0;
  for (std::size_t h = 0; h < ships.size(); ++h) {
    const std::uint64_t sections = ships[h].hull.strips().size();
    const std::uint64_t frequencies = static_cast<std::uint64_t>(
        ships[h].options.frequency_grid.count.value_or(engine::kDefaultFrequencyCount));
    const std::uint64_t cell_bytes =
        section_panels(ships[h], config.section_options) * kBytesPerPanelSolution;
    e.section_cells += sections * frequencies;
    e.store_bytes += sections * frequencies * kStoredSectionCellBytes;
    largest_table = std::max(largest_table, sections * frequencies * cell_bytes);
    // A condition in progress holds every wavelength's section states.
    largest_working = std::max(largest_working, e.wavelengths * sections * cell_bytes);
    cpu += static_cast<double>(sections * frequencies) * kBenchSecondsPerSectionCell +
           static_cast<double>(per_hull_conditions * e.wavelengths * sections) *
               kBenchSecondsPerSectionWavelength;

    // This hull's share of every per-condition variable (the store's layout, io/store/schema.hpp).
    std::uint64_t condition_bytes = 1;  // the `done` flag
    for (const VariableDescriptor& v : condition_variables()) {
      if (!v.is_enabled(spec)) continue;
      std::uint64_t n = element_bytes(v.type);
      for (const std::string& d : v.trailing_dims) n *= dimension_length(spec, d, h);
      if (v.scope == Scope::hull_heading_froude)
        n = (n + m.wave_steepness.size() - 1) / m.wave_steepness.size();
      if (v.scope == Scope::hull)
        n = (n + per_hull_conditions - 1) / std::max<std::uint64_t>(1, per_hull_conditions);
      condition_bytes += n;
    }
    e.store_bytes += condition_bytes * per_hull_conditions;
    largest_condition = std::max(largest_condition, condition_bytes);
  }
  const std::uint64_t t = static_cast<std::uint64_t>(e.threads);
  e.memory_bytes = std::min<std::uint64_t>(kHullsInFlight, e.hulls) * largest_table + t * largest_working +
                   kResultsInFlightPerThread * t * largest_condition;
  e.cpu_seconds = cpu;
  return e;
}

std::vector<std::string> limit_problems(const SweepEstimate& e) {
  std::vector<std::string> out;
  if (e.conditions > kMaxConditions) {
    out.push_back(std::to_string(e.conditions) + " conditions; at most " + std::to_string(kMaxConditions) +
                  " in one sweep (kMaxConditions): split it into several configs or fewer axis values");
  }
  if (e.store_bytes > kMaxStoreBytes) {
    out.push_back("an estimated store of " + byte_text(e.store_bytes) + "; at most " +
                  byte_text(kMaxStoreBytes) +
                  " (kMaxStoreBytes): split the sweep, or store fewer outputs or wavelengths");
  }
  if (e.memory_bytes > kMaxMemoryBytes) {
    out.push_back("an estimated peak memory of " + byte_text(e.memory_bytes) + "; at most " +
                  byte_text(kMaxMemoryBytes) +
                  " (kMaxMemoryBytes): use fewer wavelengths, grid frequencies, panels or --threads");
  }
  return out;
}

void check_sweep_limits(const SweepConfig& config, int threads) {
  const SweepEstimate e = estimate_sweep(config, threads);
  const std::vector<std::string> problems = limit_problems(e);
  if (problems.empty()) return;
  std::string text = config.path + ": the sweep exceeds the size limits (docs/user-guide.md \"Limits\"):";
  for (const std::string& p : problems) text += "\n  " + p;
  text += "\n  estimate: " + std::to_string(e.conditions) + " conditions x " + std::to_string(e.wavelengths) +
          " wavelengths, store " + byte_text(e.store_bytes) + ", memory " + byte_text(e.memory_bytes) +
          " on " + std::to_string(e.threads) + " thread" + (e.threads == 1 ? "" : "s");
  throw ConfigError(text);
}

std::string byte_text(std::uint64_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = static_cast<double>(bytes);
  std::size_t u = 0;
  while (v >= 1024.0 && u + 1 < std::size(units)) {
    v /= 1024.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.3g %s", v, units[u]);
  return buf;
}

}  // namespace seasweep::io
