#include "io/store/merge.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/store/layout.hpp"

namespace seasweep::io {
namespace {

constexpr std::size_t kMaxListed = 50;  // conditions listed in a merge error before "... and N more"

constexpr const char* kOutputExistsAdvice =
    "the merge output already exists; use --overwrite to replace it, or delete it first";

constexpr const char* kShardAdvice =
    "the shard is not a complete SeaSweep store (truncated or damaged); rerun that shard";

std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// The spec as merge compares it: without its hull tables (a shard that built no section table
// for a hull, having none of its conditions or stopping first, comes from the same sweep), its
// shard (the one thing shards differ in) and the hulls' input paths (stored as given, relative to
// the working directory: shards run from different folders name one file differently; the
// content hash input_sha256 identifies it).
StoreSpec comparable(StoreSpec s) {
  s.shard_index = s.shard_count = 0;
  for (HullInfo& h : s.hulls) {
    h.tables.clear();
    h.input_file.clear();
  }
  return s;
}

std::string number_list(const std::vector<double>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size() && i < 8; ++i) s += (i ? ", " : "") + format_number(v[i]);
  if (v.size() > 8) s += ", ... (" + std::to_string(v.size()) + " values)";
  return "[" + s + "]";
}

// What differs between two hulls of the same name, field by field.
std::vector<std::string> hull_differences(const HullInfo& a, const HullInfo& b) {
  std::vector<std::string> d;
  if (a.title != b.title) d.push_back("title '" + a.title + "' vs '" + b.title + "'");
  auto vector_field = [&](const char* name, const std::vector<double>& x, const std::vector<double>& y) {
    if (x != y) d.push_back(std::string(name) + " " + number_list(x) + " vs " + number_list(y));
  };
  vector_field("station_x", a.station_x, b.station_x);
  vector_field("cut_x", a.cut_x, b.cut_x);
  vector_field("pressure_point_x", a.pressure_point_x, b.pressure_point_x);
  vector_field("pressure_point_y", a.pressure_point_y, b.pressure_point_y);
  vector_field("pressure_point_z", a.pressure_point_z, b.pressure_point_z);
  vector_field("point_x", a.point_x, b.point_x);
  vector_field("point_y", a.point_y, b.point_y);
  vector_field("point_z", a.point_z, b.point_z);
  if (a.point_name != b.point_name || a.point_roles != b.point_roles) d.push_back("point names or roles");
  for (const NumericAttribute& x : a.attributes) {
    auto y = std::find_if(b.attributes.begin(), b.attributes.end(),
                          [&](const NumericAttribute& n) { return n.name == x.name; });
    if (y == b.attributes.end()) {
      d.push_back("attribute " + x.name + " only in the first");
    } else if (!(x == *y)) {
      d.push_back("attribute " + x.name + " " + format_number(x.value) + " " + x.units + " vs " +
                  format_number(y->value) + " " + y->units);
    }
  }
  for (const NumericAttribute& y : b.attributes) {
    if (std::none_of(a.attributes.begin(), a.attributes.end(),
                     [&](const NumericAttribute& n) { return n.name == y.name; }))
      d.push_back("attribute " + y.name + " only in the second");
  }
  return d;
}

// The tables of every hull, each from the first shard that has it; a table that differs between
// shards is an error.
void merge_tables(const std::vector<detail::OpenStore>& stores, const std::vector<std::string>& shards,
                  StoreSpec& merged, std::vector<std::string>& mismatch) {
  for (std::size_t h = 0; h < merged.hulls.size(); ++h) {
    std::vector<HullTable>& tables = merged.hulls[h].tables;
    std::vector<std::size_t> source(tables.size(), 0);
    for (std::size_t s = 1; s < stores.size(); ++s) {
      for (const HullTable& t : stores[s].spec().hulls[h].tables) {
        auto it = std::find_if(tables.begin(), tables.end(),
                               [&](const HullTable& m) { return m.group == t.group; });
        if (it == tables.end()) {
          tables.push_back(t);
          source.push_back(s);
        } else if (!(*it == t)) {
          mismatch.push_back(shards[s] + " differs from " + shards[source[it - tables.begin()]] + ": hull '" +
                             merged.hulls[h].name + "' table '" + t.group + "'");
        }
      }
    }
  }
}

// What differs between two shard specs, or empty.
std::vector<std::string> differences(const StoreSpec& a_in, const StoreSpec& b_in) {
  const StoreSpec a = comparable(a_in), b = comparable(b_in);
  std::vector<std::string> d;
  if (a.config_sha256 != b.config_sha256)
    d.push_back("config_sha256 " + a.config_sha256 + " vs " + b.config_sha256);
  auto axis = [&](const char* name, const std::vector<double>& x, const std::vector<double>& y) {
    if (x != y) d.push_back(std::string(name) + " axis " + number_list(x) + " vs " + number_list(y));
  };
  axis("heading", a.headings_deg, b.headings_deg);
  axis("froude_number", a.froude_numbers, b.froude_numbers);
  axis("wave_steepness", a.wave_steepness, b.wave_steepness);
  axis("wavelength_ratio", a.wavelength_ratios, b.wavelength_ratios);
  if (a.loads != b.loads || a.pressures != b.pressures || a.coefficients != b.coefficients)
    d.push_back("stored outputs (load/pressure/coefficients)");
  if (a.hulls.size() != b.hulls.size()) {
    d.push_back("number of hulls " + std::to_string(a.hulls.size()) + " vs " +
                std::to_string(b.hulls.size()));
  } else {
    for (std::size_t h = 0; h < a.hulls.size(); ++h) {
      const HullInfo &x = a.hulls[h], &y = b.hulls[h];
      if (x.name != y.name) {
        d.push_back("hull " + std::to_string(h) + " name '" + x.name + "' vs '" + y.name + "'");
      } else if (x.input_sha256 != y.input_sha256) {
        d.push_back("hull '" + x.name + "' input_sha256 " + x.input_sha256 + " (" + a_in.hulls[h].input_file +
                    ") vs " + y.input_sha256 + " (" + b_in.hulls[h].input_file + ")");
      } else {
        for (const std::string& f : hull_differences(x, y)) d.push_back("hull '" + x.name + "' " + f);
      }
    }
  }
  if (a.config_text != b.config_text) d.push_back("config text");
  if (a.seasweep_version != b.seasweep_version)
    d.push_back("seasweep_version " + a.seasweep_version + " vs " + b.seasweep_version);
  if (a.gravity != b.gravity)
    d.push_back("gravity " + format_number(a.gravity) + " vs " + format_number(b.gravity));
  if (a.water_density != b.water_density)
    d.push_back("water_density " + format_number(a.water_density) + " vs " + format_number(b.water_density));
  if (d.empty() && !(a == b)) d.push_back("store layout");
  return d;
}

std::string list(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t i = 0; i < items.size() && i < kMaxListed; ++i) s += "\n  " + items[i];
  if (items.size() > kMaxListed) s += "\n  ... and " + std::to_string(items.size() - kMaxListed) + " more";
  return s;
}

