#pragma once
// The store's layout (docs/store-schema.md): what a store holds, and
// the table of per-condition variables. A new per-condition output is one more entry in
// condition_variables(); the writer, the reader, resume and merge all work from that table.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "engine/hull/hull.hpp"
#include "engine/hull/hydrostatics.hpp"
#include "engine/strip/condition_result.hpp"
#include "engine/sweep/condition_grid.hpp"
#include "io/store/hdf5.hpp"

namespace seasweep::io {

// Bumped whenever a name, a dimension or a meaning changes (additions keep the version).
// 2: `load` renamed `sectional_load`; each hull group holds its own copies of the root axes.
inline constexpr std::int64_t kStoreSchemaVersion = 2;
// The oldest schema_version that readers (reader, inspect, export, merge) still accept, one version
// back; resume and operability write only stores of kStoreSchemaVersion (docs/store-schema.md).
inline constexpr std::int64_t kOldestReadableSchemaVersion = 1;
// Chunks stay at or below this size (docs/store-schema.md); a larger per-condition slab is split along its
// first non-condition dimension, so a condition still never shares a chunk with another.
inline constexpr std::size_t kMaxChunkBytes = 1u << 20;
// Chunks smaller than this are stored without filters: deflate cannot shrink a few bytes.
inline constexpr std::size_t kMinFilteredChunkBytes = 64;
inline constexpr int kDeflateLevel = 4;

// A scalar hull attribute with its units ("1" for a ratio, "" for none).
struct NumericAttribute {
  std::string name;
  double value = 0.0;
  std::string units;
};

// A named array of a per-hull table (e.g. the 2-D section coefficients): values in row-major
// order over `dims`, which name dimensions of the table, of the hull group or of the root.
struct NamedArray {
  std::string name;
  std::vector<std::string> dims;
  std::string units;
  std::string long_name;
  std::vector<double> values;
};
// A dimension of a per-hull table; `values` empty makes it a dimension without a coordinate.
struct NamedDimension {
  std::string name;
  std::size_t length = 0;
  std::vector<double> values;
  std::string units;
  std::string long_name;
};
// A subgroup of /hulls/<name>/ such as `sections` or `coefficients`.
struct HullTable {
  std::string group;
  std::vector<NamedDimension> dims;
  std::vector<NamedArray> arrays;
};

struct HullInfo {
  std::string name;  // the `hull` coordinate value; the group name is group_name(name)
  std::string title;
  std::string input_file;
  std::string input_sha256;
  std::vector<NumericAttribute>
      attributes;                 // Lpp, beam, draft, displacement, LCB, GM, ... (hull_attributes())
  std::vector<double> station_x;  // m
  std::vector<double> cut_x;      // m; one per load cut (required when loads are stored)
  std::vector<double> pressure_point_x, pressure_point_y, pressure_point_z;  // m (required with pressures)
  // The hull's [[points]] (engine::PreparedHull::points), program frame (m), and their roles
  // ("motion", "relative" or "motion relative"); empty: the hull stores no point variables.
  std::vector<std::string> point_name, point_roles;
  std::vector<double> point_x, point_y, point_z;
  std::vector<HullTable> tables;  // written at creation
  friend bool operator==(const HullInfo&, const HullInfo&) = default;
};
inline bool operator==(const NumericAttribute& a, const NumericAttribute& b) {
  return a.name == b.name && a.units == b.units &&
         (a.value == b.value || (a.value != a.value && b.value != b.value));
}
inline bool operator==(const NamedArray& a, const NamedArray& b) {
  return a.name == b.name && a.dims == b.dims && a.units == b.units && a.long_name == b.long_name &&
         a.values == b.values;
}
inline bool operator==(const NamedDimension& a, const NamedDimension& b) {
  return a.name == b.name && a.length == b.length && a.values == b.values && a.units == b.units &&
         a.long_name == b.long_name;
}
inline bool operator==(const HullTable& a, const HullTable& b) {
  return a.group == b.group && a.dims == b.dims && a.arrays == b.arrays;
}

// Everything a store is created from. Axes are in sweep order and define the condition ids
// (engine::ConditionGrid over hulls x headings x Froude numbers x steepnesses).
struct StoreSpec {
  std::string config_text;
  std::string config_sha256;
  std::string seasweep_version;
  double gravity = engine::kStandardGravity;        // m s-2
  double water_density = engine::kSeawaterDensity;  // kg m-3
  std::vector<double> headings_deg;
  std::vector<double> froude_numbers;
  std::vector<double> wave_steepness;  // lambda/H
  std::vector<double> wavelength_ratios;
  // The sweep config's speeds and wavelengths as the user gave them, beside the canonical axes:
  // root attributes named by their config key (speeds_kn, ..., docs/store-schema.md).
  std::vector<std::pair<std::string, std::vector<double>>> user_axes;
  std::vector<HullInfo> hulls;
  bool loads = false;
  bool pressures = false;
  bool coefficients = false;  // added_mass, damping, excitation, restoring, mass_matrix per hull
  // The shard this store computes (root attributes shard_index, 1-based, and shard_count);
  // shard_count 0: the whole matrix. Merge ignores it: shards differ in it by design.
  std::size_t shard_index = 0;  // 0-based
  std::size_t shard_count = 0;

