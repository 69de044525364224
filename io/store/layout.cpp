#include "io/store/layout.hpp"

#include <fcntl.h>
#include <hdf5_hl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "io/store/store_file.hpp"

namespace seasweep::io::detail {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// netCDF-C's marker for a dimension scale that is not also a coordinate variable.
constexpr const char* kDimensionWithoutVariable = "This is a netCDF dimension but not a netCDF variable.";

const std::vector<std::string> kDofNames = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
const std::vector<std::string> kComplexNames = {"re", "im"};
const std::vector<std::string> kLoadComponentNames = {"V2", "V3", "V4", "V5", "V6"};
const std::vector<std::string> kPointComponentNames = {"x_displacement", "y_displacement", "z_displacement",
                                                       "x_velocity",     "y_velocity",     "z_velocity",
                                                       "x_acceleration", "y_acceleration", "z_acceleration"};

std::string join(const std::string& a, const std::string& b) { return a == "/" ? "/" + b : a + "/" + b; }

std::size_t element_bytes(h5::ElementType t) { return h5::element_traits(t).bytes; }

h5::PropertyList dataset_create_plist(const h5::Where& w) {
  h5::PropertyList p(h5::check_id(H5Pcreate(H5P_DATASET_CREATE), w, "H5Pcreate(H5P_DATASET_CREATE)"));
  h5::check(H5Pset_attr_creation_order(p.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED), w,
            "H5Pset_attr_creation_order");
  return p;
}

void set_fill(hid_t dcpl, h5::ElementType type, double fill, const h5::Where& w) {
  if (type == h5::ElementType::text) {
    // No fill value: an unwritten string reads as NULL (""), and a read-only reader need not
    // write a fill string into the global heap, which HDF5 would try (and fail) to do.
    return;
  } else {
    h5::check(H5Pset_fill_value(dcpl, H5T_NATIVE_DOUBLE, &fill), w, "H5Pset_fill_value");
  }
}

// Dimension scales by name, innermost scope first (subgroup, hull group, root).
struct ScaleScope {
  std::map<std::string, hid_t> scales;
  const ScaleScope* parent = nullptr;
  hid_t find(const std::string& name) const {
    auto it = scales.find(name);
    if (it != scales.end()) return it->second;
    return parent ? parent->find(name) : H5I_INVALID_HID;
  }
};

class Creator {
 public:
  Creator(std::string file, const StoreSpec& spec, const std::vector<std::string>* virtual_sources)
      : file_(std::move(file)), spec_(spec), sources_(virtual_sources) {}

  void create_root(hid_t root) {
    const h5::Where w{file_, "/"};
    using h5::write_attribute;
    write_attribute(root, "Conventions", std::string("CF-1.8"), w);
    write_attribute(root, "title", std::string("SeaSweep strip-theory transfer functions"), w);
    write_attribute(root, names::kSchemaVersion, kStoreSchemaVersion, w);
    write_attribute(root, "seasweep_version", spec_.seasweep_version, w);
    write_attribute(root, names::kConfigSha256, spec_.config_sha256, w);
    write_attribute(root, "config", spec_.config_text, w);
    if (spec_.shard_count > 0) {
      write_attribute(root, names::kShardIndex, static_cast<std::int64_t>(spec_.shard_index + 1), w);
      write_attribute(root, names::kShardCount, static_cast<std::int64_t>(spec_.shard_count), w);
    }
    write_attribute(root, "gravity", spec_.gravity, w);
    write_attribute(root, "gravity_units", std::string("m s-2"), w);
    write_attribute(root, "water_density", spec_.water_density, w);
    write_attribute(root, "water_density_units", std::string("kg m-3"), w);
    for (const auto& [name, values] : spec_.user_axes) write_attribute(root, name, values, w);
    write_attribute(
        root, "coordinate_system",
        std::string("right-handed; origin in the undisturbed free surface vertically below the centre "
                    "of gravity; x positive aft, y positive to starboard, z positive up; positions "
                    "along the ship in metres"),
        w);
    write_attribute(root, "heading_convention",
                    std::string("heading in degrees: 180 head seas, 90 beam seas (waves from starboard), 0 "
                                "following seas"),
                    w);
    write_attribute(root, "time_convention", std::string("x(t) = Re{X exp(i omega_e t)}"), w);
    write_attribute(root, "phase_convention",
                    std::string("lag relative to the wave crest at the origin: X = |X| exp(-i lag)"), w);
    write_attribute(
        root, "motion_normalisation",
        std::string("surge, sway and heave divided by the wave amplitude zeta_a; roll, pitch and yaw "
                    "divided by the wave slope k zeta_a; all dimensionless"),
        w);
    write_attribute(
        root, "load_normalisation",
        std::string("shear forces divided by rho g zeta_a B Lpp; bending and torsional moments divided "
                    "by rho g zeta_a B Lpp^2 (B the beam, Lpp the length between perpendiculars)"),
        w);
    write_attribute(root, "pressure_normalisation", std::string("pressure divided by rho g zeta_a"), w);
    write_attribute(
        root, "commit_protocol",
        std::string("a condition's data are valid only where done == 1: each condition is written, "
                    "flushed, then marked done and flushed again"),
        w);

    std::vector<std::string> hull_names;
    for (const HullInfo& h : spec_.hulls) hull_names.push_back(h.name);
    root_scales_.scales["hull"] = string_scale(root, "/", "hull", hull_names, "hull name, in sweep order");
    for (const char* name : {"heading", "froude_number", "wave_steepness", "wavelength_ratio", "dof"})
      root_scales_.scales[name] = axis(root, "/", name);
    if (spec_.coefficients) root_scales_.scales["dof_j"] = axis(root, "/", "dof_j");
    root_scales_.scales["complex"] = axis(root, "/", "complex");

    // forward_speed: known up front from the axes.
    {
      std::vector<double> v;
      for (const HullInfo& h : spec_.hulls) {
        double lpp = kNaN;
        for (const NumericAttribute& a : h.attributes)
          if (a.name == "Lpp") lpp = a.value;
        for (double fn : spec_.froude_numbers) v.push_back(fn * std::sqrt(spec_.gravity * lpp));
      }
      h5::Dataset d = plain_variable(root, "/", names::kForwardSpeed, {"hull", "froude_number"}, root_scales_,
                                     h5::ElementType::f64, "m s-1", "forward speed V = Fn sqrt(g Lpp)");
      h5::write_slab(d.get(), H5T_NATIVE_DOUBLE, {}, {}, v.data(), {file_, "/forward_speed"});
    }

    for (const VariableDescriptor& v : condition_variables()) {
      if (v.placement == Placement::root && v.is_enabled(spec_))
        condition_variable(root, "/", v, root_scales_, 0);
    }
    VariableDescriptor done;
    done.name = names::kDone;
    done.type = h5::ElementType::u8;
    done.fill = 0.0;
    done.long_name = "commit marker: 1 once the condition's data are written and flushed";
    done.text_attributes = {{"flag_meanings", "pending done"}};
    done.flag_values = {0.0, 1.0};
    condition_variable(root, "/", done, root_scales_, 0);

    h5::Group hulls = h5::create_group(root, names::kHullsGroup, w);
    for (std::size_t i = 0; i < spec_.hulls.size(); ++i) create_hull(hulls.get(), i);
  }

