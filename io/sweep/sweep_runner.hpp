#pragma once
// One sweep from config to store: the store spec, the writer (new or resumed), the shard's
// slice of condition ids, and the flow graph between them. Used by `seasweep sweep`,
// `seasweep run --out` and `seasweep bench`.
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/hull/hydrostatics.hpp"
#include "engine/loads/hull_pressure.hpp"
#include "engine/sweep/sweep_graph.hpp"
#include "io/config/sweep_config.hpp"
#include "io/store/schema.hpp"

namespace seasweep::io {

// Shard K of N (0-based K): the condition ids with id % N == K. Round-robin keeps the shards
// balanced across hulls and headings.
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
};

// Parses "K/N" (1-based K, as users write it). Throws ConfigError.
Shard parse_shard(const std::string& text);
// From SLURM_ARRAY_TASK_ID (offset by SLURM_ARRAY_TASK_MIN) and SLURM_ARRAY_TASK_COUNT, when set.
std::optional<Shard> shard_from_slurm_environment();

struct SweepRequest {
  std::string store;  // empty: no store, only `observer`
  bool resume = false;
  bool force = false;      // resume despite a changed config or hull file
  bool overwrite = false;  // replace an existing store instead of refusing
  std::optional<Shard> shard;
  // Folder of section caches (section_cache.hpp): every hull's table is read from it, not solved.
  std::string sections_cache;
  int threads = 0;
  const std::atomic<bool>* stop = nullptr;
  std::function<void(std::size_t, std::size_t)> progress;
  // Also receives every result, after the store has committed it (tables, CSV).
  engine::ResultSink* observer = nullptr;
};

struct SweepOutcome {
  engine::SweepSummary summary;
  std::string store;
  std::size_t total_conditions = 0;  // in the whole matrix
  std::size_t shard_conditions = 0;  // in this shard's slice
  std::size_t already_done = 0;      // skipped on resume
  std::vector<std::string> notes;    // mismatches that --force accepted, and other notes for the user
  std::optional<Shard> shard;        // the slice computed: the request's, or the resumed store's
};

// What the store records of each ship besides its results, computed once per sweep: the
// hydrostatics (the hull attributes; the sweep's notes print their warnings) and, with
// outputs.pressures, the pressure points (empty otherwise).
struct ShipRecord {
  engine::Hydrostatics hydrostatics;
  std::vector<engine::PressurePoint> pressure_points;
};
std::vector<ShipRecord> ship_records(const SweepConfig& config, const std::vector<engine::ShipModel>& ships);

// The spec a config's store is created from, with the records of its ships (one per ship).
StoreSpec store_spec(const SweepConfig& config, const std::vector<engine::ShipModel>& ships,
                     const std::vector<ShipRecord>& records);

// Runs the sweep. A new store is refused where one exists (unless resume or overwrite); a
// resumed store is checked against the config and hull hashes (StoreError unless force).
// Store failures are StoreErrors; the store keeps every condition committed before them.
SweepOutcome run_sweep_to_store(const SweepConfig& config, const SweepRequest& request);

}  // namespace seasweep::io
