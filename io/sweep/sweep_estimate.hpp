#pragma once
// What a sweep will cost before it runs: conditions, section-table cells, the store's size, the
// peak memory and the time, for `seasweep sweep --dry-run` and for the size limits of
// io/input_limits.hpp, which are checked before a store is created.
#include <cstdint>
#include <string>
#include <vector>

#include "io/config/sweep_config.hpp"

namespace seasweep::io {

// The benchmark figures the time estimate is built from, measured with `seasweep bench
// configs/sweeps/90-benchmark.toml` and build/bench/section_bench on the project's 2-core shared
// development machine (docs/validation.md "Benchmarks", Release build, 1 thread):
// a section-table cell (one 2-D close-fit solve at one frequency, 48 panels with the lid): 21 s CPU
// for Wigley I's 81 stations x 40 frequencies (3,240 cells), about 6.5 ms.
inline constexpr double kBenchSecondsPerSectionCell = 6.5e-3;
// One condition of Wigley I (39 sections, 30 wavelengths): 19.1 ms, dominated by the per-section,
// per-wavelength assembly, so it is scaled per section and wavelength.
inline constexpr double kBenchSecondsPerSectionWavelength = 19.1e-3 / (39.0 * 30.0);

struct SweepEstimate {
  std::size_t hulls = 0;
  std::size_t conditions = 0;      // hulls x headings x Froude numbers x steepnesses
  std::size_t wavelengths = 0;     // per condition
  std::size_t section_cells = 0;   // summed over the hulls' section tables
  std::uint64_t store_bytes = 0;   // uncompressed, with every condition computed
  std::uint64_t memory_bytes = 0;  // peak: the section tables and the results in flight
  double cpu_seconds = 0.0;        // on one thread, from the benchmark figures above
  int threads = 1;                 // the wall time is about cpu_seconds / threads
};

// `threads` <= 0: the machine's cores. Reads only the config's counts (no solve, no file).
SweepEstimate estimate_sweep(const SweepConfig& config, int threads);

// The limits of io/input_limits.hpp that the estimate exceeds, one sentence each.
std::vector<std::string> limit_problems(const SweepEstimate& estimate);

// Throws ConfigError naming the config, each limit exceeded, and the estimated store size and memory.
void check_sweep_limits(const SweepConfig& config, int threads);

// "1.5 GiB", "320 KiB": binary units, three significant digits.
std::string byte_text(std::uint64_t bytes);

}  // namespace seasweep::io
