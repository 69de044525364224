#pragma once
// Running a sweep from the command line: signals, progress, the closing summary and the exit code.
#include <string>

#include "apps/seasweep/progress.hpp"
#include "io/config/sweep_config.hpp"
#include "io/sweep/sweep_runner.hpp"

namespace seasweep::apps {

struct SweepCliOptions {
  std::string out;  // store path; empty: the config's
  int threads = 0;
  bool resume = false;
  bool force = false;
  bool overwrite = false;
  std::string shard;           // "K/N"; empty: SLURM_ARRAY_TASK_* if set, else the whole matrix
  std::string sections_cache;  // folder of `seasweep sections` caches; empty: build every section table
  Verbosity verbosity = Verbosity::normal;
  // How to rerun, for the interrupt message ("seasweep sweep CONFIG").
  std::string rerun;
};

// Runs `config` into its store (or none when `store` is false), with SIGINT/SIGTERM/SIGHUP finishing the
// conditions in flight. Returns the exit code (0 ok, 1 some conditions failed, 130 interrupted).
int execute_sweep(const io::SweepConfig& config, const SweepCliOptions& options, bool store,
                  engine::ResultSink* observer);

}  // namespace seasweep::apps
