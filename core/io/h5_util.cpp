#include "io/h5_util.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace bedlab::h5 {

namespace {
std::recursive_mutex& library_mutex() {
  static std::recursive_mutex m;
  return m;
}

herr_t collect_innermost(unsigned n, const H5E_error2_t* e, void* out) {
  // Walked upward: n == 0 is the innermost (most specific) error.
  if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
  return 0;
}

hsize_t element_count(const std::vector<hsize_t>& dims) {
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  return n;
}

void write_typed(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, hid_t mem_type,
                 hid_t file_type, const void* data, bool deflate = false) {
  Handle space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "dataspace " + name));
  Handle dcpl(check(H5Pcreate(H5P_DATASET_CREATE), "dataset properties"));
  std::vector<hsize_t> chunk(dims);
  for (hsize_t& c : chunk) c = std::max<hsize_t>(c, 1);
  check(H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data()), "chunk " + name);
  if (deflate) {
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0) fail("this HDF5 library has no deflate filter (" + name + ")");
    check(H5Pset_shuffle(dcpl), "shuffle filter " + name);
    check(H5Pset_deflate(dcpl, 6), "deflate filter " + name);
  }
  check(H5Pset_fletcher32(dcpl), "checksum filter " + name);
  Handle ds(check(H5Dcreate2(loc, name.c_str(), file_type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                  "create dataset '" + name + "'"));
  if (element_count(dims) > 0)
    check(H5Dwrite(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write dataset '" + name + "'");
}

template <class T>
std::vector<T> read_typed(hid_t loc, const std::string& name, hid_t mem_type, std::vector<hsize_t>* dims_out) {
  Handle ds(check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "open dataset '" + name + "'"));
  Handle space(check(H5Dget_space(ds), "dataspace of '" + name + "'"));
  int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) fail("rank of dataset '" + name + "'");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  std::vector<T> out(element_count(dims));
  if (!out.empty())
    check(H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read dataset '" + name + "'");
  if (dims_out) *dims_out = dims;
  return out;
}

Handle open_attr(hid_t obj, const std::string& name) {
  return Handle(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute '" + name + "'"));
}

void write_attr_raw(hid_t obj, const std::string& name, hid_t type, hid_t space, const void* data) {
  if (H5Aexists(obj, name.c_str()) > 0) check(H5Adelete(obj, name.c_str()), "replace attribute '" + name + "'");
  Handle a(check(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                 "create attribute '" + name + "'"));
  check(H5Awrite(a, type, data), "write attribute '" + name + "'");
}
}  // namespace

H5Session::H5Session() : lock_(library_mutex()) { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

std::string last_error() {
  std::string msg;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_innermost, &msg);
  H5Eclear2(H5E_DEFAULT);
  return msg;
}

void fail(const std::string& what) {
  std::string detail = last_error();
  throw H5Failure{detail.empty() ? what : what + ": " + detail};
}

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void Handle::reset() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE: H5Fclose(id_); break;
    case H5I_GROUP: H5Gclose(id_); break;
    case H5I_DATASET: H5Dclose(id_); break;
    case H5I_DATASPACE: H5Sclose(id_); break;
    case H5I_DATATYPE: H5Tclose(id_); break;
    case H5I_ATTR: H5Aclose(id_); break;
    case H5I_GENPROP_LST: H5Pclose(id_); break;
    default: break;
  }
  id_ = H5I_INVALID_HID;
}

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) fail(what);
  return id;
}

void check(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}

Handle file_access(bool locking) {
  Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "file access properties"));
  // The 1.8 format: checksummed object headers, but no superblock-v3 "open for write" flag,
  // which would make a file whose writer was killed unreadable until someone runs h5clear.
  check(H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18), "file format bounds");
  if (!locking) check(H5Pset_file_locking(fapl, false, true), "file locking");
  // Close everything with the file: a handle left open by mistake must not keep it unflushed.
  check(H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG), "close degree");
  return fapl;
}

void close_file(Handle& file, const std::string& what) {
  if (!file.valid()) return;
  check(H5Fclose(file.release()), what);
}

