#include "io/store/writer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "engine/condition/prepared_hull.hpp"
#include "io/axis_match.hpp"
#include "io/store/history.hpp"
#include "io/store/layout.hpp"
#include "io/store/sections_table.hpp"
#include "io/store/store_file.hpp"

namespace seasweep::io {
namespace {

// The hull groups whose datasets stay open: the sweep has hulls_in_flight (2) hulls' conditions
// in flight at once, and a few more keep the reopening rare when they interleave.
constexpr std::size_t kOpenHullGroups = 4;
// Datasets are reopened after this many commits, which empties their chunk caches: HDF5 keeps
// every written chunk there (up to 1 MiB per dataset), although the writer never reads one back.
constexpr std::size_t kCommitsPerOpening = 64;

}  // namespace

struct StoreWriter::Impl {
  detail::OpenStore store;
  WriterOptions options;
  std::vector<std::uint8_t> done;
  std::vector<std::int8_t> status;
  // Per variable of a non-condition scope: which (hull, heading, Fn) or hull slabs hold data.
  std::vector<std::vector<std::uint8_t>> written;
  std::vector<std::string> forced;
  std::vector<std::string> warnings;
  // A resumed store: its history and the index of this resume's record, and what it committed.
  std::optional<ResumeRecord> record;
  std::vector<std::string> history;
  std::vector<std::size_t> committed;
  bool record_written = false;
  std::chrono::steady_clock::time_point last_fsync = std::chrono::steady_clock::now();
  bool dirty_since_fsync = false;
  bool closed = false;
  bool touched_file = false;  // the current commit has started writing
  std::string failure;
  // The hulls whose datasets are open, most recently used first, and the commits since they opened.
  std::vector<std::size_t> open_hulls;
  std::size_t commits_since_opening = 0;

  explicit Impl(detail::OpenStore s, WriterOptions o) : store(std::move(s)), options(o) {}

  std::size_t scope_key(const VariableDescriptor& v, const engine::ConditionIndex& c) const {
    return io::scope_key(v, store.spec().grid(), c);
  }

  void load_state() {
    done = store.read_done();
    status = store.read_status();
    const engine::ConditionGrid g = store.spec().grid();
    written.assign(store.variables().size(), {});
    for (std::size_t i = 0; i < store.variables().size(); ++i) {
      const auto& var = store.variables()[i];
      const VariableDescriptor& v = *var.descriptor;
      if (v.scope == Scope::condition) continue;
      const std::size_t keys =
          v.scope == Scope::hull ? g.hulls() : g.hulls() * g.headings() * g.froude_numbers();
      written[i].assign(keys, 0);
      // A slab holds data where any value differs from the fill (NaN).
      for (std::size_t id = 0; id < g.size(); ++id) {
        if (!done[id]) continue;
        const engine::ConditionIndex c = g.index(id);
        const std::size_t key = scope_key(v, c);
        if (written[i][key] || !var.present(c.hull)) continue;
        std::vector<hsize_t> start, count;
        store.slab(var, c, start, count);
        std::vector<double> values(store.slab_size(var, c.hull));
        h5::read_slab(var.dataset(c.hull), H5T_NATIVE_DOUBLE, start, count, values.data(),
                      {store.path(), var.path(c.hull)});
        for (double x : values) {
          if (!std::isnan(x)) {
            written[i][key] = 1;
            break;
          }
        }
      }
    }
    store.close_datasets();  // commits open them in their own order (open_for)
  }

  // Opens the datasets that a commit of hull `hull` writes, unless they are open and fresh. Between
  // commits every chunk is flushed, so closing datasets here writes nothing.
  void open_for(std::size_t hull) {
    const auto it = std::find(open_hulls.begin(), open_hulls.end(), hull);
    const bool open = it != open_hulls.end();
    if (open) open_hulls.erase(it);
    open_hulls.insert(open_hulls.begin(), hull);
    if (open && commits_since_opening < kCommitsPerOpening) return;
    if (open_hulls.size() > kOpenHullGroups) open_hulls.pop_back();
    std::vector<std::size_t> ascending = open_hulls;
    std::sort(ascending.begin(), ascending.end());
    store.open_datasets(ascending);
    commits_since_opening = 0;
  }

  // Appends this resume's record to the history, once, before the first change to the store.
  void record_resume() {
    if (!record || record_written) return;
    history.push_back(format_record(*record));
    write_history(store.file(), store.path(), history);
    store.flush();
    record_written = true;
  }