 private:
  // A root axis (a dimension scale and coordinate variable) in group `loc`: the root's own, or a
  // hull group's copy of it (hull_group_axes()).
  hid_t axis(hid_t loc, const std::string& group, const std::string& name) {
    if (name == "heading")
      return numeric_scale(loc, group, name, spec_.headings_deg, "degree",
                           "wave heading: 180 head seas, 90 beam seas, 0 following seas");
    if (name == "froude_number")
      return numeric_scale(loc, group, name, spec_.froude_numbers, "1", "Froude number V / sqrt(g Lpp)");
    if (name == "wave_steepness")
      return numeric_scale(loc, group, name, spec_.wave_steepness, "1",
                           "wave steepness lambda/H (SMP INWSTP); wave slope in degrees = 180 / (lambda/H)");
    if (name == "wavelength_ratio")
      return numeric_scale(loc, group, name, spec_.wavelength_ratios, "1", "wavelength ratio lambda / Lpp");
    if (name == "dof") return string_scale(loc, group, name, kDofNames, "degree of freedom (mode 1-6)");
    if (name == "dof_j")
      return string_scale(loc, group, name, kDofNames,
                          "degree of freedom of the motion (column j of a 6 x 6 matrix)");
    if (name == "complex")
      return string_scale(loc, group, name, kComplexNames, "real and imaginary part of a complex amplitude");
    throw StoreError(file_, join(group, name), "not a root axis");
  }

  // A dimension scale that is also a coordinate variable.
  hid_t numeric_scale(hid_t loc, const std::string& group, const std::string& name,
                      const std::vector<double>& values, const std::string& units,
                      const std::string& long_name) {
    const h5::Where w{file_, join(group, name)};
    h5::Dataspace space = h5::simple_space({static_cast<hsize_t>(values.size())}, w);
    h5::Datatype type = h5::file_type(h5::ElementType::f64);
    h5::PropertyList dcpl = dataset_create_plist(w);
    h5::Dataset d(h5::check_id(
        H5Dcreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), w,
        "H5Dcreate2"));
    if (!values.empty()) h5::write_slab(d.get(), H5T_NATIVE_DOUBLE, {}, {}, values.data(), w);
    h5::check(H5DSset_scale(d.get(), name.c_str()), w, "H5DSset_scale");
    h5::write_attribute(d.get(), "units", units, w);
    h5::write_attribute(d.get(), "long_name", long_name, w);
    hid_t id = d.get();
    keep_.push_back(std::move(d));
    return id;
  }

