// Thin RAII + helpers over the HDF5 C API, shared by the snapshot and checkpoint files.
//
// Every public io entry point creates an H5Session first: it serialises HDF5 calls (one
// library, many threads: solver writes while a view reads) and turns off HDF5's own error
// printing for this thread (the error stack is per thread in Debian's thread-safe build).
// Failures become exceptions carrying HDF5's innermost error message.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace bedlab::h5 {

class H5Session {
 public:
  H5Session();
 private:
  std::unique_lock<std::recursive_mutex> lock_;
};

// The innermost message on this thread's HDF5 error stack ("" if empty); clears the stack.
std::string last_error();

// Thrown by the helpers below; callers rethrow as InputError naming the file.
struct H5Failure {
  std::string what;
};
[[noreturn]] void fail(const std::string& what);

// Owns one hid_t; closes it with the matching H5?close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle() { reset(); }
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();      // close now, ignoring errors (close_file reports H5Fclose errors)
  hid_t release() { hid_t id = id_; id_ = H5I_INVALID_HID; return id; }
 private:
  hid_t id_ = H5I_INVALID_HID;
};

// Checked wrappers: throw H5Failure("<what>: <hdf5 message>") when HDF5 returns an error.
hid_t check(hid_t id, const std::string& what);
void check(herr_t status, const std::string& what);

// File access: the HDF5 1.8 file format (checksummed metadata, no "open for write" flag that
// a killed writer would leave set),
// optionally without file locking (readers must not block the run's writer).
Handle file_access(bool locking);
void close_file(Handle& file, const std::string& what);  // H5Fclose, checked

bool has_attr(hid_t obj, const std::string& name);
void write_attr(hid_t obj, const std::string& name, double v);
void write_attr(hid_t obj, const std::string& name, std::int64_t v);
void write_attr(hid_t obj, const std::string& name, const std::string& v);
void write_attr(hid_t obj, const std::string& name, const std::vector<double>& v);
double read_attr_double(hid_t obj, const std::string& name);
std::int64_t read_attr_int(hid_t obj, const std::string& name);
std::string read_attr_string(hid_t obj, const std::string& name);
std::vector<double> read_attr_doubles(hid_t obj, const std::string& name);

// How a dataset is stored. exact: the values' own type (float64, float32, int64). compact: for
// recordings that are shipped: integers as int32 (which must fit), real numbers as float32
// rounded to kCompactMantissaBits significant bits (relative error <= 2^-kCompactMantissaBits,
// "bit rounding", so that the zeroed low bits deflate), all shuffled and deflated. Both are read
// back through the same functions (HDF5 converts on read).
enum class Storage { exact, compact };
inline constexpr int kCompactMantissaBits = 12;
// x rounded to nearest with kCompactMantissaBits significant bits (NaN and Inf unchanged).
float round_mantissa(float x);

// Datasets are chunked (one chunk) with the Fletcher-32 filter, so a torn or zero-filled
// (truncated) chunk fails to read instead of returning garbage.
void write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const double* data,
                   Storage storage = Storage::exact);
void write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const float* data,
                   Storage storage = Storage::exact);
void write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const std::int64_t* data,
                   Storage storage = Storage::exact);
std::vector<hsize_t> dataset_dims(hid_t loc, const std::string& name);
int dataset_type_bytes(hid_t loc, const std::string& name);  // bytes per stored element
std::vector<double> read_doubles(hid_t loc, const std::string& name, std::vector<hsize_t>* dims = nullptr);
std::vector<float> read_floats(hid_t loc, const std::string& name, std::vector<hsize_t>* dims = nullptr);
std::vector<std::int64_t> read_ints(hid_t loc, const std::string& name, std::vector<hsize_t>* dims = nullptr);

bool has_link(hid_t loc, const std::string& name);
// Names of the links in a group, in increasing name order.
std::vector<std::string> link_names(hid_t group);

}  // namespace bedlab::h5