  void commit(std::size_t hull_index, const engine::ConditionResult& r) {
    const StoreSpec& spec = store.spec();
    const engine::ConditionGrid g = spec.grid();
    const std::string& file = store.path();
    const std::string id_text = "condition " + std::to_string(r.condition_id);
    if (r.condition_id >= g.size()) {
      throw StoreError(file, "",
                       id_text + " is outside the store's " + std::to_string(g.size()) + " conditions");
    }
    const engine::ConditionIndex c = g.index(r.condition_id);
    if (c.hull != hull_index) {
      throw StoreError(file, "",
                       id_text + " belongs to hull " + std::to_string(c.hull) + ", not to hull " +
                           std::to_string(hull_index));
    }
    if (!same_axis_value(r.condition.heading_deg, spec.headings_deg[c.heading]) ||
        !same_axis_value(r.condition.froude_number, spec.froude_numbers[c.froude]) ||
        !same_axis_value(r.condition.wave_steepness, spec.wave_steepness[c.steepness])) {
      throw StoreError(file, "", id_text + " has heading/Fn/steepness that do not match the store's axes");
    }
    if (done[r.condition_id]) throw StoreError(file, "/done", id_text + " is already committed");

    // Gather and check every slab before touching the file.
    struct Pending {
      std::size_t variable;
      std::vector<double> values;
      std::string text;
    };
    std::vector<Pending> pending;
    for (std::size_t i = 0; i < store.variables().size(); ++i) {
      const auto& var = store.variables()[i];
      const VariableDescriptor& v = *var.descriptor;
      if (!var.present(c.hull)) continue;  // a hull without [[points]] stores no point variables
      Pending p{i, {}, {}};
      if (v.type == h5::ElementType::text) {
        p.text = v.text ? v.text(r) : std::string();
        pending.push_back(std::move(p));
        continue;
      }
      p.values = v.values(r);
      const std::size_t expected = store.slab_size(var, c.hull);
      if (v.scope != Scope::condition) {
        // Written once, from the first condition that carries data.
        if (p.values.empty() || written[i][scope_key(v, c)]) continue;
      }
      if (p.values.empty()) p.values.assign(expected, v.fill);
      if (p.values.size() != expected) {
        throw StoreError(file, var.path(c.hull),
                         id_text + ": " + std::to_string(p.values.size()) +
                             " values, but the variable holds " + std::to_string(expected) +
                             " per condition");
      }
      pending.push_back(std::move(p));
    }

    touched_file = true;
    record_resume();
    open_for(c.hull);
    for (const Pending& p : pending) {
      const auto& var = store.variables()[p.variable];
      std::vector<hsize_t> start, count;
      store.slab(var, c, start, count);
      const h5::Where w{file, var.path(c.hull)};
      if (var.descriptor->type == h5::ElementType::text) {
        h5::write_string_slab(var.dataset(c.hull), start, count, {p.text}, w);
      } else {
        h5::write_slab(var.dataset(c.hull), H5T_NATIVE_DOUBLE, start, count, p.values.data(), w);
      }
    }
    store.flush();
    const std::uint8_t one = 1;
    h5::write_slab(store.done_dataset(), H5T_NATIVE_UINT8, {c.hull, c.heading, c.froude, c.steepness},
                   {1, 1, 1, 1}, &one, {file, "/done"});
    store.flush();
    done[r.condition_id] = 1;
    status[r.condition_id] = static_cast<std::int8_t>(r.status);
    if (record) committed.push_back(r.condition_id);
    for (const Pending& p : pending) {
      const VariableDescriptor& v = *store.variables()[p.variable].descriptor;
      if (v.scope != Scope::condition) written[p.variable][scope_key(v, c)] = 1;
    }
    ++commits_since_opening;
    dirty_since_fsync = true;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_fsync >= options.fsync_interval) {
      store.fsync();
      last_fsync = now;
      dirty_since_fsync = false;
    }
  }
};

bool holds_no_store(const std::string& path) { return detail::holds_no_store(path); }

StoreWriter::StoreWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
StoreWriter::StoreWriter(StoreWriter&&) noexcept = default;
StoreWriter& StoreWriter::operator=(StoreWriter&&) noexcept = default;

StoreWriter::~StoreWriter() {
  if (!impl_) return;
  try {
    close();
  } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw; close() reports
  }
}

StoreWriter StoreWriter::create(const std::string& path, const StoreSpec& spec, bool overwrite,
                                WriterOptions options) {
  auto impl = std::make_unique<Impl>(detail::OpenStore::create(path, spec, overwrite), options);
  impl->load_state();
  impl->store.publish();  // fsync, then the rename into place
  return StoreWriter(std::move(impl));
}

