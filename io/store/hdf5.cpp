#include "io/store/hdf5.hpp"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <iterator>
#include <optional>
#include <string_view>

namespace seasweep::io::h5 {
namespace {

// The metadata cache of an open store (file_access_plist).
// Its memory is about 15 times its nominal size (HDF5 counts the entries' sizes on disk).
constexpr std::size_t kMetadataCacheBytes = 256u << 10;

herr_t collect_error(unsigned n, const H5E_error2_t* err, void* client) {
  auto* text = static_cast<std::string*>(client);
  if (n > 0) text->append("; ");
  text->append(err->func_name ? err->func_name : "?");
  text->append(": ");
  text->append(err->desc ? err->desc : "");
  char minor[128] = {0};
  if (H5Eget_msg(err->min_num, nullptr, minor, sizeof(minor)) > 0) {
    text->append(" (");
    text->append(minor);
    text->append(")");
  }
  return 0;
}

// HDF5 keeps freed blocks on free lists for reuse, by default up to 16 MiB of blocks and 1 MiB per
// list, which a store of many hulls fills once and then never reuses; a few hundred KiB serve the
// writer's steady state as well.
constexpr int kFreeListGlobalBytes = 1 << 18;
constexpr int kFreeListBytes = 1 << 16;

// HDF5 1.10.8 crashes (SEGV in H5F__close_cb) when its atexit handler closes a file whose
// H5Fclose failed earlier, e.g. on a full disk. The store never needs that handler: every handle
// is closed by RAII, and what the commit protocol flushed is on disk without it. So it is turned
// off before the library initialises (H5dont_atexit must precede every other HDF5 call), and the
// free-list limits are set with it.
const bool kNoAtexit = [] {
  H5dont_atexit();
  H5set_free_list_limits(kFreeListGlobalBytes, kFreeListBytes, kFreeListGlobalBytes, kFreeListBytes,
                         kFreeListGlobalBytes, kFreeListBytes);
  return true;
}();

}  // namespace

void silence_error_printing() noexcept {
  (void)kNoAtexit;
  // Debian's HDF5 is built thread-safe, so the automatic printing is a per-thread setting: the
  // sweep's writer runs on a oneTBB thread, where an unsilenced full disk printed ~70 lines of
  // HDF5-DIAG beside the one StoreError.
  thread_local bool silenced = false;
  if (!silenced) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    silenced = true;
  }
}

std::string take_error_stack() {
  std::string text;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_error, &text);
  H5Eclear2(H5E_DEFAULT);
  return text;
}

struct SystemError {
  int code = 0;
  std::string message;
};

// HDF5's stack spells a system error "errno = N, error message = 'TEXT'".
std::optional<SystemError> system_error_in(const std::string& stack) {
  static constexpr std::string_view kErrno = "errno = ", kMessage = ", error message = '";
  const std::size_t at = stack.find(kErrno);
  if (at == std::string::npos) return std::nullopt;
  std::size_t digits = at + kErrno.size(), end = digits;
  while (end < stack.size() && std::isdigit(static_cast<unsigned char>(stack[end]))) ++end;
  if (end == digits || stack.compare(end, kMessage.size(), kMessage) != 0) return std::nullopt;
  const std::size_t text = end + kMessage.size(), close = stack.find('\'', text);
  if (close == std::string::npos) return std::nullopt;
  return SystemError{std::stoi(stack.substr(digits, end - digits)), stack.substr(text, close - text)};
}

void fail(const Where& where, const std::string& what) {
  const std::string stack = take_error_stack();
  // A system error (a full disk, an I/O error, a read-only file system) is reported once, as the
  // system says it, with what it means for the store; the HDF5 stack would repeat it per layer.
  if (const std::optional<SystemError> e = system_error_in(stack)) {
    std::string text = what + ": " + e->message + " (errno " + std::to_string(e->code) + ")";
    if (e->code == ENOSPC || e->code == EDQUOT) {
      text +=
          "; the disk is full: every condition committed before stays valid; free space, then rerun with "
          "--resume";
    } else if (e->code == EIO) {
      text += "; an I/O error: check the disk; every condition committed before stays valid";
    }
    throw StoreError(where.file, where.path, text);
  }
  if (stack.find("Fletcher32 checksum") != std::string::npos ||
      stack.find("data error detected by") != std::string::npos) {
    throw StoreError(
        where.file, where.path,
        what + ": the data on disk are corrupt (a chunk failed its Fletcher32 checksum) [HDF5: " + stack +
            "]");
  }
  throw StoreError(where.file, where.path, what + (stack.empty() ? std::string() : " [HDF5: " + stack + "]"));
}

