#pragma once
// The batch sweep as one oneTBB flow graph (docs/architecture.md): per hull the section table is
// built as parallel (section x frequency) tasks, then the hull's conditions fan out to
// solve_condition workers, and every result goes to one serial writer (a ResultSink).
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/condition/solve_condition.hpp"
#include "engine/section/close_fit.hpp"
#include "engine/section/section_table.hpp"
#include "engine/ship_model.hpp"
#include "engine/sweep/condition_grid.hpp"
#include "engine/sweep/result_sink.hpp"

namespace seasweep::engine {

// What to sweep: hulls x headings x Froude numbers x wave steepnesses, each over the same
// wavelength ratios. `conditions` lists the ids to compute (after resume and sharding), ascending.
struct SweepPlan {
  std::vector<const ShipModel*> hulls;
  ConditionMatrix matrix;  // the axes; matrix.wavelength_ratios is the lambda/Lpp set of every condition
  std::vector<std::size_t> conditions;
  CloseFitOptions section_options;
  SolveOptions solve_options;
  // Per hull (index as `hulls`), the cells of its section table solved beforehand (a shared cache,
  // solve_section_cells()); null or absent: the graph solves them. Assembled exactly as the graph's own.
  std::vector<std::shared_ptr<const std::vector<SectionCell>>> section_cells;
  // Per hull (index as `hulls`), what its file gives per condition (io builds it); absent or empty: none.
  std::vector<HullConditionInputs> condition_inputs;
  ConditionGrid grid() const {
    return {hulls.size(), matrix.headings_deg.size(), matrix.froude_numbers.size(),
            matrix.wave_steepness.size()};
  }
};

struct SweepControl {
  int threads = 0;  // 0: all the machine's cores
  // Bounds on work in flight, so that memory stays flat however many hulls are swept.
  int hulls_in_flight = 2;
  int results_in_flight = 0;  // 0: 4 per thread
  // Set from a signal handler: no new condition starts; the ones in flight finish and are written.
  const std::atomic<bool>* stop_requested = nullptr;
  // Called by the writer after each result, serially: (results written, results planned).
  std::function<void(std::size_t, std::size_t)> progress;
};

struct SweepSummary {
  std::size_t planned = 0;
  std::size_t written = 0;
  std::size_t failed = 0;  // status < 0
  std::size_t warned = 0;  // status = ok_with_warnings
  bool interrupted = false;
  // Failure messages grouped: message -> condition ids.
  std::map<std::string, std::vector<std::size_t>> failures;
  double section_seconds = 0.0;  // summed over hulls (wall time of each hull's table build)
  double solve_seconds = 0.0;    // summed over conditions (worker time)
  double write_seconds = 0.0;    // writer time
  double wall_seconds = 0.0;
};

// Runs the plan. Results are bit-identical for any thread count and order of completion: every
// condition is computed alone from the read-only section table of its hull. A failing condition
// becomes a result with a failure status. An exception from the sink (e.g. a full disk) stops
// the sweep after the work in flight and is rethrown here.
SweepSummary run_sweep(const SweepPlan& plan, ResultSink& sink, const SweepControl& control = {});

}  // namespace seasweep::engine
