#include "engine/sweep/sweep_graph.hpp"

#include <oneapi/tbb/flow_graph.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <memory>
#include <thread>

#include "engine/condition/prepared_hull.hpp"
#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

namespace flow = oneapi::tbb::flow;
using Clock = std::chrono::steady_clock;

// The messages: small values that carry their condition ids.
struct HullWork {
  std::size_t hull = 0;
  std::vector<std::size_t> ids;  // this hull's scheduled condition ids
};

struct PreparedWork {
  std::size_t hull = 0;
  std::vector<std::size_t> ids;
  std::shared_ptr<const PreparedHull> prepared;  // null when `error` says why
  std::string error;
  ConditionStatus error_status = ConditionStatus::not_computed;
};

struct ConditionWork {
  std::size_t hull = 0;
  std::size_t id = 0;
  std::shared_ptr<const PreparedWork> hull_work;
};

struct ResultWork {
  std::size_t hull = 0;
  bool skipped = false;  // stopped before it started: nothing to write
  ConditionResult result;
  // Set instead of a result: the hull's freshly built tables, for ResultSink::hull_prepared.
  std::shared_ptr<const PreparedHull> prepared_hull;
};

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

class AtomicSeconds {
 public:
  void add(double s) { nanoseconds_ += static_cast<long long>(s * 1e9); }
  double get() const { return nanoseconds_.load() * 1e-9; }

 private:
  std::atomic<long long> nanoseconds_{0};
};

Condition condition_of(const SweepPlan& plan, const ConditionIndex& i) {
  return {plan.matrix.headings_deg[i.heading], plan.matrix.froude_numbers[i.froude],
          plan.matrix.wave_steepness[i.steepness]};
}

ConditionResult failed_result(const SweepPlan& plan, std::size_t id, ConditionStatus status,
                              const std::string& message) {
  ConditionResult r;
  r.condition_id = id;
  r.condition = condition_of(plan, plan.grid().index(id));
  r.status = status;
  r.message = message;
  return r;
}

}  // namespace