const ElementTraits& element_traits(ElementType type) {
  // In the order of ElementType; built on first use, as the H5T_* names are read from the library.
  static const ElementTraits kTraits[] = {
      {sizeof(double), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE},
      {sizeof(float), H5T_IEEE_F32LE, H5T_NATIVE_FLOAT},
      {sizeof(std::uint8_t), H5T_STD_U8LE, H5T_NATIVE_UINT8},
      {sizeof(std::int8_t), H5T_STD_I8LE, H5T_NATIVE_INT8},
      {sizeof(std::int32_t), H5T_STD_I32LE, H5T_NATIVE_INT32},
      {sizeof(char*), H5I_INVALID_HID, H5I_INVALID_HID},
  };
  static_assert(std::size(kTraits) == static_cast<std::size_t>(ElementType::text) + 1);
  return kTraits[static_cast<std::size_t>(type)];
}

Datatype file_type(ElementType type) {
  if (type == ElementType::text) return vlen_string_type();
  return Datatype(check_id(H5Tcopy(element_traits(type).file), {}, "H5Tcopy"));
}

hid_t native_type(ElementType type) { return element_traits(type).native; }

Datatype vlen_string_type() {
  Datatype t(check_id(H5Tcopy(H5T_C_S1), {}, "H5Tcopy(H5T_C_S1)"));
  check(H5Tset_size(t.get(), H5T_VARIABLE), {}, "H5Tset_size(H5T_VARIABLE)");
  check(H5Tset_cset(t.get(), H5T_CSET_UTF8), {}, "H5Tset_cset(UTF8)");
  return t;
}

Datatype fixed_string_type(std::size_t size) {
  Datatype t(check_id(H5Tcopy(H5T_C_S1), {}, "H5Tcopy(H5T_C_S1)"));
  check(H5Tset_size(t.get(), size == 0 ? 1 : size), {}, "H5Tset_size");
  check(H5Tset_strpad(t.get(), H5T_STR_NULLTERM), {}, "H5Tset_strpad");
  check(H5Tset_cset(t.get(), H5T_CSET_ASCII), {}, "H5Tset_cset(ASCII)");
  return t;
}

PropertyList file_create_plist(const Where& where) {
  PropertyList p(check_id(H5Pcreate(H5P_FILE_CREATE), where, "H5Pcreate(H5P_FILE_CREATE)"));
  check(H5Pset_link_creation_order(p.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED), where,
        "H5Pset_link_creation_order");
  check(H5Pset_attr_creation_order(p.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED), where,
        "H5Pset_attr_creation_order");
  return p;
}

PropertyList file_access_plist(const Where& where) {
  PropertyList p(check_id(H5Pcreate(H5P_FILE_ACCESS), where, "H5Pcreate(H5P_FILE_ACCESS)"));
  check(H5Pset_fapl_sec2(p.get()), where, "H5Pset_fapl_sec2");
  // The 1.8 format as the lower bound (dense attribute storage, creation order; superblock v2,
  // which has no file-consistency flags, so a killed writer leaves no flag that needs h5clear);
  // the upper bound allows the 1.10 virtual-dataset layout for merge masters.
  check(H5Pset_libver_bounds(p.get(), H5F_LIBVER_V18, H5F_LIBVER_LATEST), where, "H5Pset_libver_bounds");
  // Lock the file where the file system supports it; do not fail where it does not (NFS).
  check(H5Pset_file_locking(p.get(), true, true), where, "H5Pset_file_locking");
  // A bounded metadata cache. HDF5's default grows to 32 MiB while the layout of many hulls is
  // written (thousands of object headers and B-tree nodes, each touched once); the writer's working
  // set, the per-condition variables' headers and chunk indices, is far smaller (issue #17).
  H5AC_cache_config_t cache;
  cache.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  check(H5Pget_mdc_config(p.get(), &cache), where, "H5Pget_mdc_config");
  cache.set_initial_size = true;
  cache.initial_size = kMetadataCacheBytes;
  cache.min_size = kMetadataCacheBytes / 2;
  cache.max_size = kMetadataCacheBytes;
  check(H5Pset_mdc_config(p.get(), &cache), where, "H5Pset_mdc_config");
  return p;
}