  hid_t string_scale(hid_t loc, const std::string& group, const std::string& name,
                     const std::vector<std::string>& values, const std::string& long_name) {
    const h5::Where w{file_, join(group, name)};
    h5::Dataspace space = h5::simple_space({static_cast<hsize_t>(values.size())}, w);
    h5::Datatype type = h5::vlen_string_type();
    h5::PropertyList dcpl = dataset_create_plist(w);
    h5::Dataset d(h5::check_id(
        H5Dcreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), w,
        "H5Dcreate2"));
    h5::write_all_strings(d.get(), values, w);
    h5::check(H5DSset_scale(d.get(), name.c_str()), w, "H5DSset_scale");
    h5::write_attribute(d.get(), "long_name", long_name, w);
    hid_t id = d.get();
    keep_.push_back(std::move(d));
    return id;
  }

  // A dimension without a coordinate variable (netCDF-C's convention).
  hid_t bare_dimension(hid_t loc, const std::string& group, const std::string& name, std::size_t length) {
    const h5::Where w{file_, join(group, name)};
    h5::Dataspace space = h5::simple_space({static_cast<hsize_t>(length)}, w);
    h5::PropertyList dcpl = dataset_create_plist(w);
    h5::Dataset d(h5::check_id(
        H5Dcreate2(loc, name.c_str(), H5T_IEEE_F32LE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), w,
        "H5Dcreate2"));
    char label[96];
    std::snprintf(label, sizeof(label), "%s%10zu", kDimensionWithoutVariable, length);
    h5::check(H5DSset_scale(d.get(), label), w, "H5DSset_scale");
    hid_t id = d.get();
    keep_.push_back(std::move(d));
    return id;
  }

  // A text variable over `dims`, written at creation.
  void string_variable(hid_t loc, const std::string& group, const std::string& name, const std::string& dim,
                       const std::vector<std::string>& values, const ScaleScope& scope,
                       const std::string& long_name) {
    const h5::Where w{file_, join(group, name)};
    h5::Dataspace space = h5::simple_space({static_cast<hsize_t>(values.size())}, w);
    h5::Datatype type = h5::vlen_string_type();
    h5::PropertyList dcpl = dataset_create_plist(w);
    h5::Dataset d(h5::check_id(
        H5Dcreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), w,
        "H5Dcreate2"));
    h5::write_all_strings(d.get(), values, w);
    attach(d.get(), {dim}, scope, w);
    h5::write_attribute(d.get(), "long_name", long_name, w);
  }

  void attach(hid_t dataset, const std::vector<std::string>& dims, const ScaleScope& scope,
              const h5::Where& w) {
    for (std::size_t i = 0; i < dims.size(); ++i) {
      const hid_t scale = scope.find(dims[i]);
      if (scale < 0) throw StoreError(w.file, w.path, "no dimension scale named '" + dims[i] + "'");
      h5::check(H5DSattach_scale(dataset, scale, static_cast<unsigned>(i)), w,
                ("H5DSattach_scale(" + dims[i] + ")").c_str());
    }
  }

  std::vector<hsize_t> shape(const std::vector<std::string>& dims, std::size_t hull) const {
    std::vector<hsize_t> s;
    for (const std::string& d : dims) s.push_back(dimension_length(spec_, d, hull));
    return s;
  }

  void describe(hid_t d, const std::string& units, const std::string& long_name, const h5::Where& w) {
    if (!units.empty()) h5::write_attribute(d, "units", units, w);
    if (!long_name.empty()) h5::write_attribute(d, "long_name", long_name, w);
  }

  // A small variable written at creation.
  h5::Dataset plain_variable(hid_t loc, const std::string& group, const std::string& name,
                             const std::vector<std::string>& dims, const ScaleScope& scope,
                             h5::ElementType type, const std::string& units, const std::string& long_name,
                             std::size_t hull = 0, const std::vector<hsize_t>* explicit_shape = nullptr) {
    const h5::Where w{file_, join(group, name)};
    const std::vector<hsize_t> s = explicit_shape ? *explicit_shape : shape(dims, hull);
    h5::Dataspace space = h5::simple_space(s, w);
    h5::Datatype ft = h5::file_type(type);
    h5::PropertyList dcpl = dataset_create_plist(w);
    set_fill(dcpl.get(), type, kNaN, w);
    if (h5::product(s) > 0) {
      // Chunked (whole, up to kMaxChunkBytes) only to carry a Fletcher32 checksum: a flipped
      // byte in a section table or a position is then an error, not a silently wrong number.
      const std::vector<hsize_t> chunk = chunk_shape(s, 0, element_bytes(type));
      h5::check(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()), w, "H5Pset_chunk");
      h5::check(H5Pset_fletcher32(dcpl.get()), w, "H5Pset_fletcher32");
    }
    h5::Dataset d(h5::check_id(
        H5Dcreate2(loc, name.c_str(), ft.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), w,
        "H5Dcreate2"));
    attach(d.get(), dims, scope, w);
    describe(d.get(), units, long_name, w);
    if (type == h5::ElementType::f64) h5::write_attribute(d.get(), "_FillValue", kNaN, w);
    return d;
  }

  void condition_variable(hid_t loc, const std::string& group, const VariableDescriptor& v,
                          const ScaleScope& scope, std::size_t hull) {
    const h5::Where w{file_, join(group, v.name)};
    const std::vector<std::string> dims = full_dims(v);
    const std::vector<hsize_t> s = shape(dims, hull);
    h5::Dataspace space = h5::simple_space(s, w);
    h5::Datatype ft = h5::file_type(v.type);
    h5::PropertyList dcpl = dataset_create_plist(w);
    set_fill(dcpl.get(), v.type, v.fill, w);
    if (sources_ != nullptr) {
      map_virtual(dcpl.get(), v, s, hull, w);
    } else {
      const std::vector<hsize_t> chunk = chunk_shape(s, scope_dims(v).size(), element_bytes(v.type));
      h5::check(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()), w, "H5Pset_chunk");
      if (v.type != h5::ElementType::text &&
          h5::product(chunk) * element_bytes(v.type) >= kMinFilteredChunkBytes) {
        h5::check(H5Pset_shuffle(dcpl.get()), w, "H5Pset_shuffle");
        h5::check(H5Pset_deflate(dcpl.get(), kDeflateLevel), w, "H5Pset_deflate");
      }
      // Last in the pipeline, so the checksum covers the bytes on disk and is checked first.
      // HDF5 filters no variable-length data (the `message` strings live in the global heap).
      if (v.type != h5::ElementType::text) h5::check(H5Pset_fletcher32(dcpl.get()), w, "H5Pset_fletcher32");
    }
    h5::Dataset d(h5::check_id(
        H5Dcreate2(loc, v.name.c_str(), ft.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), w,
        "H5Dcreate2"));
    attach(d.get(), dims, scope, w);
    describe(d.get(), v.units, v.long_name, w);
    if (v.type == h5::ElementType::f64) h5::write_attribute(d.get(), "_FillValue", v.fill, w);
    if (!v.flag_values.empty()) h5::write_attribute(d.get(), "flag_values", v.type, v.flag_values, w);
    for (const auto& [name, text] : v.text_attributes) h5::write_attribute(d.get(), name, text, w);
  }

  // Merge master: each condition's slab maps to the same dataset in the shard that holds it.
  void map_virtual(hid_t dcpl, const VariableDescriptor& v, const std::vector<hsize_t>& s, std::size_t hull,
                   const h5::Where& w) {
    const engine::ConditionGrid grid = spec_.grid();
    const std::string source_path =
        v.placement == Placement::root ? join("/", v.name) : hull_group_path(spec_.hulls[hull].name, v.name);
    std::map<std::vector<hsize_t>, std::string> slabs;  // slab start -> source file (first condition wins)
    for (std::size_t id = 0; id < grid.size(); ++id) {
      const engine::ConditionIndex c = grid.index(id);
      if (v.placement == Placement::hull_group && c.hull != hull) continue;
      const std::string& src = (*sources_)[id];
      if (src.empty()) continue;
      std::vector<hsize_t> start = slab_of(v, c);
      start.resize(s.size(), 0);
      slabs.emplace(start, src);
    }
    const std::size_t lead = scope_dims(v).size();
    std::vector<hsize_t> count(s.size(), 1);
    for (std::size_t i = lead; i < s.size(); ++i) count[i] = s[i];
    if (h5::product(count) == 0) return;
    for (const auto& [start, src] : slabs) {
      h5::Dataspace vspace = h5::simple_space(s, w);
      h5::check(
          H5Sselect_hyperslab(vspace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), w,
          "H5Sselect_hyperslab");
      h5::Dataspace sspace = h5::simple_space(s, w);
      h5::check(
          H5Sselect_hyperslab(sspace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), w,
          "H5Sselect_hyperslab");
      h5::check(H5Pset_virtual(dcpl, vspace.get(), src.c_str(), source_path.c_str(), sspace.get()), w,
                "H5Pset_virtual");
    }
  }

  void create_hull(hid_t hulls, std::size_t index) {
    // The hull group's scales are closed when the group is complete: a store of many hulls would
    // otherwise hold every hull's open datasets until the whole layout is written (issue #17).
    const std::size_t root_scales = keep_.size();
    create_hull_group(hulls, index);
    keep_.erase(keep_.begin() + static_cast<std::ptrdiff_t>(root_scales), keep_.end());
  }

  void create_hull_group(hid_t hulls, std::size_t index) {
    const HullInfo& h = spec_.hulls[index];
    const std::string gpath = hull_group_path(h.name);
    const h5::Where w{file_, gpath};
    h5::Group g = h5::create_group(hulls, group_name(h.name), w);
    h5::write_attribute(g.get(), "hull_name", h.name, w);
    h5::write_attribute(g.get(), "title", h.title, w);
    h5::write_attribute(g.get(), "input_file", h.input_file, w);
    h5::write_attribute(g.get(), names::kInputSha256, h.input_sha256, w);
    std::string units;
    for (const NumericAttribute& a : h.attributes) {
      h5::write_attribute(g.get(), a.name, a.value, w);
      units += (units.empty() ? "" : "; ") + a.name + ": " + (a.units.empty() ? "1" : a.units);
    }
    h5::write_attribute(g.get(), "attribute_units", units, w);

    ScaleScope scope;
    scope.parent = &root_scales_;
    // The group's own copies of the root axes: netCDF readers resolve a subgroup variable's
    // dimensions through the root's scales, but xarray takes coordinates only from the group.
    for (const std::string& a : hull_group_axes(spec_)) scope.scales[a] = axis(g.get(), gpath, a);
    scope.scales["station"] = bare_dimension(g.get(), gpath, "station", h.station_x.size());
    if (!h.cut_x.empty()) scope.scales["cut"] = bare_dimension(g.get(), gpath, "cut", h.cut_x.size());
    if (spec_.loads) {
      scope.scales["load_component"] = string_scale(g.get(), gpath, "load_component", kLoadComponentNames,
                                                    "load component: V2 horizontal shear, V3 vertical shear, "
                                                    "V4 torsion, V5 vertical bending, V6 horizontal "
                                                    "bending");
    }
    if (spec_.pressures) {
      scope.scales["pressure_point"] =
          bare_dimension(g.get(), gpath, "pressure_point", h.pressure_point_x.size());
    }
    if (!h.point_name.empty()) {
      scope.scales["point"] = string_scale(g.get(), gpath, "point", h.point_name, "point name ([[points]])");
      scope.scales["point_component"] =
          string_scale(g.get(), gpath, "point_component", kPointComponentNames,
                       "x, y, z displacement, velocity and acceleration of a point");
    }
    auto vector_variable = [&](const std::string& name, const std::string& dim,
                               const std::vector<double>& values, const std::string& long_name) {
      h5::Dataset d =
          plain_variable(g.get(), gpath, name, {dim}, scope, h5::ElementType::f64, "m", long_name, index);
      if (!values.empty())
        h5::write_slab(d.get(), H5T_NATIVE_DOUBLE, {}, {}, values.data(), {file_, join(gpath, name)});
    };
    vector_variable("station_x", "station", h.station_x, "station position, positive aft");
    if (!h.cut_x.empty()) vector_variable("cut_x", "cut", h.cut_x, "load cut position, positive aft");
    if (spec_.pressures) {
      vector_variable("pressure_point_x", "pressure_point", h.pressure_point_x,
                      "pressure point x, positive aft");
      vector_variable("pressure_point_y", "pressure_point", h.pressure_point_y,
                      "pressure point y, positive to starboard");
      vector_variable("pressure_point_z", "pressure_point", h.pressure_point_z,
                      "pressure point z, positive up");
    }
    if (!h.point_name.empty()) {
      vector_variable("point_x", "point", h.point_x, "point x, positive aft of the origin");
      vector_variable("point_y", "point", h.point_y, "point y, positive to starboard");
      vector_variable("point_z", "point", h.point_z, "point z, positive up from the waterline");
      string_variable(g.get(), gpath, "point_roles", "point", h.point_roles, scope,
                      "the point's roles: motion (point_motion), relative (relative_motion) or both");
    }
    for (const VariableDescriptor& v : condition_variables()) {
      if (v.placement == Placement::hull_group && v.is_enabled(spec_) && stored_for_hull(spec_, v, index))
        condition_variable(g.get(), gpath, v, scope, index);
    }
    for (const HullTable& t : h.tables) create_table(g.get(), gpath, t, scope, index);
  }

 public:
  void create_table(hid_t hull_group, const std::string& gpath, const HullTable& t, const ScaleScope& parent,
                    std::size_t hull) {
    const std::string tpath = join(gpath, t.group);
    const h5::Where w{file_, tpath};
    h5::Group g = h5::create_group(hull_group, t.group, w);
    ScaleScope scope;
    scope.parent = &parent;
    std::map<std::string, std::size_t> lengths;
    for (const NamedDimension& d : t.dims) {
      lengths[d.name] = d.length;
      if (d.values.empty()) {
        scope.scales[d.name] = bare_dimension(g.get(), tpath, d.name, d.length);
      } else {
        if (d.values.size() != d.length) {
          throw StoreError(file_, join(tpath, d.name),
                           "dimension has " + std::to_string(d.length) + " entries but " +
                               std::to_string(d.values.size()) + " values");
        }
        scope.scales[d.name] = numeric_scale(g.get(), tpath, d.name, d.values, d.units, d.long_name);
      }
    }
    for (const NamedArray& a : t.arrays) {
      std::vector<hsize_t> s;
      for (const std::string& dim : a.dims) {
        auto it = lengths.find(dim);
        s.push_back(it != lengths.end() ? it->second : dimension_length(spec_, dim, hull));
      }
      if (h5::product(s) != a.values.size()) {
        throw StoreError(file_, join(tpath, a.name),
                         "array has " + std::to_string(a.values.size()) + " values but its dimensions hold " +
                             std::to_string(h5::product(s)));
      }
      h5::Dataset d = plain_variable(g.get(), tpath, a.name, a.dims, scope, h5::ElementType::f64, a.units,
                                     a.long_name, hull, &s);
      if (!a.values.empty())
        h5::write_slab(d.get(), H5T_NATIVE_DOUBLE, {}, {}, a.values.data(), {file_, join(tpath, a.name)});
    }
  }

  ScaleScope& root_scales() { return root_scales_; }

 private:
  std::string file_;
  const StoreSpec& spec_;
  const std::vector<std::string>* sources_;
  ScaleScope root_scales_;
  std::vector<h5::Dataset> keep_;  // scale datasets stay open while variables attach to them
};