SweepSummary run_sweep(const SweepPlan& plan, ResultSink& sink, const SweepControl& control) {
  const Clock::time_point start = Clock::now();
  const ConditionGrid grid = plan.grid();
  SweepSummary summary;
  summary.planned = plan.conditions.size();

  std::vector<HullWork> hull_work(plan.hulls.size());
  for (std::size_t h = 0; h < hull_work.size(); ++h) hull_work[h].hull = h;
  for (std::size_t id : plan.conditions) hull_work.at(grid.index(id).hull).ids.push_back(id);
  std::erase_if(hull_work, [](const HullWork& w) { return w.ids.empty(); });

  const int threads = control.threads > 0
                          ? control.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::size_t results_in_flight =
      static_cast<std::size_t>(control.results_in_flight > 0 ? control.results_in_flight : 4 * threads);
  std::atomic<bool> sink_failed{false};
  std::exception_ptr sink_error;
  auto stopping = [&] {
    return sink_failed.load() || (control.stop_requested && control.stop_requested->load());
  };
  AtomicSeconds section_time, solve_time;

  oneapi::tbb::task_arena arena(threads);
  arena.execute([&] {
    flow::graph g;
    std::size_t next_hull = 0;
    std::map<std::size_t, std::size_t> remaining;  // per hull: conditions not yet through the writer
    for (const HullWork& w : hull_work) remaining[w.hull] = w.ids.size();

    // hull_source (serial by construction): one hull at a time, in sweep order.
    flow::input_node<HullWork> hull_source(g, [&](oneapi::tbb::flow_control& fc) -> HullWork {
      if (next_hull >= hull_work.size() || stopping()) {
        fc.stop();
        return {};
      }
      return hull_work[next_hull++];
    });

    // hull_limiter: at most `hulls_in_flight` section tables alive at once.
    flow::limiter_node<HullWork> hull_limiter(g,
                                              static_cast<std::size_t>(std::max(1, control.hulls_in_flight)));

    // section_tasks (unlimited; bounded by hull_limiter): the hull's (section x frequency) cells in parallel.
    flow::function_node<HullWork, PreparedWork> section_tasks(g, flow::unlimited, [&](const HullWork& w) {
      PreparedWork out{w.hull, w.ids, nullptr, "", ConditionStatus::not_computed};
      if (stopping()) return out;
      const Clock::time_point t0 = Clock::now();
      try {
        const ShipModel& ship = *plan.hulls[w.hull];
        const SectionTableBuilder builder = section_table_builder(ship, plan.section_options);
        if (w.hull < plan.section_cells.size() && plan.section_cells[w.hull]) {
          out.prepared = std::make_shared<const PreparedHull>(
              make_prepared_hull(ship, builder.assemble(*plan.section_cells[w.hull])));
          section_time.add(seconds_since(t0));
          return out;
        }
        const std::size_t nf = builder.frequency_count();
        std::vector<SectionCell> cells(builder.section_count() * nf);
        // A stop cancels the table's remaining cells (each a few ms, docs/validation-section.md), so a
        // signal is honoured within about one cell; the hull then goes unprepared and its
        // conditions are skipped, never handed a partial table.
        oneapi::tbb::task_group_context table_context;
        oneapi::tbb::parallel_for(
            std::size_t{0}, cells.size(),
            [&](std::size_t c) {
              if (stopping()) {
                table_context.cancel_group_execution();
                return;
              }
              cells[c] = builder.solve_cell(c / nf, c % nf);
            },
            table_context);
        if (stopping()) {
          section_time.add(seconds_since(t0));
          return out;
        }
        out.prepared = std::make_shared<const PreparedHull>(
            make_prepared_hull(ship, builder.assemble(std::move(cells))));
      } catch (const ModelError& e) {
        out.error = std::string("hull preparation: ") + e.what();
        out.error_status = ConditionStatus::invalid_input;
      } catch (const NumericalError& e) {
        out.error = std::string("section table: ") + e.what();
        out.error_status = ConditionStatus::numerical_failure;
      } catch (const std::exception& e) {
        out.error = std::string("hull preparation: ") + e.what();
        out.error_status = ConditionStatus::internal_error;
      }
      section_time.add(seconds_since(t0));
      return out;
    });

    // condition_fanout (serial): one message per scheduled condition of the hull.
    // Its second port hands the prepared hull to the writer, outside the result limiter.
    using Fanout = flow::multifunction_node<PreparedWork, std::tuple<ConditionWork, ResultWork>>;
    Fanout condition_fanout(g, flow::serial, [](const PreparedWork& p, Fanout::output_ports_type& ports) {
      auto shared = std::make_shared<const PreparedWork>(p);
      if (p.prepared) std::get<1>(ports).try_put({p.hull, false, {}, p.prepared});
      for (std::size_t id : p.ids) std::get<0>(ports).try_put({p.hull, id, shared});
    });

    // condition_queue and result_limiter: bound the results in flight ahead of the writer.
    flow::queue_node<ConditionWork> condition_queue(g);
    flow::limiter_node<ConditionWork> result_limiter(g, results_in_flight);

    // solve_condition workers (unlimited).
    flow::function_node<ConditionWork, ResultWork> solve(g, flow::unlimited, [&](const ConditionWork& c) {
      ResultWork out{c.hull, false, {}, nullptr};
      const PreparedWork& p = *c.hull_work;
      if (stopping() || (!p.prepared && p.error.empty())) {
        out.skipped = true;
        return out;
      }
      if (!p.prepared) {
        out.result = failed_result(plan, c.id, p.error_status, p.error);
        return out;
      }
      const Clock::time_point t0 = Clock::now();
      const HullConditionInputs* inputs =
          c.hull < plan.condition_inputs.size() && !plan.condition_inputs[c.hull].empty()
              ? &plan.condition_inputs[c.hull]
              : nullptr;
      out.result = solve_condition(*p.prepared, condition_of(plan, grid.index(c.id)),
                                   plan.matrix.wavelength_ratios, plan.solve_options,
                                   inputs ? inputs->at(c.id % grid.per_hull()) : ConditionInputs{});
      out.result.condition_id = c.id;
      solve_time.add(seconds_since(t0));
      return out;
    });

    // result_sink (serial): the one writer; releases the limiters as results are committed.
    using Writer = flow::multifunction_node<ResultWork, std::tuple<flow::continue_msg, flow::continue_msg>>;
    Writer result_sink(g, flow::serial, [&](const ResultWork& r, Writer::output_ports_type& ports) {
      if (r.prepared_hull) {
        if (sink_failed.load()) return;
        const Clock::time_point t0 = Clock::now();
        try {
          sink.hull_prepared(r.hull, *r.prepared_hull);
        } catch (...) {
          sink_error = std::current_exception();
          sink_failed = true;
        }
        summary.write_seconds += seconds_since(t0);
        return;
      }
      if (!r.skipped && !sink_failed.load()) {
        const Clock::time_point t0 = Clock::now();
        try {
          sink.write(r.hull, r.result);
          ++summary.written;
          const auto status = static_cast<int>(r.result.status);
          if (status < 0) {
            ++summary.failed;
            summary.failures[r.result.message].push_back(r.result.condition_id);
          } else if (r.result.status == ConditionStatus::ok_with_warnings) {
            ++summary.warned;
          }
        } catch (...) {
          sink_error = std::current_exception();
          sink_failed = true;
        }
        summary.write_seconds += seconds_since(t0);
        if (control.progress) control.progress(summary.written, summary.planned);
      }
      std::get<0>(ports).try_put(flow::continue_msg());
      if (--remaining[r.hull] == 0) std::get<1>(ports).try_put(flow::continue_msg());
    });

    flow::make_edge(hull_source, hull_limiter);
    flow::make_edge(hull_limiter, section_tasks);
    flow::make_edge(section_tasks, condition_fanout);
    flow::make_edge(std::get<0>(condition_fanout.output_ports()), condition_queue);
    flow::make_edge(std::get<1>(condition_fanout.output_ports()), result_sink);
    flow::make_edge(condition_queue, result_limiter);
    flow::make_edge(result_limiter, solve);
    flow::make_edge(solve, result_sink);
    flow::make_edge(std::get<0>(result_sink.output_ports()), result_limiter.decrementer());
    flow::make_edge(std::get<1>(result_sink.output_ports()), hull_limiter.decrementer());
    hull_source.activate();
    g.wait_for_all();
  });

  summary.section_seconds = section_time.get();
  summary.solve_seconds = solve_time.get();
  summary.wall_seconds = seconds_since(start);
  summary.interrupted = summary.written < summary.planned && !sink_failed.load();
  if (sink_error) std::rethrow_exception(sink_error);
  return summary;
}

}  // namespace seasweep::engine
