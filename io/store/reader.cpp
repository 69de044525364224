#include "io/store/reader.hpp"

#include <limits>
#include <set>

#include "io/store/history.hpp"
#include "io/store/layout.hpp"

namespace seasweep::io {
namespace {

std::vector<std::complex<double>> to_complex(const std::vector<double>& v) {
  std::vector<std::complex<double>> out(v.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {v[2 * i], v[2 * i + 1]};
  return out;
}

herr_t collect_dataset(hid_t, const char* name, const H5O_info_t* info, void* data) {
  if (info->type == H5O_TYPE_DATASET)
    static_cast<std::vector<std::string>*>(data)->push_back("/" + std::string(name));
  return 0;
}

// Reads a whole dataset in its own file type (no conversion), which checks every chunk.
void read_whole(hid_t file, const std::string& path, const std::string& store) {
  const h5::Where w{store, path};
  h5::Dataset d = h5::open_dataset(file, path, w);
  h5::Datatype t(h5::check_id(H5Dget_type(d.get()), w, "H5Dget_type"));
  if (H5Tget_class(t.get()) == H5T_STRING) {
    (void)h5::read_all_strings(d.get(), w);
    return;
  }
  std::size_t n = 1;
  for (hsize_t x : h5::dataset_dims(d.get(), w)) n *= static_cast<std::size_t>(x);
  std::vector<unsigned char> buffer(n * H5Tget_size(t.get()));
  if (n > 0)
    h5::check(H5Dread(d.get(), t.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()), w, "H5Dread failed");
}

}  // namespace

struct StoreReader::Impl {
  detail::OpenStore store;
  explicit Impl(detail::OpenStore s) : store(std::move(s)) {}

  const detail::OpenStore::Variable* find(const std::string& name) const {
    for (const auto& v : store.variables())
      if (v.descriptor->name == name) return &v;
    return nullptr;
  }
  engine::ConditionIndex index(std::size_t id) const {
    const engine::ConditionGrid g = store.spec().grid();
    if (id >= g.size()) {
      throw StoreError(store.path(), "",
                       "condition " + std::to_string(id) + " is outside the store's " +
                           std::to_string(g.size()) + " conditions");
    }
    return g.index(id);
  }
  // A read of one condition's slab, whose failure names the variable and the condition.
  template <typename F>
  auto slab_read(const detail::OpenStore::Variable& v, std::size_t id, F&& read) const {
    try {
      return read();
    } catch (const StoreError& e) {
      throw StoreError(store.path(), "",
                       "cannot read variable '" + v.descriptor->name + "' of " +
                           condition_label(store.spec(), id) + ": " + e.what());
    }
  }
};

StoreReader::StoreReader(const std::string& path)
    : impl_(std::make_unique<Impl>(
          detail::OpenStore::open(path, detail::Access::read_only, detail::kReadAdvice))) {}
StoreReader::StoreReader(StoreReader&&) noexcept = default;
StoreReader& StoreReader::operator=(StoreReader&&) noexcept = default;
StoreReader::~StoreReader() = default;

const StoreSpec& StoreReader::spec() const { return impl_->store.spec(); }
engine::ConditionGrid StoreReader::grid() const { return impl_->store.spec().grid(); }
std::vector<std::uint8_t> StoreReader::done() const { return impl_->store.read_done(); }
std::vector<std::int8_t> StoreReader::status() const { return impl_->store.read_status(); }

StoreSummary StoreReader::summary() const {
  const StoreSpec& s = spec();
  StoreSummary out;
  out.path = impl_->store.path();
  out.config_sha256 = s.config_sha256;
  out.seasweep_version = s.seasweep_version;
  out.schema_version = impl_->store.schema_version();
  for (const HullInfo& h : s.hulls) out.hulls.push_back(h.name);
  out.headings = s.headings_deg.size();
  out.froude_numbers = s.froude_numbers.size();
  out.steepnesses = s.wave_steepness.size();
  out.wavelength_ratios = s.wavelength_ratios.size();
  out.loads = s.loads;
  out.pressures = s.pressures;
  out.coefficients = s.coefficients;
  const std::vector<std::uint8_t> d = done();
  const std::vector<std::int8_t> st = status();
  out.conditions = d.size();
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!d[i]) {
      ++out.pending;
      continue;
    }
    ++out.done;
    if (st[i] == static_cast<std::int8_t>(engine::ConditionStatus::ok)) ++out.ok;
    if (st[i] == static_cast<std::int8_t>(engine::ConditionStatus::ok_with_warnings)) ++out.warnings;
    if (st[i] < 0) ++out.failed;
  }
  return out;
}

std::vector<double> StoreReader::values(const std::string& variable, std::size_t condition_id) const {
  const engine::ConditionIndex c = impl_->index(condition_id);
  const detail::OpenStore::Variable* v = impl_->find(variable);
  if (v == nullptr) throw StoreError(impl_->store.path(), "/" + variable, "no such per-condition variable");
  if (!stored_in_version(*v->descriptor, impl_->store.schema_version())) {
    // An output that a store of this older schema_version never held: no data, as NaN marks it.
    return std::vector<double>(impl_->store.slab_size(*v, c.hull), std::numeric_limits<double>::quiet_NaN());
  }
  if (!v->present(c.hull)) {
    throw StoreError(
        impl_->store.path(), "/" + variable,
        "hull '" + spec().hulls[c.hull].name + "' stores no '" + variable + "' (it has no [[points]])");
  }
  if (v->descriptor->type == h5::ElementType::text) {
    throw StoreError(impl_->store.path(), v->path(c.hull), "a text variable: use text()");
  }
  std::vector<hsize_t> start, count;
  impl_->store.slab(*v, c, start, count);
  std::vector<double> out(impl_->store.slab_size(*v, c.hull));
  impl_->slab_read(*v, condition_id, [&] {
    h5::read_slab(v->dataset(c.hull), H5T_NATIVE_DOUBLE, start, count, out.data(),
                  {impl_->store.path(), v->path(c.hull)});
    return 0;
  });
  return out;
}