// ---- reading back ----

std::vector<double> read_doubles(hid_t loc, const std::string& name, const h5::Where& w) {
  h5::Dataset d = h5::open_dataset(loc, name, {w.file, join(w.path, name)});
  return h5::read_all_doubles(d.get(), {w.file, join(w.path, name)});
}

std::vector<std::string> read_strings(hid_t loc, const std::string& name, const h5::Where& w) {
  h5::Dataset d = h5::open_dataset(loc, name, {w.file, join(w.path, name)});
  return h5::read_all_strings(d.get(), {w.file, join(w.path, name)});
}

struct AttributeList {
  std::vector<std::string> names;
};
herr_t collect_attribute(hid_t, const char* name, const H5A_info_t*, void* data) {
  static_cast<AttributeList*>(data)->names.emplace_back(name);
  return 0;
}
std::vector<std::string> attribute_names(hid_t obj, const h5::Where& w) {
  AttributeList list;
  hsize_t idx = 0;
  if (H5Aiterate2(obj, H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect_attribute, &list) < 0) {
    list.names.clear();
    idx = 0;
    h5::check(H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_attribute, &list), w, "H5Aiterate2");
  }
  return list.names;
}

struct LinkList {
  std::vector<std::string> names;
};
herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<LinkList*>(data)->names.emplace_back(name);
  return 0;
}
std::vector<std::string> link_names(hid_t group, const h5::Where& w) {
  LinkList list;
  hsize_t idx = 0;
  if (H5Literate(group, H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect_link, &list) < 0) {
    list.names.clear();
    idx = 0;
    h5::check(H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_link, &list), w, "H5Literate");
  }
  return list.names;
}