PropertyList group_create_plist(const Where& where) {
  PropertyList p(check_id(H5Pcreate(H5P_GROUP_CREATE), where, "H5Pcreate(H5P_GROUP_CREATE)"));
  check(H5Pset_link_creation_order(p.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED), where,
        "H5Pset_link_creation_order");
  check(H5Pset_attr_creation_order(p.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED), where,
        "H5Pset_attr_creation_order");
  return p;
}

Dataspace simple_space(const std::vector<hsize_t>& dims, const Where& where) {
  return Dataspace(check_id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), where,
                            "H5Screate_simple"));
}

Dataspace scalar_space(const Where& where) {
  return Dataspace(check_id(H5Screate(H5S_SCALAR), where, "H5Screate(H5S_SCALAR)"));
}

bool link_exists(hid_t loc, const std::string& path) {
  // Check each component, as H5Lexists requires the intermediate links to exist.
  std::size_t pos = 0;
  while (pos <= path.size()) {
    std::size_t next = path.find('/', pos);
    if (next == std::string::npos) next = path.size();
    const std::string prefix = path.substr(0, next);
    if (!prefix.empty() && prefix != "/") {
      const htri_t e = H5Lexists(loc, prefix.c_str(), H5P_DEFAULT);
      if (e <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return false;
      }
    }
    pos = next + 1;
  }
  return true;
}

Group create_group(hid_t loc, const std::string& name, const Where& where) {
  PropertyList gcpl = group_create_plist(where);
  return Group(check_id(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), where,
                        "H5Gcreate2 failed"));
}

Group open_group(hid_t loc, const std::string& name, const Where& where) {
  if (!link_exists(loc, name)) throw StoreError(where.file, where.path, "missing group '" + name + "'");
  return Group(check_id(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), where, "H5Gopen2 failed"));
}

Dataset open_dataset(hid_t loc, const std::string& name, const Where& where) {
  if (!link_exists(loc, name)) throw StoreError(where.file, where.path, "missing variable '" + name + "'");
  return Dataset(check_id(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), where, "H5Dopen2 failed"));
}

std::vector<hsize_t> dataset_dims(hid_t dataset, const Where& where) {
  Dataspace space(check_id(H5Dget_space(dataset), where, "H5Dget_space"));
  const int rank = check(H5Sget_simple_extent_ndims(space.get()), where, "H5Sget_simple_extent_ndims");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0)
    check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), where, "H5Sget_simple_extent_dims");
  return dims;
}

namespace {

void replace_attribute(hid_t obj, const std::string& name, const Where& where) {
  const htri_t e = check_tri(H5Aexists(obj, name.c_str()), where, "H5Aexists");
  if (e > 0) check(H5Adelete(obj, name.c_str()), where, "H5Adelete");
}

void write_numeric_attribute(hid_t obj, const std::string& name, hid_t file_t, hid_t mem_t, const void* data,
                             std::size_t n, bool scalar, const Where& where) {
  replace_attribute(obj, name, where);
  Dataspace space = scalar ? scalar_space(where) : simple_space({static_cast<hsize_t>(n)}, where);
  Attribute a(check_id(H5Acreate2(obj, name.c_str(), file_t, space.get(), H5P_DEFAULT, H5P_DEFAULT), where,
                       ("H5Acreate2(" + name + ")").c_str()));
  check(H5Awrite(a.get(), mem_t, data), where, ("H5Awrite(" + name + ")").c_str());
}

}  // namespace