void copy_condition(const detail::OpenStore& from, const detail::OpenStore& to, std::size_t vi,
                    const engine::ConditionIndex& c) {
  const auto& src = from.variables()[vi];
  const auto& dst = to.variables()[vi];
  std::vector<hsize_t> start, count;
  from.slab(src, c, start, count);
  if (src.descriptor->type == h5::ElementType::text) {
    const auto text =
        h5::read_string_slab(src.dataset(c.hull), start, count, {from.path(), src.path(c.hull)});
    h5::write_string_slab(dst.dataset(c.hull), start, count, text, {to.path(), dst.path(c.hull)});
    return;
  }
  std::vector<double> values(from.slab_size(src, c.hull));
  h5::read_slab(src.dataset(c.hull), H5T_NATIVE_DOUBLE, start, count, values.data(),
                {from.path(), src.path(c.hull)});
  h5::write_slab(dst.dataset(c.hull), H5T_NATIVE_DOUBLE, start, count, values.data(),
                 {to.path(), dst.path(c.hull)});
}

bool slab_has_data(const detail::OpenStore& from, std::size_t vi, const engine::ConditionIndex& c) {
  const auto& src = from.variables()[vi];
  std::vector<hsize_t> start, count;
  from.slab(src, c, start, count);
  std::vector<double> values(from.slab_size(src, c.hull));
  h5::read_slab(src.dataset(c.hull), H5T_NATIVE_DOUBLE, start, count, values.data(),
                {from.path(), src.path(c.hull)});
  for (double x : values)
    if (!std::isnan(x)) return true;
  return false;
}

// Copies every condition's slabs from the shard that has it, flushes, then sets every done flag.
void copy_all(const std::vector<detail::OpenStore>& stores, const std::vector<std::size_t>& owner,
              detail::OpenStore& merged) {
  const engine::ConditionGrid grid = merged.spec().grid();
  const std::string& out = merged.path();
  const auto& vars = merged.variables();
  // Every dataset open from the start, in the order that lays out the chunks as they always were.
  std::vector<std::size_t> all_hulls(grid.hulls());
  for (std::size_t h = 0; h < all_hulls.size(); ++h) all_hulls[h] = h;
  merged.open_datasets(all_hulls);
  std::vector<std::vector<std::uint8_t>> written(vars.size());
  for (std::size_t vi = 0; vi < vars.size(); ++vi) {
    if (vars[vi].descriptor->scope != Scope::condition) written[vi].assign(grid.size(), 0);
  }
  for (std::size_t id = 0; id < grid.size(); ++id) {
    const engine::ConditionIndex c = grid.index(id);
    const detail::OpenStore& from = stores[owner[id]];
    for (std::size_t vi = 0; vi < vars.size(); ++vi) {
      const VariableDescriptor& v = *vars[vi].descriptor;
      // A shard of the previous schema_version lacks the outputs added since: the merged store keeps their
      // fill.
      if (!vars[vi].present(c.hull) || !from.variables()[vi].present(c.hull)) continue;
      if (v.scope != Scope::condition) {
        const std::size_t key = scope_key(v, grid, c);
        if (written[vi][key] || !slab_has_data(from, vi, c)) continue;
        written[vi][key] = 1;
      }
      copy_condition(from, merged, vi, c);
    }
  }
  merged.flush();
  const std::vector<std::uint8_t> all_done(grid.size(), 1);
  h5::write_slab(merged.done_dataset(), H5T_NATIVE_UINT8, {}, {}, all_done.data(), {out, "/done"});
  merged.publish();
  merged.close();
}

}  // namespace