std::map<std::string, std::string> parse_units(const std::string& text) {
  std::map<std::string, std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ';')) {
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos) continue;
    std::string key = item.substr(0, colon), value = item.substr(colon + 1);
    auto trim = [](std::string& s) {
      s.erase(0, s.find_first_not_of(' '));
      s.erase(s.find_last_not_of(' ') + 1);
    };
    trim(key);
    trim(value);
    out[key] = value;
  }
  return out;
}

std::string basename_of(hid_t obj) {
  char buf[1024] = {0};
  if (H5Iget_name(obj, buf, sizeof(buf)) <= 0) return "";
  std::string s = buf;
  const std::size_t slash = s.rfind('/');
  return slash == std::string::npos ? s : s.substr(slash + 1);
}

herr_t collect_scale(hid_t, unsigned, hid_t scale, void* data) {
  *static_cast<std::string*>(data) = basename_of(scale);
  return 1;  // the first attached scale
}

std::string text_attr_or(hid_t obj, const std::string& name, const h5::Where& w,
                         const std::string& fallback) {
  return h5::has_attribute(obj, name, w) ? h5::read_text_attribute(obj, name, w) : fallback;
}

HullTable read_table(hid_t group, const std::string& name, const h5::Where& w) {
  HullTable t;
  t.group = name;
  for (const std::string& item : link_names(group, w)) {
    const h5::Where iw{w.file, join(w.path, item)};
    h5::Dataset d = h5::open_dataset(group, item, iw);
    const htri_t is_scale = h5::check_tri(H5DSis_scale(d.get()), iw, "H5DSis_scale");
    const std::vector<hsize_t> dims = h5::dataset_dims(d.get(), iw);
    if (is_scale > 0) {
      NamedDimension nd;
      nd.name = item;
      nd.length = dims.empty() ? 0 : dims[0];
      const std::string scale_name = text_attr_or(d.get(), "NAME", iw, "");
      if (scale_name.rfind(kDimensionWithoutVariable, 0) != 0) {
        nd.values = h5::read_all_doubles(d.get(), iw);
        nd.units = text_attr_or(d.get(), "units", iw, "");
        nd.long_name = text_attr_or(d.get(), "long_name", iw, "");
      }
      t.dims.push_back(std::move(nd));
    } else {
      NamedArray a;
      a.name = item;
      a.units = text_attr_or(d.get(), "units", iw, "");
      a.long_name = text_attr_or(d.get(), "long_name", iw, "");
      a.values = h5::read_all_doubles(d.get(), iw);
      for (unsigned i = 0; i < dims.size(); ++i) {
        std::string dim;
        int idx = 0;
        h5::check(H5DSiterate_scales(d.get(), i, &idx, collect_scale, &dim), iw, "H5DSiterate_scales");
        a.dims.push_back(dim);
      }
      t.arrays.push_back(std::move(a));
    }
  }
  return t;
}

}  // namespace