  engine::ConditionGrid grid() const {
    return {hulls.size(), headings_deg.size(), froude_numbers.size(), wave_steepness.size()};
  }
  friend bool operator==(const StoreSpec&, const StoreSpec&) = default;
};

// Hull attributes from the model: title-less numbers (Lpp, beam, draft, displacement, LCB, GM, ...),
// and the model switches as 0/1 flags named model_<switch> (docs/store-schema.md).
std::vector<NumericAttribute> hull_attributes(const engine::Hull& hull, const engine::Hydrostatics& hs,
                                              const engine::ModelOptions& model = {});

// A hull's store entry from its model: hull_attributes(), station_x and cut_x in the store's
// frame (x aft of the origin, which lies below the CG: x = x_from_fp - hs.origin_from_fp).
// Pressure points and tables are left for the caller.
HullInfo make_hull_info(const std::string& name, const std::string& title, const std::string& input_file,
                        const std::string& input_sha256, const engine::Hull& hull,
                        const engine::Hydrostatics& hs, const engine::ModelOptions& model = {});

// The HDF5/netCDF group name of a hull: characters other than [A-Za-z0-9_.+-] become '_', and a
// leading character other than a letter, digit or '_' is prefixed with '_'.
std::string group_name(const std::string& hull_name);
// The HDF5 path of a hull's group, "/hulls/<group_name>", and of an object in it.
std::string hull_group_path(const std::string& hull_name);
std::string hull_group_path(const std::string& hull_name, const std::string& object);

// "condition 7 (hull 'wigley_I', heading 135, Fn 0.2, steepness 100)", for messages.
std::string condition_label(const StoreSpec& spec, std::size_t condition_id);

// Throws StoreError(file, "", ...) listing every problem (empty axes, missing cut positions, ...).
void validate_spec(const StoreSpec& spec, const std::string& file);

// ---- the table of per-condition variables ----

enum class Placement { root, hull_group };  // root: leading `hull` dimension; hull_group: /hulls/<name>/
// Which part of the condition index keys the data: a whole condition, or a (hull, heading,
// Froude number) triple (written from the first condition of it that arrives), or a hull.
enum class Scope { condition, hull_heading_froude, hull };

struct VariableDescriptor {
  std::string name;
  Placement placement = Placement::root;
  Scope scope = Scope::condition;
  std::vector<std::string> trailing_dims;  // after the scope's dimensions
  h5::ElementType type = h5::ElementType::f64;
  double fill = 0.0;  // NaN for floating point; ignored for text (fill "")
  std::string units;  // empty: no units attribute (flags, text)
  std::string long_name;
  std::vector<std::pair<std::string, std::string>> text_attributes;  // e.g. flag_meanings
  std::vector<double> flag_values;                // written as `flag_values` when not empty
  std::function<bool(const StoreSpec&)> enabled;  // null: always stored
  // Row-major values over trailing_dims; empty means "no data" (written as fill). Text variables
  // use `text` instead (scalar per condition).
  std::function<std::vector<double>(const engine::ConditionResult&)> values;
  std::function<std::string(const engine::ConditionResult&)> text;