bool has_attr(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

void write_attr(hid_t obj, const std::string& name, double v) {
  Handle space(check(H5Screate(H5S_SCALAR), "scalar space"));
  write_attr_raw(obj, name, H5T_NATIVE_DOUBLE, space, &v);
}

void write_attr(hid_t obj, const std::string& name, std::int64_t v) {
  Handle space(check(H5Screate(H5S_SCALAR), "scalar space"));
  write_attr_raw(obj, name, H5T_NATIVE_INT64, space, &v);
}

void write_attr(hid_t obj, const std::string& name, const std::string& v) {
  Handle type(check(H5Tcopy(H5T_C_S1), "string type"));
  check(H5Tset_size(type, std::max<std::size_t>(v.size(), 1)), "string size");
  check(H5Tset_cset(type, H5T_CSET_UTF8), "string charset");
  check(H5Tset_strpad(type, H5T_STR_NULLPAD), "string padding");  // the size holds no terminator
  Handle space(check(H5Screate(H5S_SCALAR), "scalar space"));
  std::string padded = v.empty() ? std::string(1, '\0') : v;
  write_attr_raw(obj, name, type, space, padded.data());
}

void write_attr(hid_t obj, const std::string& name, const std::vector<double>& v) {
  hsize_t n = v.size();
  Handle space(check(H5Screate_simple(1, &n, nullptr), "vector space"));
  write_attr_raw(obj, name, H5T_NATIVE_DOUBLE, space, v.data());
}

double read_attr_double(hid_t obj, const std::string& name) {
  Handle a = open_attr(obj, name);
  double v = 0;
  check(H5Aread(a, H5T_NATIVE_DOUBLE, &v), "read attribute '" + name + "'");
  return v;
}

std::int64_t read_attr_int(hid_t obj, const std::string& name) {
  Handle a = open_attr(obj, name);
  Handle type(check(H5Aget_type(a), "type of attribute '" + name + "'"));
  if (H5Tget_class(type) != H5T_INTEGER) fail("attribute '" + name + "' is not an integer");
  std::int64_t v = 0;
  check(H5Aread(a, H5T_NATIVE_INT64, &v), "read attribute '" + name + "'");
  return v;
}

std::string read_attr_string(hid_t obj, const std::string& name) {
  Handle a = open_attr(obj, name);
  Handle type(check(H5Aget_type(a), "type of attribute '" + name + "'"));
  if (H5Tget_class(type) != H5T_STRING) fail("attribute '" + name + "' is not a string");
  if (H5Tis_variable_str(type) > 0) {
    char* s = nullptr;
    Handle mem(check(H5Tcopy(H5T_C_S1), "string type"));
    H5Tset_size(mem, H5T_VARIABLE);
    check(H5Aread(a, mem, &s), "read attribute '" + name + "'");
    std::string out = s ? s : "";
    H5free_memory(s);
    return out;
  }
  std::size_t size = H5Tget_size(type);
  std::string out(size, '\0');
  check(H5Aread(a, type, out.data()), "read attribute '" + name + "'");
  out.resize(out.find('\0') == std::string::npos ? size : out.find('\0'));
  return out;
}

std::vector<double> read_attr_doubles(hid_t obj, const std::string& name) {
  Handle a = open_attr(obj, name);
  Handle space(check(H5Aget_space(a), "space of attribute '" + name + "'"));
  hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) fail("size of attribute '" + name + "'");
  std::vector<double> v(static_cast<std::size_t>(n));
  if (n > 0) check(H5Aread(a, H5T_NATIVE_DOUBLE, v.data()), "read attribute '" + name + "'");
  return v;
}

float round_mantissa(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  if ((b & 0x7f800000u) == 0x7f800000u) return x;  // NaN, Inf
  constexpr int drop = 24 - kCompactMantissaBits;   // float32 holds 24 significant bits
  b += 1u << (drop - 1);                            // half an ulp of the kept bits: round to nearest
  b &= ~((1u << drop) - 1u);
  std::memcpy(&x, &b, sizeof b);
  return x;
}

namespace {
template <class T>
void write_compact_reals(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const T* data) {
  std::vector<float> v(element_count(dims));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = round_mantissa(static_cast<float>(data[i]));
  write_typed(loc, name, dims, H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, v.data(), true);
}
}  // namespace

void write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const double* data,
                   Storage storage) {
  if (storage == Storage::compact) return write_compact_reals(loc, name, dims, data);
  write_typed(loc, name, dims, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, data);
}
void write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const float* data,
                   Storage storage) {
  if (storage == Storage::compact) return write_compact_reals(loc, name, dims, data);
  write_typed(loc, name, dims, H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, data);
}
void write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const std::int64_t* data,
                   Storage storage) {
  const bool compact = storage == Storage::compact;
  if (compact)
    for (hsize_t i = 0, n = element_count(dims); i < n; ++i)
      if (data[i] < INT32_MIN || data[i] > INT32_MAX) fail("dataset '" + name + "': a value does not fit int32");
  write_typed(loc, name, dims, H5T_NATIVE_INT64, compact ? H5T_STD_I32LE : H5T_STD_I64LE, data, compact);
}

std::vector<hsize_t> dataset_dims(hid_t loc, const std::string& name) {
  Handle ds(check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "open dataset '" + name + "'"));
  Handle space(check(H5Dget_space(ds), "dataspace of '" + name + "'"));
  int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) fail("rank of dataset '" + name + "'");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

int dataset_type_bytes(hid_t loc, const std::string& name) {
  Handle ds(check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "open dataset '" + name + "'"));
  Handle type(check(H5Dget_type(ds), "type of '" + name + "'"));
  return static_cast<int>(H5Tget_size(type));
}

std::vector<double> read_doubles(hid_t loc, const std::string& name, std::vector<hsize_t>* dims) {
  return read_typed<double>(loc, name, H5T_NATIVE_DOUBLE, dims);
}
std::vector<float> read_floats(hid_t loc, const std::string& name, std::vector<hsize_t>* dims) {
  return read_typed<float>(loc, name, H5T_NATIVE_FLOAT, dims);
}
std::vector<std::int64_t> read_ints(hid_t loc, const std::string& name, std::vector<hsize_t>* dims) {
  return read_typed<std::int64_t>(loc, name, H5T_NATIVE_INT64, dims);
}

bool has_link(hid_t loc, const std::string& name) { return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0; }

std::vector<std::string> link_names(hid_t group) {
  std::vector<std::string> names;
  auto cb = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->push_back(name);
    return 0;
  };
  hsize_t idx = 0;
  check(H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &idx, cb, &names), "list group");
  return names;
}

}  // namespace bedlab::h5