StoreWriter StoreWriter::resume(const std::string& path, const ResumeExpectation& expected,
                                WriterOptions options) {
  auto impl = std::make_unique<Impl>(
      detail::OpenStore::open(path, detail::Access::read_write, detail::kResumeAdvice), options);
  const StoreSpec& spec = impl->store.spec();
  const ResumeDifferences differences = resume_differences(spec, expected);
  const std::string refusal = resume_refusal(differences, expected.force);
  if (!refusal.empty()) throw StoreError(path, "/", refusal);
  const std::vector<std::string>& mismatches = differences.inputs;
  impl->forced = mismatches;
  if (!expected.seasweep_version.empty() && expected.seasweep_version != spec.seasweep_version) {
    impl->warnings.push_back(
        "the store was written by SeaSweep " + spec.seasweep_version + " and is resumed by " +
        expected.seasweep_version +
        ": its conditions will mix results of both versions (recorded in the store's history)");
  }
  impl->load_state();
  // The record goes in before this writer's first change to the store, so a resume that is
  // killed still leaves its trace (computed=unknown); close() fills in what it committed. A
  // resume that changes nothing (refused by its caller, or with nothing pending) leaves none.
  ResumeRecord record;
  record.time = utc_now();
  record.seasweep_version = expected.seasweep_version.empty() ? "unknown" : expected.seasweep_version;
  record.force = !mismatches.empty();
  record.config_sha256 = expected.config_sha256.empty() ? spec.config_sha256 : expected.config_sha256;
  impl->history = read_history(impl->store.file(), path);
  impl->record = record;
  return StoreWriter(std::move(impl));
}

void StoreWriter::write(std::size_t hull_index, const engine::ConditionResult& result) {
  h5::silence_error_printing();  // this thread's HDF5 error printing (the sweep's writer thread)
  Impl& m = *impl_;
  if (m.closed) throw StoreError(m.store.path(), "", "the store writer is closed");
  if (!m.failure.empty()) {
    throw StoreError(m.store.path(), "",
                     "an earlier write failed, so the store accepts no more (" + m.failure +
                         "); fix the cause and rerun with --resume");
  }
  m.touched_file = false;
  try {
    m.commit(hull_index, result);
  } catch (const StoreError& e) {
    // A rejected result (wrong sizes or id) did not touch the file; a failure after the first
    // write leaves the file in an unknown state, so the writer takes no more.
    if (m.touched_file) m.failure = e.what();
    throw;
  }
}

void StoreWriter::add_hull_table(std::size_t hull_index, const HullTable& table) {
  h5::silence_error_printing();
  Impl& m = *impl_;
  if (m.closed) throw StoreError(m.store.path(), "", "the store writer is closed");
  m.record_resume();
  detail::create_hull_table(m.store, hull_index, table);
  m.store.flush();
  // The spec records that the hull has the table, not its values (they are in the file): a sweep
  // of many hulls would otherwise hold every hull's table in memory (issue #17).
  HullTable kept = table;
  for (NamedArray& a : kept.arrays) std::vector<double>().swap(a.values);
  m.store.mutable_spec().hulls[hull_index].tables.push_back(std::move(kept));
}

void StoreWriter::hull_prepared(std::size_t hull_index, const engine::PreparedHull& hull) {
  for (const HullTable& t : spec().hulls.at(hull_index).tables) {
    if (t.group == kSectionsTable) return;
  }
  add_hull_table(hull_index, sections_table(hull));
}

const StoreSpec& StoreWriter::spec() const { return impl_->store.spec(); }
engine::ConditionGrid StoreWriter::grid() const { return impl_->store.spec().grid(); }
const std::vector<std::uint8_t>& StoreWriter::done() const { return impl_->done; }
const std::vector<std::int8_t>& StoreWriter::status() const { return impl_->status; }
const std::vector<std::string>& StoreWriter::forced_mismatches() const { return impl_->forced; }
const std::vector<std::string>& StoreWriter::warnings() const { return impl_->warnings; }
const std::string& StoreWriter::path() const { return impl_->store.path(); }

std::vector<std::size_t> StoreWriter::pending() const {
  std::vector<std::size_t> ids;
  for (std::size_t id = 0; id < impl_->done.size(); ++id)
    if (!impl_->done[id]) ids.push_back(id);
  return ids;
}

void StoreWriter::close() {
  if (!impl_ || impl_->closed) return;
  h5::silence_error_printing();
  Impl& m = *impl_;
  m.closed = true;
  if (m.failure.empty()) {
    if (m.record_written) {
      m.record->computed = m.committed.size();
      std::vector<std::size_t> ids = m.committed;
      std::sort(ids.begin(), ids.end());
      m.record->conditions = id_ranges(ids);
      m.history.back() = format_record(*m.record);
      write_history(m.store.file(), m.store.path(), m.history);
    }
    m.store.flush();
    m.store.fsync();
  }
  m.store.close();
}

}  // namespace seasweep::io