void write_attribute(hid_t obj, const std::string& name, const std::string& text, const Where& where) {
  replace_attribute(obj, name, where);
  Datatype t = fixed_string_type(text.size());
  // ASCII like netCDF-C's NC_CHAR, unless the text is not ASCII (a config with "λ/H" in a
  // comment): then UTF-8, so that h5py and h5netcdf decode it as such.
  for (unsigned char c : text) {
    if (c >= 0x80) {
      check(H5Tset_cset(t.get(), H5T_CSET_UTF8), where, "H5Tset_cset(UTF8)");
      break;
    }
  }
  Dataspace space = scalar_space(where);
  Attribute a(check_id(H5Acreate2(obj, name.c_str(), t.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), where,
                       ("H5Acreate2(" + name + ")").c_str()));
  std::vector<char> buffer(text.size() == 0 ? 1 : text.size(), '\0');
  std::memcpy(buffer.data(), text.data(), text.size());
  check(H5Awrite(a.get(), t.get(), buffer.data()), where, ("H5Awrite(" + name + ")").c_str());
}

void write_attribute(hid_t obj, const std::string& name, double value, const Where& where) {
  write_numeric_attribute(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, 1, true, where);
}

void write_attribute(hid_t obj, const std::string& name, std::int64_t value, const Where& where) {
  write_numeric_attribute(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value, 1, true, where);
}

void write_attribute(hid_t obj, const std::string& name, const std::vector<double>& values,
                     const Where& where) {
  write_numeric_attribute(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), values.size(), false,
                          where);
}

void write_attribute(hid_t obj, const std::string& name, ElementType type, const std::vector<double>& values,
                     const Where& where) {
  Datatype ft = file_type(type);
  write_numeric_attribute(obj, name, ft.get(), H5T_NATIVE_DOUBLE, values.data(), values.size(), false, where);
}

bool has_attribute(hid_t obj, const std::string& name, const Where& where) {
  return check_tri(H5Aexists(obj, name.c_str()), where, "H5Aexists") > 0;
}

std::string read_text_attribute(hid_t obj, const std::string& name, const Where& where) {
  if (!has_attribute(obj, name, where))
    throw StoreError(where.file, where.path, "missing attribute '" + name + "'");
  Attribute a(check_id(H5Aopen(obj, name.c_str(), H5P_DEFAULT), where, "H5Aopen"));
  Datatype t(check_id(H5Aget_type(a.get()), where, "H5Aget_type"));
  if (H5Tget_class(t.get()) != H5T_STRING) {
    throw StoreError(where.file, where.path, "attribute '" + name + "' is not a string");
  }
  const htri_t is_vlen = check_tri(H5Tis_variable_str(t.get()), where, "H5Tis_variable_str");
  if (is_vlen > 0) {
    Datatype mem = vlen_string_type();
    check(H5Tset_cset(mem.get(), H5Tget_cset(t.get())), where, "H5Tset_cset");
    char* value = nullptr;
    check(H5Aread(a.get(), mem.get(), &value), where, ("H5Aread(" + name + ")").c_str());
    std::string out = value ? value : "";
    Dataspace space(check_id(H5Aget_space(a.get()), where, "H5Aget_space"));
    H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, &value);
    return out;
  }
  const std::size_t size = H5Tget_size(t.get());
  std::vector<char> buffer(size + 1, '\0');
  Datatype mem = fixed_string_type(size + 1);
  check(H5Tset_cset(mem.get(), H5Tget_cset(t.get())), where, "H5Tset_cset");  // no cset conversion exists
  check(H5Aread(a.get(), mem.get(), buffer.data()), where, ("H5Aread(" + name + ")").c_str());
  return std::string(buffer.data());
}

