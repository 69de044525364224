#include "io/store/reader.hpp"

#include "io/store/layout.hpp"

namespace seasweep::io {
namespace {

std::vector<std::complex<double>> to_complex(const std::vector<double>& v) {
  std::vector<std::complex<double>> out(v.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {v[2 * i], v[2 * i + 1]};
  return out;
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
  out.schema_version = kStoreSchemaVersion;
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
  if (v->descriptor->type == h5::ElementType::text) {
    throw StoreError(impl_->store.path(), v->path(c.hull), "a text variable: use text()");
  }
  std::vector<hsize_t> start, count;
  impl_->store.slab(*v, c, start, count);
  std::vector<double> out(impl_->store.slab_size(*v, c.hull));
  h5::read_slab(v->dataset(c.hull), H5T_NATIVE_DOUBLE, start, count, out.data(),
                {impl_->store.path(), v->path(c.hull)});
  return out;
}

std::string StoreReader::text(const std::string& variable, std::size_t condition_id) const {
  const engine::ConditionIndex c = impl_->index(condition_id);
  const detail::OpenStore::Variable* v = impl_->find(variable);
  if (v == nullptr || v->descriptor->type != h5::ElementType::text) {
    throw StoreError(impl_->store.path(), "/" + variable, "no such text variable");
  }
  std::vector<hsize_t> start, count;
  impl_->store.slab(*v, c, start, count);
  return h5::read_string_slab(v->dataset(c.hull), start, count, {impl_->store.path(), v->path(c.hull)}).at(0);
}

StoredCondition StoreReader::condition(std::size_t condition_id) const {
  const StoreSpec& s = spec();
  StoredCondition out;
  out.condition_id = condition_id;
  out.index = impl_->index(condition_id);
  out.condition = {s.headings_deg[out.index.heading], s.froude_numbers[out.index.froude],
                   s.wave_steepness[out.index.steepness]};
  {
    std::uint8_t d = 0;
    h5::read_slab(impl_->store.done_dataset(), H5T_NATIVE_UINT8,
                  {out.index.hull, out.index.heading, out.index.froude, out.index.steepness}, {1, 1, 1, 1},
                  &d, {impl_->store.path(), "/done"});
    out.done = d != 0;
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
  if (s.loads) out.load = to_complex(values("load", condition_id));
  if (s.pressures) out.pressure = to_complex(values("pressure", condition_id));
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
