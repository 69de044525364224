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
// configs/sweeps/91-job.toml` on the project's 2-core shared development machine (docs/validation.md
// "Benchmarks", Release build, 1 thread, load average 1.4, session 5): a section-table cell (one 2-D
// close-fit solve at one frequency, Wigley I 33 offsets, 48 hull + 9 lid panels): 2.93 s CPU for
// 40 sections x 50 frequencies, about 1.47 ms.
inline constexpr double kBenchSecondsPerSectionCell = 1.47e-3;
// One condition of the same hull (40 sections, 30 wavelengths, motions only): 5.84 ms, dominated by
// the per-section, per-wavelength assembly, so it is scaled per section and wavelength.
inline constexpr double kBenchSecondsPerSectionWavelength = 5.84e-3 / (40.0 * 30.0);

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