double read_double_attribute(hid_t obj, const std::string& name, const Where& where) {
  if (!has_attribute(obj, name, where))
    throw StoreError(where.file, where.path, "missing attribute '" + name + "'");
  Attribute a(check_id(H5Aopen(obj, name.c_str(), H5P_DEFAULT), where, "H5Aopen"));
  Dataspace space(check_id(H5Aget_space(a.get()), where, "H5Aget_space"));
  if (H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw StoreError(where.file, where.path, "attribute '" + name + "' is not a single number");
  }
  double value = 0.0;
  check(H5Aread(a.get(), H5T_NATIVE_DOUBLE, &value), where, ("H5Aread(" + name + ")").c_str());
  return value;
}

std::vector<double> read_doubles_attribute(hid_t obj, const std::string& name, const Where& where) {
  if (!has_attribute(obj, name, where))
    throw StoreError(where.file, where.path, "missing attribute '" + name + "'");
  Attribute a(check_id(H5Aopen(obj, name.c_str(), H5P_DEFAULT), where, "H5Aopen"));
  Dataspace space(check_id(H5Aget_space(a.get()), where, "H5Aget_space"));
  std::vector<double> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())));
  if (!values.empty())
    check(H5Aread(a.get(), H5T_NATIVE_DOUBLE, values.data()), where, ("H5Aread(" + name + ")").c_str());
  return values;
}

std::int64_t read_int_attribute(hid_t obj, const std::string& name, const Where& where) {
  if (!has_attribute(obj, name, where))
    throw StoreError(where.file, where.path, "missing attribute '" + name + "'");
  Attribute a(check_id(H5Aopen(obj, name.c_str(), H5P_DEFAULT), where, "H5Aopen"));
  Dataspace space(check_id(H5Aget_space(a.get()), where, "H5Aget_space"));
  if (H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw StoreError(where.file, where.path, "attribute '" + name + "' is not a single number");
  }
  std::int64_t value = 0;
  check(H5Aread(a.get(), H5T_NATIVE_INT64, &value), where, ("H5Aread(" + name + ")").c_str());
  return value;
}

namespace {

Dataspace select_slab(hid_t dataset, const std::vector<hsize_t>& start, const std::vector<hsize_t>& count,
                      const Where& where) {
  Dataspace file_space(check_id(H5Dget_space(dataset), where, "H5Dget_space"));
  if (!start.empty()) {
    check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
          where, "H5Sselect_hyperslab");
  }
  return file_space;
}

Dataspace memory_space(const std::vector<hsize_t>& count, const Where& where) {
  return count.empty() ? scalar_space(where) : simple_space(count, where);
}

}  // namespace

void write_slab(hid_t dataset, hid_t mem_type, const std::vector<hsize_t>& start,
                const std::vector<hsize_t>& count, const void* data, const Where& where) {
  if (start.empty()) {  // the whole dataset
    check(H5Dwrite(dataset, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), where, "H5Dwrite failed");
    return;
  }
  Dataspace file_space = select_slab(dataset, start, count, where);
  Dataspace mem_space = memory_space(count, where);
  check(H5Dwrite(dataset, mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, data), where,
        "H5Dwrite failed");
}

void read_slab(hid_t dataset, hid_t mem_type, const std::vector<hsize_t>& start,
               const std::vector<hsize_t>& count, void* data, const Where& where) {
  if (start.empty()) {  // the whole dataset
    check(H5Dread(dataset, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), where, "H5Dread failed");
    return;
  }
  Dataspace file_space = select_slab(dataset, start, count, where);
  Dataspace mem_space = memory_space(count, where);
  check(H5Dread(dataset, mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, data), where,
        "H5Dread failed");
}

namespace {
template <typename T>
std::vector<T> read_all(hid_t dataset, hid_t mem_type, const Where& where) {
  const std::vector<hsize_t> dims = dataset_dims(dataset, where);
  std::size_t n = 1;
  for (hsize_t d : dims) n *= static_cast<std::size_t>(d);
  std::vector<T> out(n);
  if (n > 0)
    check(H5Dread(dataset, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), where, "H5Dread failed");
  return out;
}
}  // namespace

