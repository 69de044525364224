#pragma once
// An open store file: creates the whole layout up front or opens and checks an existing one, and
// maps a condition to the hyperslab of each per-condition variable. Used by the writer, the
// reader and merge; not an interface for the rest of the program (use writer.hpp, reader.hpp).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "io/store/hdf5.hpp"
#include "io/store/schema.hpp"

namespace seasweep::io::detail {

enum class Access { read_only, read_write };

// A hull table is written under its name plus this suffix and renamed when complete (create_hull_table).
inline constexpr const char* kPartialTableSuffix = ".partial";

// Recovery advice appended to open failures.
inline constexpr const char* kResumeAdvice =
    "the store cannot be resumed; rerun with --overwrite instead of --resume to replace it with a new store "
    "(its committed conditions are lost), or move it aside first to keep it";
inline constexpr const char* kReadAdvice =
    "the file is not a complete SeaSweep store (truncated, damaged or another kind of file); rerun the sweep "
    "to recreate it";
// What create() says when the file exists and overwrite is false (a sweep, a run).
inline constexpr const char* kExistsAdvice =
    "the store already exists; use --resume to continue it, --overwrite to replace it, or delete it first";

class OpenStore {
 public:
  // A per-condition variable. Its datasets open when first used and stay open until
  // close_datasets(): a store of many hulls never holds every hull group's datasets at once (issue #17).
  struct Variable {
    const VariableDescriptor* descriptor = nullptr;
    std::vector<std::string> paths;  // HDF5 path of each dataset (root: one; hull_group: one per hull)

    const std::string& path(std::size_t hull) const { return paths[slot(hull)]; }
    // Whether hull `hull` has this variable (stored_for_hull: not a hull without [[points]]).
    bool present(std::size_t hull) const { return !path(hull).empty(); }
    // The hull's dataset, opened now if it is not open.
    hid_t dataset(std::size_t hull) const;

   private:
    friend class OpenStore;
    std::size_t slot(std::size_t hull) const { return descriptor->placement == Placement::root ? 0 : hull; }
    hid_t file = H5I_INVALID_HID;
    std::string store;                       // the file's name, for messages
    mutable std::vector<h5::Dataset> open_;  // per path; invalid while closed
  };

  // Creates the store with every group, dimension, variable and attribute (NaN / 0 filled), under
  // a temporary name beside `path` (store_file.hpp); publish() moves it to `path`, and a store
  // destroyed unpublished is removed. `overwrite` false refuses an existing file with
  // `exists_advice`. `virtual_sources` (merge only): per condition id, the source file whose slab a
  // virtual dataset maps, instead of chunked storage.
  static OpenStore create(const std::string& path, const StoreSpec& spec, bool overwrite,
                          const std::vector<std::string>* virtual_sources = nullptr,
                          const std::string& exists_advice = kExistsAdvice);
  // Opens and checks an existing store; failures are StoreErrors ending with `advice`.
  static OpenStore open(const std::string& path, Access access, const std::string& advice);

  OpenStore(OpenStore&&) noexcept = default;
  OpenStore& operator=(OpenStore&&) noexcept = default;
  ~OpenStore() = default;  // handles close themselves (errors ignored); call close() to check

  // fsyncs a created store and renames it from its temporary name to its path, refusing to
  // replace a file that another process holds. A no-op for an opened or published store.
  void publish();

  const StoreSpec& spec() const { return spec_; }
  // The store's schema_version: kStoreSchemaVersion for a created one, possibly older when opened
  // read-only (variables() then map to the old names, stored_name()).
  std::int64_t schema_version() const { return schema_version_; }
  StoreSpec& mutable_spec() { return spec_; }
  const std::string& path() const { return path_; }
  hid_t file() const { return file_.get(); }
  const std::vector<Variable>& variables() const { return variables_; }
  hid_t done_dataset() const { return done_.get(); }

  // Start and count of the slab of variable `v` that belongs to condition `c`.
  void slab(const Variable& v, const engine::ConditionIndex& c, std::vector<hsize_t>& start,
            std::vector<hsize_t>& count) const;
  std::size_t slab_size(const Variable& v, std::size_t hull) const;

  // Closes every open dataset of variables() (they reopen when next used). The caller flushes
  // first: a close writes what the dataset's chunk cache still holds.
  void close_datasets() const;
  // Closes every open dataset of variables(), then opens the root's and those of `hulls`
  // (ascending) variable by variable in table order, the order in which a flush writes their
  // chunks: a writer that opens them so lays out its chunks as one that keeps every dataset open.
  void open_datasets(const std::vector<std::size_t>& hulls) const;

  std::vector<std::uint8_t> read_done() const;  // in condition-id order
  std::vector<std::int8_t> read_status() const;

  void flush() const;  // H5Fflush (to the OS)
  void fsync() const;  // fsync(2) of the file descriptor (to the disk)
  void close();        // closes every handle; throws on failure

 private:
  OpenStore() = default;
  void open_variables();

  // The temporary file of an unpublished store, removed on destruction (after the file closes).
  class Temporary {
   public:
    Temporary() = default;
    explicit Temporary(std::string path) : path_(std::move(path)) {}
    Temporary(Temporary&& o) noexcept : path_(std::exchange(o.path_, {})) {}
    Temporary& operator=(Temporary&& o) noexcept {
      if (this != &o) {
        discard();
        path_ = std::exchange(o.path_, {});
      }
      return *this;
    }
    ~Temporary() { discard(); }
    const std::string& path() const { return path_; }
    void release() { path_.clear(); }

   private:
    void discard() noexcept;
    std::string path_;
  };

  std::string path_;
  StoreSpec spec_;
  std::int64_t schema_version_ = kStoreSchemaVersion;
  bool overwrite_ = false;
  std::string exists_advice_;
  Temporary temporary_;  // before file_: destroyed after it
  h5::File file_;
  h5::Dataset done_;
  std::vector<Variable> variables_;
};

// Creates /hulls/<name>/<table.group>/ in an open store (a per-hull table added after creation).
void create_hull_table(const OpenStore& store, std::size_t hull_index, const HullTable& table);

// Reads the spec a store of `schema_version` was created from (axes, hulls, attributes, tables).
StoreSpec read_spec(hid_t file, const std::string& path, std::int64_t schema_version);

}  // namespace seasweep::io::detail
