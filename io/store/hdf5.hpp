#pragma once
// A thin RAII layer over the HDF5 C API (docs/store-schema.md). Each handle owns one hid_t and
// closes it in a noexcept destructor; handles are move-only. Every call whose result matters goes
// through check()/check_id(), which throw StoreError(file, hdf5 path, message) with the HDF5
// error-stack text folded into the message. The library's own error printing is silenced.
//
// Memory order: every buffer handed to HDF5 here is a dense C array in row-major order (the last
// dimension varies fastest), which is HDF5's dataspace order. A std::complex<double> array is
// read and written as a trailing dimension of length 2 (re, im), which is its layout in memory.
#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "io/errors.hpp"

namespace seasweep::io::h5 {

// Turns off HDF5's automatic error-stack printing for the default stack (idempotent).
void silence_error_printing() noexcept;

// The current HDF5 error stack as one line ("H5Dwrite: ...; H5D__write: ..."), then clears it.
std::string take_error_stack();

// Where an HDF5 call happens, for error messages: the file and the HDF5 path of the object.
struct Where {
  std::string file;
  std::string path;
};

[[noreturn]] void fail(const Where& where, const std::string& what);
inline hid_t check_id(hid_t id, const Where& where, const char* what) {
  if (id < 0) fail(where, what);
  return id;
}
inline herr_t check(herr_t status, const Where& where, const char* what) {
  if (status < 0) fail(where, what);
  return status;
}
inline htri_t check_tri(htri_t value, const Where& where, const char* what) {
  if (value < 0) fail(where, what);
  return value;
}

template <herr_t (*Close)(hid_t)>
class Handle {
 public:
  Handle() noexcept = default;
  explicit Handle(hid_t id) noexcept : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
    }
    return *this;
  }
  ~Handle() { reset(); }

  hid_t get() const noexcept { return id_; }
  bool valid() const noexcept { return id_ >= 0; }
  explicit operator bool() const noexcept { return valid(); }
  // Closes now, ignoring failure (destructor semantics).
  void reset() noexcept {
    if (id_ >= 0) {
      (void)Close(id_);
      H5Eclear2(H5E_DEFAULT);
    }
    id_ = H5I_INVALID_HID;
  }
  // Closes now and reports failure (a file close flushes, and that can fail).
  herr_t close() noexcept {
    herr_t status = 0;
    if (id_ >= 0) status = Close(id_);
    id_ = H5I_INVALID_HID;
    return status;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

using File = Handle<H5Fclose>;
using Group = Handle<H5Gclose>;
using Dataset = Handle<H5Dclose>;
using Dataspace = Handle<H5Sclose>;
using Datatype = Handle<H5Tclose>;
using PropertyList = Handle<H5Pclose>;
using Attribute = Handle<H5Aclose>;

// Element types the store uses.
enum class ElementType { f64, f32, u8, i8, i32, text };  // text: variable-length UTF-8 string

// What the store needs to know of an element type, in one table (element_traits).
struct ElementTraits {
  std::size_t bytes = 0;           // per element in memory (text: the char* of a variable-length string)
  hid_t file = H5I_INVALID_HID;    // the file type, little-endian standard (text: none, vlen_string_type)
  hid_t native = H5I_INVALID_HID;  // the native memory type (text: none)
};
const ElementTraits& element_traits(ElementType type);

// The file type (little-endian, standard) and the native memory type of an element type.
Datatype file_type(ElementType type);
hid_t native_type(ElementType type);           // not owned; text has no native type (use vlen_string_type)
Datatype vlen_string_type();                   // variable-length UTF-8 string (netCDF NC_STRING)
Datatype fixed_string_type(std::size_t size);  // fixed-length ASCII, NUL-terminated (netCDF NC_CHAR)

// Property lists with link and attribute creation order tracked and indexed (netCDF lists
// variables and attributes in creation order).
PropertyList file_create_plist(const Where& where);
PropertyList file_access_plist(const Where& where);  // sec2 driver, 1.8 lower format bound
PropertyList group_create_plist(const Where& where);

Dataspace simple_space(const std::vector<hsize_t>& dims, const Where& where);
Dataspace scalar_space(const Where& where);

bool link_exists(hid_t loc, const std::string& path);
Group create_group(hid_t loc, const std::string& name, const Where& where);
Group open_group(hid_t loc, const std::string& name, const Where& where);
Dataset open_dataset(hid_t loc, const std::string& name, const Where& where);
std::vector<hsize_t> dataset_dims(hid_t dataset, const Where& where);
// The number of elements of a dataset or slab of extent `dims`.
std::size_t product(const std::vector<hsize_t>& dims);

// Attributes. Text is a scalar fixed-length string (what netCDF-C writes for NC_CHAR).
void write_attribute(hid_t obj, const std::string& name, const std::string& text, const Where& where);
void write_attribute(hid_t obj, const std::string& name, double value, const Where& where);
void write_attribute(hid_t obj, const std::string& name, std::int64_t value, const Where& where);
void write_attribute(hid_t obj, const std::string& name, const std::vector<double>& values,
                     const Where& where);
void write_attribute(hid_t obj, const std::string& name, ElementType type, const std::vector<double>& values,
                     const Where& where);
bool has_attribute(hid_t obj, const std::string& name, const Where& where);
std::string read_text_attribute(hid_t obj, const std::string& name, const Where& where);  // fixed or vlen
double read_double_attribute(hid_t obj, const std::string& name, const Where& where);
std::vector<double> read_doubles_attribute(hid_t obj, const std::string& name, const Where& where);
std::int64_t read_int_attribute(hid_t obj, const std::string& name, const Where& where);

// Hyperslab I/O on a dataset: `start`/`count` in dataset index space; `data` row-major.
// Empty `start` and `count`: the whole dataset.
void write_slab(hid_t dataset, hid_t mem_type, const std::vector<hsize_t>& start,
                const std::vector<hsize_t>& count, const void* data, const Where& where);
void read_slab(hid_t dataset, hid_t mem_type, const std::vector<hsize_t>& start,
               const std::vector<hsize_t>& count, void* data, const Where& where);
// Whole-dataset I/O.
std::vector<double> read_all_doubles(hid_t dataset, const Where& where);
std::vector<std::uint8_t> read_all_u8(hid_t dataset, const Where& where);
std::vector<std::int8_t> read_all_i8(hid_t dataset, const Where& where);
std::vector<std::string> read_all_strings(hid_t dataset, const Where& where);  // vlen or fixed-length
void write_all_strings(hid_t dataset, const std::vector<std::string>& values, const Where& where);
// Variable-length strings on a slab.
void write_string_slab(hid_t dataset, const std::vector<hsize_t>& start, const std::vector<hsize_t>& count,
                       const std::vector<std::string>& values, const Where& where);
std::vector<std::string> read_string_slab(hid_t dataset, const std::vector<hsize_t>& start,
                                          const std::vector<hsize_t>& count, const Where& where);

// The file descriptor behind a file opened with the sec2 driver, for fsync(2).
int file_descriptor(hid_t file, const Where& where);

}  // namespace seasweep::io::h5