  bool is_enabled(const StoreSpec& spec) const { return !enabled || enabled(spec); }
};

// The per-condition variables, in creation order. `done` is not listed: it is the commit marker.
const std::vector<VariableDescriptor>& condition_variables();

// The name a variable has in a store of `schema_version` (kOldestReadableSchemaVersion or later):
// its own name, or the one it had before a rename ("load" for `sectional_load` in version 1).
std::string stored_name(const VariableDescriptor& v, std::int64_t schema_version);

// Whether a store of `schema_version` has the variable at all: the point outputs and the added
// resistance came with version 2, so a version-1 store is read without them.
bool stored_in_version(const VariableDescriptor& v, std::int64_t schema_version);

// The root axes that each hull group repeats as its own coordinates (schema_version 2), so that
// `xarray.open_dataset(store, group="hulls/<name>")` can select on them.
std::vector<std::string> hull_group_axes(const StoreSpec& spec);

// The dimensions a descriptor's scope contributes, by placement.
std::vector<std::string> scope_dims(const VariableDescriptor& v);
// The one rule from a condition to its slab: the indices of condition `c` along scope_dims(v)
// (hull for a root variable, then heading and Froude number, then steepness, as the scope has them).
std::vector<hsize_t> slab_of(const VariableDescriptor& v, const engine::ConditionIndex& c);
// The slab a condition shares with the others of its scope, as one number: the condition id, the
// (hull, heading, Froude number) triple or the hull (writer and merge write such a slab once).
std::size_t scope_key(const VariableDescriptor& v, const engine::ConditionGrid& g,
                      const engine::ConditionIndex& c);
// The CF flag_values and flag_meanings of the `status` variable: every engine::ConditionStatus,
// ascending, named by engine::status_name.
std::vector<double> status_flag_values();
std::string status_flag_meanings();
// The full dimension names (scope dims then trailing dims).
std::vector<std::string> full_dims(const VariableDescriptor& v);

// The length of a named dimension for a spec (hull-local ones for the given hull).
std::size_t dimension_length(const StoreSpec& spec, const std::string& dim, std::size_t hull_index);

// Whether hull `hull` holds a dataset of the enabled variable `v`: a hull-group variable is left out
// for a hull where one of its dimensions is empty (a hull without [[points]] has no point_motion).
bool stored_for_hull(const StoreSpec& spec, const VariableDescriptor& v, std::size_t hull);

// Chunk shape for a variable whose first `fixed_leading` dims are chunked 1 and the rest full,
// reduced so that the chunk stays at or below kMaxChunkBytes.
std::vector<hsize_t> chunk_shape(const std::vector<hsize_t>& dims, std::size_t fixed_leading,
                                 std::size_t element_bytes);

// Names used in the file.
namespace names {
inline constexpr const char* kHullsGroup = "hulls";
inline constexpr const char* kDone = "done";
inline constexpr const char* kForwardSpeed = "forward_speed";
inline constexpr const char* kSchemaVersion = "schema_version";
inline constexpr const char* kConfigSha256 = "config_sha256";
inline constexpr const char* kInputSha256 = "input_sha256";
inline constexpr const char* kShardIndex = "shard_index";  // 1-based, as --shard K/N
inline constexpr const char* kShardCount = "shard_count";
}  // namespace names

}  // namespace seasweep::io