void create_hull_table(const OpenStore& store, std::size_t hull_index, const HullTable& table) {
  const StoreSpec& spec = store.spec();
  if (hull_index >= spec.hulls.size()) {
    throw StoreError(store.path(), "", "hull index " + std::to_string(hull_index) + " out of range");
  }
  const std::string gpath = hull_group_path(spec.hulls[hull_index].name);
  if (h5::link_exists(store.file(), gpath + "/" + table.group)) {
    throw StoreError(store.path(), gpath + "/" + table.group, "the table already exists");
  }
  // Written under a temporary name and renamed once complete, so that a kill mid-way leaves a
  // group that readers ignore and the next writer removes, never a half table under the real name.
  const std::string partial = table.group + kPartialTableSuffix;
  std::vector<h5::Dataset> open;
  ScaleScope root_scope, hull_scope;
  hull_scope.parent = &root_scope;
  auto add = [&](ScaleScope& scope, const std::string& group, const std::string& name) {
    const std::string p = join(group, name);
    if (!h5::link_exists(store.file(), p)) return;
    open.push_back(h5::open_dataset(store.file(), p, {store.path(), p}));
    scope.scales[name] = open.back().get();
  };
  for (const char* n :
       {"hull", "heading", "froude_number", "wave_steepness", "wavelength_ratio", "dof", "dof_j", "complex"})
    add(root_scope, "/", n);
  for (const std::string& n : hull_group_axes(spec)) add(hull_scope, gpath, n);
  for (const char* n : {"station", "cut", "load_component", "pressure_point", "point", "point_component"})
    add(hull_scope, gpath, n);
  h5::Group g = h5::open_group(store.file(), gpath, {store.path(), gpath});
  const h5::Where w{store.path(), gpath + "/" + partial};
  if (h5::link_exists(g.get(), partial))
    h5::check(H5Ldelete(g.get(), partial.c_str(), H5P_DEFAULT), w, "H5Ldelete");
  HullTable staged = table;
  staged.group = partial;
  Creator creator(store.path(), spec, nullptr);
  creator.create_table(g.get(), gpath, staged, hull_scope, hull_index);
  h5::check(H5Fflush(store.file(), H5F_SCOPE_GLOBAL), w, "H5Fflush");
  h5::check(H5Lmove(g.get(), partial.c_str(), g.get(), table.group.c_str(), H5P_DEFAULT, H5P_DEFAULT), w,
            "H5Lmove");
}

StoreSpec read_spec(hid_t file, const std::string& path, std::int64_t schema_version) {
  const h5::Where w{path, "/"};
  h5::Group root = h5::open_group(file, "/", w);
  StoreSpec s;
  s.config_text = h5::read_text_attribute(root.get(), "config", w);
  s.config_sha256 = h5::read_text_attribute(root.get(), names::kConfigSha256, w);
  s.seasweep_version = h5::read_text_attribute(root.get(), "seasweep_version", w);
  s.gravity = h5::read_double_attribute(root.get(), "gravity", w);
  s.water_density = h5::read_double_attribute(root.get(), "water_density", w);
  if (h5::has_attribute(root.get(), names::kShardCount, w)) {
    const std::int64_t k = h5::read_int_attribute(root.get(), names::kShardIndex, w);
    const std::int64_t n = h5::read_int_attribute(root.get(), names::kShardCount, w);
    if (n < 1 || k < 1 || k > n) {
      throw StoreError(path, "/",
                       "shard_index " + std::to_string(k) + " / shard_count " + std::to_string(n) +
                           " do not name a shard");
    }
    s.shard_index = static_cast<std::size_t>(k - 1);
    s.shard_count = static_cast<std::size_t>(n);
  }
  s.headings_deg = read_doubles(root.get(), "heading", w);
  s.froude_numbers = read_doubles(root.get(), "froude_number", w);
  s.wave_steepness = read_doubles(root.get(), "wave_steepness", w);
  s.wavelength_ratios = read_doubles(root.get(), "wavelength_ratio", w);
  for (const char* name : {"speeds_kn", "speeds_m_s", "wave_periods_s", "wave_frequencies_rad_s"}) {
    if (h5::has_attribute(root.get(), name, w))
      s.user_axes.emplace_back(name, h5::read_doubles_attribute(root.get(), name, w));
  }
  const std::vector<std::string> hull_names = read_strings(root.get(), "hull", w);
  h5::Group hulls = h5::open_group(file, names::kHullsGroup, w);
  static const std::set<std::string> kTextAttributes = {"hull_name", "title", "input_file",
                                                        names::kInputSha256, "attribute_units"};
  bool loads = false, pressures = false, coefficients = false;
  for (const std::string& name : hull_names) {
    const std::string gpath = hull_group_path(name);
    const h5::Where gw{path, gpath};
    h5::Group g = h5::open_group(file, gpath, gw);
    HullInfo h;
    h.name = name;
    h.title = h5::read_text_attribute(g.get(), "title", gw);
    h.input_file = h5::read_text_attribute(g.get(), "input_file", gw);
    h.input_sha256 = h5::read_text_attribute(g.get(), names::kInputSha256, gw);
    const std::map<std::string, std::string> units =
        parse_units(text_attr_or(g.get(), "attribute_units", gw, ""));
    for (const std::string& a : attribute_names(g.get(), gw)) {
      if (kTextAttributes.count(a)) continue;
      // Units "" are written as "1" (dimensionless) and read back as "".
      auto u = units.find(a);
      std::string unit = u == units.end() ? "" : u->second;
      if (unit == "1") unit.clear();
      h.attributes.push_back({a, h5::read_double_attribute(g.get(), a, gw), unit});
    }
    h.station_x = read_doubles(g.get(), "station_x", gw);
    if (h5::link_exists(g.get(), "cut_x")) h.cut_x = read_doubles(g.get(), "cut_x", gw);
    static const VariableDescriptor& sectional_load =
        *std::find_if(condition_variables().begin(), condition_variables().end(),
                      [](const VariableDescriptor& v) { return v.name == "sectional_load"; });
    if (h5::link_exists(g.get(), stored_name(sectional_load, schema_version))) loads = true;
    if (h5::link_exists(g.get(), "added_mass")) coefficients = true;
    if (h5::link_exists(g.get(), "pressure")) {
      pressures = true;
      h.pressure_point_x = read_doubles(g.get(), "pressure_point_x", gw);
      h.pressure_point_y = read_doubles(g.get(), "pressure_point_y", gw);
      h.pressure_point_z = read_doubles(g.get(), "pressure_point_z", gw);
    }
    if (h5::link_exists(g.get(), "point")) {
      h.point_name = read_strings(g.get(), "point", gw);
      h.point_x = read_doubles(g.get(), "point_x", gw);
      h.point_y = read_doubles(g.get(), "point_y", gw);
      h.point_z = read_doubles(g.get(), "point_z", gw);
      h.point_roles = read_strings(g.get(), "point_roles", gw);
    }
    for (const std::string& item : link_names(g.get(), gw)) {
      H5O_info_t info;
      h5::check(H5Oget_info_by_name2(g.get(), item.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT), gw,
                "H5Oget_info_by_name");
      if (info.type != H5O_TYPE_GROUP || item.ends_with(kPartialTableSuffix)) continue;
      h5::Group t = h5::open_group(g.get(), item, {path, join(gpath, item)});
      h.tables.push_back(read_table(t.get(), item, {path, join(gpath, item)}));
    }
    s.hulls.push_back(std::move(h));
  }
  s.loads = loads;
  s.pressures = pressures;
  s.coefficients = coefficients;
  return s;
}