MergeResult merge_stores(const std::vector<std::string>& shards, const std::string& out, MergeMode mode,
                         bool overwrite) {
  if (shards.empty()) throw StoreError(out, "", "merge needs at least one shard");
  std::vector<detail::OpenStore> stores;
  for (const std::string& s : shards) {
    std::error_code ec;
    if (std::filesystem::equivalent(s, out, ec) && !ec) {
      throw StoreError(out, "", "the output is also one of the shards");
    }
    stores.push_back(detail::OpenStore::open(s, detail::Access::read_only, kShardAdvice));
  }
  StoreSpec spec = stores[0].spec();
  spec.shard_index = spec.shard_count = 0;  // the merged store holds the whole matrix
  std::vector<std::string> mismatch;
  for (std::size_t i = 1; i < stores.size(); ++i) {
    for (const std::string& d : differences(spec, stores[i].spec())) {
      mismatch.push_back(shards[i] + " differs from " + shards[0] + ": " + d);
    }
  }
  if (mismatch.empty()) merge_tables(stores, shards, spec, mismatch);
  if (!mismatch.empty()) {
    throw StoreError(out, "", "the shards do not come from one sweep config:" + list(mismatch));
  }

  const engine::ConditionGrid grid = spec.grid();
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> owner(grid.size(), kNone);
  std::vector<std::string> duplicated, missing;
  for (std::size_t s = 0; s < stores.size(); ++s) {
    const std::vector<std::uint8_t> done = stores[s].read_done();
    for (std::size_t id = 0; id < done.size(); ++id) {
      if (!done[id]) continue;
      if (owner[id] != kNone) {
        duplicated.push_back(condition_label(spec, id) + " is done in " + shards[owner[id]] + " and in " +
                             shards[s]);
      } else {
        owner[id] = s;
      }
    }
  }
  for (std::size_t id = 0; id < grid.size(); ++id)
    if (owner[id] == kNone) missing.push_back(condition_label(spec, id) + " is done in no shard");
  if (!duplicated.empty() || !missing.empty()) {
    std::string message = "the shards do not cover every condition exactly once:";
    if (!missing.empty()) message += "\n missing (" + std::to_string(missing.size()) + "):" + list(missing);
    if (!duplicated.empty())
      message += "\n duplicated (" + std::to_string(duplicated.size()) + "):" + list(duplicated);
    throw StoreError(out, "", message);
  }

  MergeResult result;
  result.conditions = grid.size();
  result.conditions_per_shard.assign(stores.size(), 0);
  for (std::size_t id = 0; id < grid.size(); ++id) ++result.conditions_per_shard[owner[id]];

  if (mode == MergeMode::virtual_master) {
    // A master maps each variable to the same path in its shard; an older shard has other paths.
    for (std::size_t s = 0; s < stores.size(); ++s) {
      if (stores[s].schema_version() != kStoreSchemaVersion) {
        throw StoreError(out, "",
                         shards[s] + " has schema_version " + std::to_string(stores[s].schema_version()) +
                             ": a virtual master maps only shards of schema_version " +
                             std::to_string(kStoreSchemaVersion) +
                             "; merge without --virtual to convert them into a new store");
      }
    }
    // Paths relative to the master's directory (HDF5 looks for a relative source file there).
    const std::filesystem::path out_dir = std::filesystem::absolute(out).parent_path();
    std::vector<std::string> relative(stores.size());
    for (std::size_t s = 0; s < stores.size(); ++s) {
      relative[s] = std::filesystem::relative(std::filesystem::absolute(shards[s]), out_dir).string();
      if (relative[s].empty()) relative[s] = std::filesystem::absolute(shards[s]).string();
    }
    std::vector<std::string> sources(grid.size());
    for (std::size_t id = 0; id < grid.size(); ++id) sources[id] = relative[owner[id]];
    // Built under a temporary name (removed if anything fails) and renamed into place whole.
    detail::OpenStore master = detail::OpenStore::create(out, spec, overwrite, &sources, kOutputExistsAdvice);
    master.flush();
    master.publish();
    master.close();
    return result;
  }

  detail::OpenStore merged = detail::OpenStore::create(out, spec, overwrite, nullptr, kOutputExistsAdvice);
  copy_all(stores, owner, merged);
  return result;
}

}  // namespace seasweep::io
