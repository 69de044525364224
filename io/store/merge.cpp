#include "io/store/merge.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/store/layout.hpp"

namespace seasweep::io {
namespace {

constexpr std::size_t kMaxListed = 50;  // conditions listed in a merge error before "... and N more"

constexpr const char* kShardAdvice =
    "the shard is not a complete SeaSweep store (truncated or damaged); rerun that shard";

std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string describe(const StoreSpec& spec, std::size_t id) {
  const engine::ConditionIndex c = spec.grid().index(id);
  return "condition " + std::to_string(id) + " (hull '" + spec.hulls[c.hull].name + "', heading " +
         format_number(spec.headings_deg[c.heading]) + ", Fn " +
         format_number(spec.froude_numbers[c.froude]) + ", steepness " +
         format_number(spec.wave_steepness[c.steepness]) + ")";
}

// The spec without its hull tables: a shard that built no section table for a hull (it had none
// of the hull's conditions, or stopped first) lacks that table but comes from the same sweep.
StoreSpec without_tables(StoreSpec s) {
  for (HullInfo& h : s.hulls) h.tables.clear();
  return s;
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
        auto it = std::find_if(tables.begin(), tables.end(), [&](const HullTable& m) { return m.group == t.group; });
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
  const StoreSpec a = without_tables(a_in), b = without_tables(b_in);
  std::vector<std::string> d;
  if (a.config_sha256 != b.config_sha256)
    d.push_back("config_sha256 " + a.config_sha256 + " vs " + b.config_sha256);
  if (a.headings_deg != b.headings_deg) d.push_back("heading axis");
  if (a.froude_numbers != b.froude_numbers) d.push_back("froude_number axis");
  if (a.wave_steepness != b.wave_steepness) d.push_back("wave_steepness axis");
  if (a.wavelength_ratios != b.wavelength_ratios) d.push_back("wavelength_ratio axis");
  if (a.loads != b.loads || a.pressures != b.pressures || a.coefficients != b.coefficients)
    d.push_back("stored outputs (load/pressure/coefficients)");
  if (a.hulls.size() != b.hulls.size()) {
    d.push_back("number of hulls");
  } else {
    for (std::size_t h = 0; h < a.hulls.size(); ++h) {
      if (a.hulls[h].name != b.hulls[h].name) {
        d.push_back("hull " + std::to_string(h) + " name '" + a.hulls[h].name + "' vs '" + b.hulls[h].name +
                    "'");
      } else if (a.hulls[h].input_sha256 != b.hulls[h].input_sha256) {
        d.push_back("hull '" + a.hulls[h].name + "' input_sha256");
      } else if (!(a.hulls[h] == b.hulls[h])) {
        d.push_back("hull '" + a.hulls[h].name + "' geometry or attributes");
      }
    }
  }
  if (d.empty() && !(a == b)) d.push_back("config text, version or physical constants");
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
  std::vector<std::vector<std::uint8_t>> written(vars.size());
  for (std::size_t vi = 0; vi < vars.size(); ++vi) {
    if (vars[vi].descriptor->scope != Scope::condition) written[vi].assign(grid.size(), 0);
  }
  for (std::size_t id = 0; id < grid.size(); ++id) {
    const engine::ConditionIndex c = grid.index(id);
    const detail::OpenStore& from = stores[owner[id]];
    for (std::size_t vi = 0; vi < vars.size(); ++vi) {
      const VariableDescriptor& v = *vars[vi].descriptor;
      if (v.scope != Scope::condition) {
        const std::size_t key =
            v.scope == Scope::hull
                ? c.hull
                : (c.hull * grid.headings() + c.heading) * grid.froude_numbers() + c.froude;
        if (written[vi][key] || !slab_has_data(from, vi, c)) continue;
        written[vi][key] = 1;
      }
      copy_condition(from, merged, vi, c);
    }
  }
  merged.flush();
  const std::vector<std::uint8_t> all_done(grid.size(), 1);
  h5::write_slab(merged.done_dataset(), H5T_NATIVE_UINT8, {}, {}, all_done.data(), {out, "/done"});
  merged.flush();
  merged.fsync();
  merged.close();
}

// A merge output that failed half-way is removed rather than left as a store that looks new.
void remove_partial(const std::string& out) {
  std::error_code ec;
  std::filesystem::remove(out, ec);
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
        duplicated.push_back(describe(spec, id) + " is done in " + shards[owner[id]] + " and in " +
                             shards[s]);
      } else {
        owner[id] = s;
      }
    }
  }
  for (std::size_t id = 0; id < grid.size(); ++id)
    if (owner[id] == kNone) missing.push_back(describe(spec, id) + " is done in no shard");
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
    // Paths relative to the master's directory (HDF5 looks for a relative source file there).
    const std::filesystem::path out_dir = std::filesystem::absolute(out).parent_path();
    std::vector<std::string> relative(stores.size());
    for (std::size_t s = 0; s < stores.size(); ++s) {
      relative[s] = std::filesystem::relative(std::filesystem::absolute(shards[s]), out_dir).string();
      if (relative[s].empty()) relative[s] = std::filesystem::absolute(shards[s]).string();
    }
    std::vector<std::string> sources(grid.size());
    for (std::size_t id = 0; id < grid.size(); ++id) sources[id] = relative[owner[id]];
    detail::OpenStore master = detail::OpenStore::create(out, spec, overwrite, &sources);
    try {
      master.flush();
      master.fsync();
      master.close();
    } catch (const StoreError&) {
      remove_partial(out);
      throw;
    }
    return result;
  }

  detail::OpenStore merged = detail::OpenStore::create(out, spec, overwrite);
  try {
    copy_all(stores, owner, merged);
  } catch (const StoreError&) {
    remove_partial(out);
    throw;
  }
  return result;
}

}  // namespace seasweep::io