OpenStore OpenStore::create(const std::string& path, const StoreSpec& spec, bool overwrite,
                            const std::vector<std::string>* virtual_sources,
                            const std::string& exists_advice) {
  h5::silence_error_printing();
  validate_spec(spec, path);
  const h5::Where w{path, "/"};
  std::error_code ec;
  if (!overwrite && std::filesystem::exists(path, ec)) throw StoreError(path, "", exists_advice);
  remove_stale_temporaries(path);
  h5::PropertyList fcpl = h5::file_create_plist(w);
  h5::PropertyList fapl = h5::file_access_plist(w);
  OpenStore s;
  s.path_ = path;
  s.spec_ = spec;
  s.overwrite_ = overwrite;
  s.exists_advice_ = exists_advice;
  // Built under a temporary name and renamed into place by publish(): a kill during creation
  // leaves no stub under the real name, and the file at `path` (perhaps open in another
  // process) is untouched until the new store is complete.
  const std::string temporary = temporary_name(path);
  const hid_t id = H5Fcreate(temporary.c_str(), H5F_ACC_EXCL, fcpl.get(), fapl.get());
  if (id < 0) {
    // The HDF5 stack carries the system error (errno and its text) of the failed open(2).
    h5::fail(w, "cannot create the store; check that the directory exists, is writable and has space");
  }
  s.temporary_ = Temporary(temporary);
  s.file_ = h5::File(id);
  try {
    {
      Creator creator(path, s.spec_, virtual_sources);
      h5::Group root = h5::open_group(s.file(), "/", w);
      creator.create_root(root.get());
    }
    s.open_variables();
    s.flush();
  } catch (const StoreError&) {
    // A half-created store (a full disk, a bad table) is removed with its temporary name.
    try {
      s.close();
    } catch (const StoreError&) {  // the first error is the one to report
    }
    throw;
  }
  return s;
}

void OpenStore::publish() {
  if (temporary_.path().empty()) return;
  flush();
  fsync();
  detail::publish(temporary_.path(), path_, overwrite_, exists_advice_);
  temporary_.release();
}

void OpenStore::Temporary::discard() noexcept {
  if (path_.empty()) return;
  std::error_code ec;
  std::filesystem::remove(path_, ec);
  path_.clear();
}

OpenStore OpenStore::open(const std::string& path, Access access, const std::string& advice) {
  h5::silence_error_printing();
  OpenStore s;
  s.path_ = path;
  auto with_advice = [&](const std::string& what) { return StoreError(path, "", what + "; " + advice); };
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw with_advice("the store does not exist");
  if (std::filesystem::is_directory(path, ec)) throw with_advice("this is a directory, not a store file");
  {
    // A file this process may not open (errno 13) is good data behind the wrong permissions: say
    // so, without the advice to replace it.
    const int fd = ::open(path.c_str(), (access == Access::read_write ? O_RDWR : O_RDONLY) | O_CLOEXEC);
    if (fd < 0) {
      const int error = errno;
      throw StoreError(path, "",
                       std::string("cannot open the store ") +
                           (access == Access::read_write ? "for reading and writing: " : "for reading: ") +
                           std::strerror(error) +
                           "; the file was not changed: check its permissions and owner (ls -l) and retry");
    }
    ::close(fd);
  }
  {
    const htri_t is = H5Fis_hdf5(path.c_str());
    if (is <= 0) {
      const std::string stack = h5::take_error_stack();
      if (is == 0) {
        throw StoreError(
            path, "", "not an HDF5 file, so not a SeaSweep store; the file was not changed: check the path");
      }
      throw with_advice("cannot read the file as HDF5 [HDF5: " + stack + "]");
    }
  }
  h5::PropertyList fapl = h5::file_access_plist({path, "/"});
  const hid_t id =
      H5Fopen(path.c_str(), access == Access::read_write ? H5F_ACC_RDWR : H5F_ACC_RDONLY, fapl.get());
  if (id < 0) {
    const std::string stack = h5::take_error_stack();
    std::string what = "cannot open the HDF5 file";
    if (stack.find("truncated file") != std::string::npos) {
      what = "the file is truncated (shorter than its HDF5 superblock says)";
    } else if (stack.find("unable to lock") != std::string::npos) {
      throw StoreError(path, "", in_use_message(path));
    } else {
      what += " (it may be damaged, or not readable)";
    }
    throw with_advice(what + " [HDF5: " + stack + "]");
  }
  s.file_ = h5::File(id);
  try {
    const h5::Where w{path, "/"};
    h5::Group root = h5::open_group(s.file(), "/", w);
    if (!h5::has_attribute(root.get(), names::kSchemaVersion, w)) {
      throw StoreError(path, "/", "not a SeaSweep store (no schema_version attribute)");
    }
    const std::int64_t version = h5::read_int_attribute(root.get(), names::kSchemaVersion, w);
    if (version < kOldestReadableSchemaVersion || version > kStoreSchemaVersion) {
      throw StoreError(path, "/",
                       "schema_version is " + std::to_string(version) + " but this program reads " +
                           std::to_string(kOldestReadableSchemaVersion) + " to " +
                           std::to_string(kStoreSchemaVersion));
    }
    if (access == Access::read_write && version != kStoreSchemaVersion) {
      // An older store is read (and merged into a new one), never written: a resume would leave
      // a file mixing two layouts.
      throw StoreError(path, "/",
                       "the store has schema_version " + std::to_string(version) + " (written by seasweep " +
                           text_attr_or(root.get(), "seasweep_version", w, "?") +
                           "); this program reads it but writes only schema_version " +
                           std::to_string(kStoreSchemaVersion) +
                           ": finish it with the seasweep that wrote it, or, once every condition is done, "
                           "convert it with `seasweep merge OLD.h5 -o NEW.h5`");
    }
    s.schema_version_ = version;
    s.spec_ = read_spec(s.file(), path, version);
    s.open_variables();
  } catch (const StoreError& e) {
    throw StoreError(path, "", std::string(e.what()) + "; " + advice);
  }
  return s;
}