std::vector<std::string> StoreReader::history() const {
  return read_history(impl_->store.file(), impl_->store.path());
}

std::vector<std::string> StoreReader::verify() const {
  const detail::OpenStore& store = impl_->store;
  const engine::ConditionGrid g = grid();
  std::vector<std::string> problems;
  std::set<std::string> per_condition;
  for (const auto& v : store.variables()) {
    for (const std::string& p : v.paths) per_condition.insert(p);
    std::set<std::vector<hsize_t>> seen;  // a (hull, heading, Fn) or hull slab is shared by conditions
    for (std::size_t id = 0; id < g.size(); ++id) {
      std::vector<hsize_t> start, count;
      const engine::ConditionIndex c = g.index(id);
      if (!v.present(c.hull)) continue;
      store.slab(v, c, start, count);
      start.push_back(c.hull);
      if (!seen.insert(start).second) continue;
      try {
        if (v.descriptor->type == h5::ElementType::text) {
          (void)text(v.descriptor->name, id);
        } else {
          (void)values(v.descriptor->name, id);
        }
      } catch (const StoreError& e) {
        problems.push_back(e.what());
      }
    }
  }
  std::vector<std::string> datasets;
  h5::check(H5Ovisit2(store.file(), H5_INDEX_NAME, H5_ITER_INC, collect_dataset, &datasets, H5O_INFO_BASIC),
            {store.path(), "/"}, "H5Ovisit");
  for (const std::string& d : datasets) {
    if (per_condition.count(d)) continue;
    try {
      read_whole(store.file(), d, store.path());
    } catch (const StoreError& e) {
      problems.push_back(e.what());
    }
  }
  return problems;
}

std::string StoreReader::text(const std::string& variable, std::size_t condition_id) const {
  const engine::ConditionIndex c = impl_->index(condition_id);
  const detail::OpenStore::Variable* v = impl_->find(variable);
  if (v == nullptr || v->descriptor->type != h5::ElementType::text) {
    throw StoreError(impl_->store.path(), "/" + variable, "no such text variable");
  }
  std::vector<hsize_t> start, count;
  impl_->store.slab(*v, c, start, count);
  return impl_->slab_read(*v, condition_id, [&] {
    return h5::read_string_slab(v->dataset(c.hull), start, count, {impl_->store.path(), v->path(c.hull)})
        .at(0);
  });
}

StoredCondition StoreReader::condition(std::size_t condition_id) const {
  const StoreSpec& s = spec();
  StoredCondition out;
  out.condition_id = condition_id;
  out.index = impl_->index(condition_id);
  out.condition = {s.headings_deg[out.index.heading], s.froude_numbers[out.index.froude],
                   s.wave_steepness[out.index.steepness]};
  try {
    std::uint8_t d = 0;
    h5::read_slab(impl_->store.done_dataset(), H5T_NATIVE_UINT8,
                  {out.index.hull, out.index.heading, out.index.froude, out.index.steepness}, {1, 1, 1, 1},
                  &d, {impl_->store.path(), "/done"});
    out.done = d != 0;
  } catch (const StoreError& e) {
    throw StoreError(impl_->store.path(), "",
                     "cannot read variable 'done' of " + condition_label(s, condition_id) + ": " + e.what());
  }
  out.status =
      static_cast<engine::ConditionStatus>(static_cast<std::int8_t>(values("status", condition_id).at(0)));
  out.message = text("message", condition_id);
  out.wave_frequency = values("wave_frequency", condition_id);
  out.wavenumber = values("wavenumber", condition_id);
  out.encounter_frequency = values("encounter_frequency", condition_id);
  for (double x : values("low_encounter_frequency", condition_id))
    out.low_encounter_frequency.push_back(static_cast<std::uint8_t>(x));
  out.motion = to_complex(values("motion", condition_id));
  if (s.loads) out.load = to_complex(values("sectional_load", condition_id));
  if (s.pressures) out.pressure = to_complex(values("pressure", condition_id));
  if (!s.hulls[out.index.hull].point_name.empty()) {
    out.point_motion = to_complex(values("point_motion", condition_id));
    out.relative_motion = to_complex(values("relative_motion", condition_id));
  }
  out.added_resistance = values("added_resistance", condition_id);
  if (s.coefficients) {
    out.added_mass = values("added_mass", condition_id);
    out.damping = values("damping", condition_id);
    out.viscous_roll_damping = values("viscous_roll_damping", condition_id);
    out.excitation = to_complex(values("excitation", condition_id));
    out.restoring = values("restoring", condition_id);
    out.mass_matrix = values("mass_matrix", condition_id);
  }
  out.roll_amplitude = values("roll_amplitude", condition_id).at(0);
  out.roll_damping_equivalent = values("roll_damping_equivalent", condition_id).at(0);
  out.roll_iterations = static_cast<int>(values("roll_iterations", condition_id).at(0));
  out.roll_converged = values("roll_converged", condition_id).at(0) != 0.0;
  return out;
}

}  // namespace seasweep::io
