#include "apps/seasweep/sweep_execution.hpp"

#include <array>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "apps/seasweep/commands.hpp"

namespace seasweep::apps {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void request_stop(int) { g_stop.store(true); }

// Installs the handlers for the lifetime of a sweep and restores the previous ones after it.
// SIGHUP (a closed terminal or ssh session) is treated like SIGTERM (Slurm's scancel): both
// finish the work in flight, so that the store says how to resume.
class StopOnSignals {
 public:
  StopOnSignals() {
    struct sigaction action {};
    action.sa_handler = request_stop;
    sigemptyset(&action.sa_mask);
    for (std::size_t i = 0; i < kSignals.size(); ++i) ::sigaction(kSignals[i], &action, &old_[i]);
  }
  ~StopOnSignals() {
    for (std::size_t i = 0; i < kSignals.size(); ++i) ::sigaction(kSignals[i], &old_[i], nullptr);
  }

 private:
  static constexpr std::array<int, 3> kSignals = {SIGINT, SIGTERM, SIGHUP};
  std::array<struct sigaction, kSignals.size()> old_{};
};

std::string ids_text(const std::vector<std::size_t>& ids) {
  std::string s;
  for (std::size_t i = 0; i < ids.size() && i < 12; ++i) s += (i ? ", " : "") + std::to_string(ids[i]);
  if (ids.size() > 12) s += ", ... (" + std::to_string(ids.size()) + " in all)";
  return s;
}

}  // namespace

int execute_sweep(const io::SweepConfig& config, const SweepCliOptions& o, bool store,
                  engine::ResultSink* observer) {
  io::SweepRequest request;
  request.store = store ? (o.out.empty() ? config.store : o.out) : "";
  request.resume = o.resume;
  request.force = o.force;
  request.overwrite = o.overwrite;
  request.shard = o.shard.empty() ? io::shard_from_slurm_environment()
                                  : std::optional<io::Shard>(io::parse_shard(o.shard));
  request.threads = o.threads;
  request.sections_cache = o.sections_cache;
  request.stop = &g_stop;
  request.observer = observer;
  Progress progress(config.name, o.verbosity);
  request.progress = [&](std::size_t done, std::size_t total) { progress.update(done, total); };

  g_stop = false;
  io::SweepOutcome out;
  {
    StopOnSignals handlers;
    out = io::run_sweep_to_store(config, request);
  }
  progress.finish();
  const engine::SweepSummary& s = out.summary;

  if (o.verbosity != Verbosity::quiet) {
    for (const std::string& n : out.notes) std::cerr << "note: " << n << "\n";
    std::fprintf(stderr,
                 "%s: %zu conditions written (%zu with warnings, %zu failed) in %.1f s, %.2f conditions/s\n",
                 config.name.c_str(), s.written, s.warned, s.failed, s.wall_seconds,
                 s.wall_seconds > 0 ? s.written / s.wall_seconds : 0.0);
    if (out.shard) {
      std::fprintf(stderr, "  shard %zu/%zu: %zu of the %zu conditions\n", out.shard->index + 1,
                   out.shard->count, out.shard_conditions, out.total_conditions);
    }
    if (out.already_done)
      std::fprintf(stderr, "  %zu conditions were already done and were not recomputed\n", out.already_done);
    if (o.verbosity == Verbosity::verbose) {
      std::fprintf(stderr, "  time: section tables %.2f s, conditions %.2f s (worker time), writer %.2f s\n",
                   s.section_seconds, s.solve_seconds, s.write_seconds);
    }
    if (!request.store.empty()) std::fprintf(stderr, "  store: %s\n", request.store.c_str());
  }
  if (!s.failures.empty()) {
    std::cerr << "failed conditions, grouped by reason:\n";
    for (const auto& [message, ids] : s.failures)
      std::cerr << "  " << ids.size() << " x " << message << "\n    ids: " << ids_text(ids) << "\n";
  }
  if (s.interrupted) {
    std::cerr << "interrupted: " << s.written << " of " << s.planned << " conditions were committed";
    if (!request.store.empty()) {
      // A shard from the Slurm environment is named too, so the line works outside the job array.
      const bool named = o.rerun.find("--shard") != std::string::npos;
      std::cerr << "; resume with: " << o.rerun
                << (out.shard && !named ? " --shard " + std::to_string(out.shard->index + 1) + "/" +
                                              std::to_string(out.shard->count)
                                        : "")
                << " --resume";
    }
    std::cerr << "\n";
    return kExitInterrupted;
  }
  return s.failed ? kExitConditionsFailed : kExitOk;
}

}  // namespace seasweep::apps
