#pragma once
// An open store file: creates the whole layout up front or opens and checks an existing one, and
// maps a condition to the hyperslab of each per-condition variable. Used by the writer, the
// reader and merge; not an interface for the rest of the program (use writer.hpp, reader.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "io/store/hdf5.hpp"
#include "io/store/schema.hpp"

namespace seasweep::io::detail {

enum class Access { read_only, read_write };

// A hull table is written under its name plus this suffix and renamed when complete (create_hull_table).
inline constexpr const char* kPartialTableSuffix = ".partial";

// Recovery advice appended to open failures.
inline constexpr const char* kResumeAdvice =
    "the store cannot be resumed; delete it and rerun the sweep, or rerun without --resume to start a new "
    "store";
inline constexpr const char* kReadAdvice =
    "the file is not a complete SeaSweep store (truncated, damaged or another kind of file); rerun the sweep "
    "to "
    "recreate it";

class OpenStore {
 public:
  struct Variable {
    const VariableDescriptor* descriptor = nullptr;
    std::vector<h5::Dataset> datasets;  // root: one; hull_group: one per hull
    std::vector<std::string> paths;     // HDF5 path of each dataset
    hid_t dataset(std::size_t hull) const {
      return descriptor->placement == Placement::root ? datasets[0].get() : datasets[hull].get();
    }
    const std::string& path(std::size_t hull) const {
      return descriptor->placement == Placement::root ? paths[0] : paths[hull];
    }
  };

  // Creates the file with every group, dimension, variable and attribute (NaN / 0 filled).
  // `overwrite` false refuses an existing file. `virtual_sources` (merge only): per condition id,
  // the source file whose slab a virtual dataset maps, instead of chunked storage.
  static OpenStore create(const std::string& path, const StoreSpec& spec, bool overwrite,
                          const std::vector<std::string>* virtual_sources = nullptr);
  // Opens and checks an existing store; failures are StoreErrors ending with `advice`.
  static OpenStore open(const std::string& path, Access access, const std::string& advice);

  OpenStore(OpenStore&&) noexcept = default;
  OpenStore& operator=(OpenStore&&) noexcept = default;
  ~OpenStore() = default;  // handles close themselves (errors ignored); call close() to check

  const StoreSpec& spec() const { return spec_; }
  StoreSpec& mutable_spec() { return spec_; }
  const std::string& path() const { return path_; }
  hid_t file() const { return file_.get(); }
  const std::vector<Variable>& variables() const { return variables_; }
  hid_t done_dataset() const { return done_.get(); }

  // Start and count of the slab of variable `v` that belongs to condition `c`.
  void slab(const Variable& v, const engine::ConditionIndex& c, std::vector<hsize_t>& start,
            std::vector<hsize_t>& count) const;
  std::size_t slab_size(const Variable& v, std::size_t hull) const;

  std::vector<std::uint8_t> read_done() const;  // in condition-id order
  std::vector<std::int8_t> read_status() const;

  void flush() const;  // H5Fflush (to the OS)
  void fsync() const;  // fsync(2) of the file descriptor (to the disk)
  void close();        // closes every handle; throws on failure

 private:
  OpenStore() = default;
  void open_variables();

  std::string path_;
  StoreSpec spec_;
  h5::File file_;
  h5::Dataset done_;
  std::vector<Variable> variables_;
};

// Creates /hulls/<name>/<table.group>/ in an open store (a per-hull table added after creation).
void create_hull_table(const OpenStore& store, std::size_t hull_index, const HullTable& table);

// Reads the spec a store was created from (axes, hulls, attributes, tables).
StoreSpec read_spec(hid_t file, const std::string& path);

}  // namespace seasweep::io::detail