void OpenStore::open_variables() {
  const h5::Where w{path_, "/"};
  variables_.clear();
  for (const VariableDescriptor& v : condition_variables()) {
    if (!v.is_enabled(spec_)) continue;
    Variable var;
    var.descriptor = &v;
    const std::size_t n = v.placement == Placement::root ? 1 : spec_.hulls.size();
    for (std::size_t h = 0; h < n; ++h) {
      var.open_.emplace_back();
      if (!stored_for_hull(spec_, v, h) ||
          !stored_in_version(v, schema_version_)) {  // an empty slot: present(h) is false
        var.paths.emplace_back();
        continue;
      }
      const std::string name = stored_name(v, schema_version_);
      const std::string p =
          v.placement == Placement::root ? "/" + name : hull_group_path(spec_.hulls[h].name, name);
      h5::Dataset d = h5::open_dataset(file(), p, {path_, p});
      std::vector<hsize_t> expected;
      for (const std::string& dim : full_dims(v)) expected.push_back(dimension_length(spec_, dim, h));
      if (h5::dataset_dims(d.get(), {path_, p}) != expected) {
        throw StoreError(path_, p, "the variable's shape does not match the store's dimensions");
      }
      var.paths.push_back(p);
    }
    var.file = file();
    var.store = path_;
    variables_.push_back(std::move(var));
  }
  done_ = h5::open_dataset(file(), names::kDone, {path_, "/done"});
  const engine::ConditionGrid g = spec_.grid();
  const std::vector<hsize_t> expected = {g.hulls(), g.headings(), g.froude_numbers(), g.steepnesses()};
  if (h5::dataset_dims(done_.get(), {path_, "/done"}) != expected) {
    throw StoreError(path_, "/done", "the variable's shape does not match the store's dimensions");
  }
}

void OpenStore::slab(const Variable& v, const engine::ConditionIndex& c, std::vector<hsize_t>& start,
                     std::vector<hsize_t>& count) const {
  start = slab_of(*v.descriptor, c);
  count.assign(start.size(), 1);
  for (const std::string& dim : v.descriptor->trailing_dims) {
    start.push_back(0);
    count.push_back(dimension_length(spec_, dim, c.hull));
  }
}

std::size_t OpenStore::slab_size(const Variable& v, std::size_t hull) const {
  std::size_t n = 1;
  for (const std::string& dim : v.descriptor->trailing_dims) n *= dimension_length(spec_, dim, hull);
  return n;
}

hid_t OpenStore::Variable::dataset(std::size_t hull) const {
  h5::Dataset& d = open_[slot(hull)];
  if (!d) d = h5::open_dataset(file, path(hull), {store, path(hull)});
  return d.get();
}

void OpenStore::close_datasets() const {
  for (const Variable& v : variables_)
    for (h5::Dataset& d : v.open_) d.reset();
}

void OpenStore::open_datasets(const std::vector<std::size_t>& hulls) const {
  close_datasets();
  for (const Variable& v : variables_) {
    if (v.descriptor->placement == Placement::root) {
      if (v.present(0)) (void)v.dataset(0);
      continue;
    }
    for (std::size_t h : hulls)
      if (v.present(h)) (void)v.dataset(h);
  }
}

std::vector<std::uint8_t> OpenStore::read_done() const {
  return h5::read_all_u8(done_.get(), {path_, "/done"});
}

std::vector<std::int8_t> OpenStore::read_status() const {
  h5::Dataset d = h5::open_dataset(file(), "status", {path_, "/status"});
  return h5::read_all_i8(d.get(), {path_, "/status"});
}

void OpenStore::flush() const {
  h5::check(H5Fflush(file(), H5F_SCOPE_GLOBAL), {path_, "/"}, "H5Fflush failed");
}

void OpenStore::fsync() const {
  const int fd = h5::file_descriptor(file(), {path_, "/"});
  if (::fsync(fd) != 0) {
    throw StoreError(path_, "", std::string("fsync failed: ") + std::strerror(errno));
  }
}

void OpenStore::close() {
  if (!file_) return;
  variables_.clear();
  done_.reset();
  // The close flushes. After a flush has failed once (a full disk, an I/O error) HDF5 1.10.8
  // cannot close the file any more ("H5C_set_slist_enabled: slist already enabled?"): it stays
  // half-open in the library until the process ends (hdf5.cpp turns off the atexit handler that
  // would crash on it). The file on disk keeps what the last successful flush wrote, as after a
  // kill, and the commit protocol makes every done flag there trustworthy.
  if (file_.close() < 0) {
    h5::fail({path_, "/"}, "closing the store failed; the file keeps what the last successful flush wrote");
  }
}

}  // namespace seasweep::io::detail
