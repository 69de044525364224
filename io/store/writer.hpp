#pragma once
// The one serial HDF5 writer of a sweep (engine::ResultSink), and resuming an existing store.
// Every resume appends a record to the store's history (history.hpp).
// Commit protocol per condition (docs/store-schema.md): write its chunks -> H5Fflush -> done = 1
// -> H5Fflush; fsync(2) every `fsync_interval` and at close. A failed write never sets done, and
// after any failure the writer refuses further writes.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/sweep/result_sink.hpp"
#include "io/store/resume_rules.hpp"
#include "io/store/schema.hpp"

namespace seasweep::io {

struct WriterOptions {
  // fsync the file at most this often (and always at close); zero: after every condition.
  std::chrono::milliseconds fsync_interval{5000};
};

// True if `path` holds no store that a resume could continue: missing, empty, or the stub of a
// creation killed before it finished (store_file.hpp). A resume starts a new store there.
bool holds_no_store(const std::string& path);

class StoreWriter final : public engine::ResultSink {
 public:
  // Creates a new store at `path` (every object up front, under a temporary name, then renamed
  // into place). Refuses an existing file unless `overwrite`, and never replaces one that another
  // process holds open (store_file.hpp).
  static StoreWriter create(const std::string& path, const StoreSpec& spec, bool overwrite = false,
                            WriterOptions options = {});
  // Opens an existing store read-write after checking it against `expected` by the rules of
  // resume_rules.hpp: a refusal is a StoreError naming what differs and what to do; a store that
  // cannot be opened is a StoreError with recovery advice.
  static StoreWriter resume(const std::string& path, const ResumeExpectation& expected,
                            WriterOptions options = {});

  StoreWriter(StoreWriter&&) noexcept;
  StoreWriter& operator=(StoreWriter&&) noexcept;
  ~StoreWriter() override;  // closes (with a final fsync) if close() was not called; errors ignored

  // engine::ResultSink: commits one condition. Throws StoreError on any failure (done stays 0).
  void write(std::size_t hull_index, const engine::ConditionResult& result) override;

  // Adds a per-hull table (e.g. `sections`) to /hulls/<name>/<table.group>/, then flushes; spec()
  // then lists the table without its arrays' values.
  void add_hull_table(std::size_t hull_index, const HullTable& table);
  // engine::ResultSink: stores the hull's 2-D section table as the `sections` table, unless the
  // store has it already (a resumed sweep).
  void hull_prepared(std::size_t hull_index, const engine::PreparedHull& hull) override;

  const StoreSpec& spec() const;
  engine::ConditionGrid grid() const;
  // Per condition id: 1 if committed (in the file or by this writer).
  const std::vector<std::uint8_t>& done() const;
  // The status stored for each condition id (0 where not committed).
  const std::vector<std::int8_t>& status() const;
  // Condition ids whose done is 0, ascending: what a resumed sweep must compute.
  std::vector<std::size_t> pending() const;
  // Resume notes: the mismatches that --force accepted (empty otherwise).
  const std::vector<std::string>& forced_mismatches() const;
  // Resume warnings: a store written by another SeaSweep version.
  const std::vector<std::string>& warnings() const;
  const std::string& path() const;

  // Flushes, fsyncs and closes; throws StoreError on failure. Idempotent. A resumed store's
  // history record (history.hpp) gets the conditions this writer committed.
  void close();

 private:
  struct Impl;
  explicit StoreWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace seasweep::io
