#include "io/store/operability_writer.hpp"

#include <hdf5_hl.h>

#include "io/store/layout.hpp"

namespace seasweep::io {
namespace {

constexpr const char* kGroup = "operability";

hid_t scale(hid_t group, const std::string& name, const std::vector<double>& values, const std::string& units,
            const std::string& long_name, const h5::Where& w, std::vector<h5::Dataset>& keep) {
  h5::Dataspace space = h5::simple_space({static_cast<hsize_t>(values.size())}, w);
  h5::Datatype type = h5::file_type(h5::ElementType::f64);
  h5::Dataset d(h5::check_id(
      H5Dcreate2(group, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), w,
      "H5Dcreate2"));
  h5::write_slab(d.get(), H5T_NATIVE_DOUBLE, {}, {}, values.data(), w);
  h5::check(H5DSset_scale(d.get(), name.c_str()), w, "H5DSset_scale");
  if (!units.empty()) h5::write_attribute(d.get(), "units", units, w);
  h5::write_attribute(d.get(), "long_name", long_name, w);
  const hid_t id = d.get();
  keep.push_back(std::move(d));
  return id;
}

void variable(hid_t group, const std::string& name, const std::vector<hid_t>& dims,
              const std::vector<double>& values, const std::string& units, const std::string& long_name,
              const h5::Where& w) {
  std::vector<hsize_t> shape;
  for (hid_t s : dims) shape.push_back(h5::dataset_dims(s, w)[0]);
  h5::Dataspace space = h5::simple_space(shape, w);
  h5::Datatype type = h5::file_type(h5::ElementType::f64);
  h5::Dataset d(h5::check_id(
      H5Dcreate2(group, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), w,
      "H5Dcreate2"));
  h5::write_slab(d.get(), H5T_NATIVE_DOUBLE, {}, {}, values.data(), w);
  for (std::size_t i = 0; i < dims.size(); ++i)
    h5::check(H5DSattach_scale(d.get(), dims[i], static_cast<unsigned>(i)), w, "H5DSattach_scale");
  if (!units.empty()) h5::write_attribute(d.get(), "units", units, w);
  h5::write_attribute(d.get(), "long_name", long_name, w);
}

std::vector<double> iota(std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<double>(i);
  return v;
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& i : items) s += (s.empty() ? "" : " ") + i;
  return s;
}

}  // namespace

void write_operability(const std::string& store_path, const OperabilityTable& t) {
  detail::OpenStore store =
      detail::OpenStore::open(store_path, detail::Access::read_write, detail::kReadAdvice);
  const StoreSpec& spec = store.spec();
  const std::string path = std::string("/") + kGroup + "/" + t.name;
  const h5::Where w{store_path, path};
  h5::Group root = h5::open_group(store.file(), "/", w);
  if (!h5::link_exists(root.get(), kGroup)) h5::create_group(root.get(), kGroup, w);
  h5::Group parent = h5::open_group(root.get(), kGroup, w);
  if (h5::link_exists(parent.get(), t.name))
    h5::check(H5Ldelete(parent.get(), t.name.c_str(), H5P_DEFAULT), w, "H5Ldelete");
  h5::Group g = h5::create_group(parent.get(), t.name, w);
  std::vector<h5::Dataset> keep;
  const hid_t hull = scale(g.get(), "hull_index", iota(spec.hulls.size()), "",
                           "position in the root's hull coordinate", w, keep);
  const hid_t heading = scale(g.get(), "heading", spec.headings_deg, "degree", "mean wave heading", w, keep);
  const hid_t froude = scale(g.get(), "froude_number", spec.froude_numbers, "1", "Froude number", w, keep);
  const hid_t steep =
      scale(g.get(), "wave_steepness", spec.wave_steepness, "1", "wavelength over wave height", w, keep);
  const hid_t sea = scale(g.get(), "sea_state", iota(t.hs.size()), "", "sea state", w, keep);
  const hid_t crit =
      scale(g.get(), "criterion", iota(t.criteria.size()), "", "criterion (see attribute criteria)", w, keep);
  variable(g.get(), "hs", {sea}, t.hs, "m", "significant wave height", w);
  variable(g.get(), "tp", {sea}, t.tp, "s", "peak period", w);
  variable(g.get(), "sea_state_probability", {sea}, t.weight, "1", "weight of the sea state in the index", w);
  variable(g.get(), "limit", {crit}, t.limits, "", "criterion limit", w);
  variable(g.get(), "operability_index", {hull, heading, froude, steep}, t.index, "1",
           "weighted fraction of the sea states in which every criterion holds", w);
  variable(g.get(), "limiting_criterion", {hull, heading, froude, steep}, t.limiting, "",
           "criterion with the largest value/limit over the sea states (-1: none)", w);
  variable(g.get(), "criterion_value", {hull, heading, froude, steep, sea, crit}, t.value, "",
           "RMS value (deg, g) or probability per encounter", w);
  h5::write_attribute(g.get(), "criteria", joined(t.criteria), w);
  h5::write_attribute(g.get(), "criteria_file", t.criteria_file, w);
  h5::write_attribute(g.get(), "criteria_source", t.criteria_source, w);
  h5::write_attribute(g.get(), "spectrum", t.spectrum, w);
  h5::write_attribute(g.get(), "gamma", t.gamma, w);
  h5::write_attribute(g.get(), "spreading_s", t.spreading, w);
  keep.clear();
  g.reset();
  parent.reset();
  root.reset();
  store.close();
}

}  // namespace seasweep::io
