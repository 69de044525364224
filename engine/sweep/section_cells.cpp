#include "engine/sweep/section_cells.hpp"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <thread>

#include "engine/condition/prepared_hull.hpp"

namespace seasweep::engine {

std::vector<SectionCell> solve_section_cells(const ShipModel& ship, const CloseFitOptions& options,
                                             int threads) {
  const SectionTableBuilder builder = section_table_builder(ship, options);
  const std::size_t nf = builder.frequency_count();
  std::vector<SectionCell> cells(builder.section_count() * nf);
  const int n = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  oneapi::tbb::task_arena arena(n);
  arena.execute([&] {
    oneapi::tbb::parallel_for(std::size_t{0}, cells.size(),
                              [&](std::size_t c) { cells[c] = builder.solve_cell(c / nf, c % nf); });
  });
  return cells;
}

}  // namespace seasweep::engine