std::vector<double> read_all_doubles(hid_t dataset, const Where& where) {
  return read_all<double>(dataset, H5T_NATIVE_DOUBLE, where);
}
std::vector<std::uint8_t> read_all_u8(hid_t dataset, const Where& where) {
  return read_all<std::uint8_t>(dataset, H5T_NATIVE_UINT8, where);
}
std::vector<std::int8_t> read_all_i8(hid_t dataset, const Where& where) {
  return read_all<std::int8_t>(dataset, H5T_NATIVE_INT8, where);
}

namespace {

std::vector<std::string> read_strings(hid_t dataset, hid_t file_space, hid_t mem_space, std::size_t n,
                                      const Where& where) {
  Datatype t(check_id(H5Dget_type(dataset), where, "H5Dget_type"));
  if (H5Tget_class(t.get()) != H5T_STRING)
    throw StoreError(where.file, where.path, "variable is not a string");
  std::vector<std::string> out;
  out.reserve(n);
  if (n == 0) return out;
  if (check_tri(H5Tis_variable_str(t.get()), where, "H5Tis_variable_str") > 0) {
    Datatype mem = vlen_string_type();
    check(H5Tset_cset(mem.get(), H5Tget_cset(t.get())), where, "H5Tset_cset");
    std::vector<char*> ptrs(n, nullptr);
    check(H5Dread(dataset, mem.get(), mem_space, file_space, H5P_DEFAULT, ptrs.data()), where,
          "H5Dread failed");
    for (char* p : ptrs) out.emplace_back(p ? p : "");
    Dataspace space(
        check_id(mem_space == H5S_ALL ? H5Dget_space(dataset) : H5Scopy(mem_space), where, "space"));
    H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, ptrs.data());
  } else {
    const std::size_t size = H5Tget_size(t.get());
    Datatype mem = fixed_string_type(size + 1);
    check(H5Tset_cset(mem.get(), H5Tget_cset(t.get())), where, "H5Tset_cset");
    std::vector<char> buffer(n * (size + 1), '\0');
    check(H5Dread(dataset, mem.get(), mem_space, file_space, H5P_DEFAULT, buffer.data()), where,
          "H5Dread failed");
    for (std::size_t i = 0; i < n; ++i) out.emplace_back(buffer.data() + i * (size + 1));
  }
  return out;
}

}  // namespace

std::vector<std::string> read_all_strings(hid_t dataset, const Where& where) {
  return read_strings(dataset, H5S_ALL, H5S_ALL, product(dataset_dims(dataset, where)), where);
}

void write_all_strings(hid_t dataset, const std::vector<std::string>& values, const Where& where) {
  std::vector<const char*> ptrs;
  ptrs.reserve(values.size());
  for (const std::string& s : values) ptrs.push_back(s.c_str());
  Datatype mem = vlen_string_type();
  check(H5Dwrite(dataset, mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()), where, "H5Dwrite failed");
}

void write_string_slab(hid_t dataset, const std::vector<hsize_t>& start, const std::vector<hsize_t>& count,
                       const std::vector<std::string>& values, const Where& where) {
  std::vector<const char*> ptrs;
  ptrs.reserve(values.size());
  for (const std::string& s : values) ptrs.push_back(s.c_str());
  Datatype mem = vlen_string_type();
  write_slab(dataset, mem.get(), start, count, ptrs.data(), where);
}

std::vector<std::string> read_string_slab(hid_t dataset, const std::vector<hsize_t>& start,
                                          const std::vector<hsize_t>& count, const Where& where) {
  Dataspace file_space = select_slab(dataset, start, count, where);
  Dataspace mem_space = memory_space(count, where);
  return read_strings(dataset, file_space.get(), mem_space.get(), product(count), where);
}

int file_descriptor(hid_t file, const Where& where) {
  void* handle = nullptr;
  check(H5Fget_vfd_handle(file, H5P_DEFAULT, &handle), where, "H5Fget_vfd_handle");
  if (handle == nullptr) throw StoreError(where.file, where.path, "the HDF5 driver gave no file descriptor");
  return *static_cast<int*>(handle);
}

std::size_t product(const std::vector<hsize_t>& v) {
  std::size_t n = 1;
  for (hsize_t d : v) n *= static_cast<std::size_t>(d);
  return n;
}

}  // namespace seasweep::io::h5
