#include "io/hdf5_writer.hpp"

#include <hdf5.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace labrador::io {
namespace {

// An HDF5 identifier, closed when it goes out of scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const char* what) : id_(id), close_(close) {
    if (id_ < 0) throw std::runtime_error(std::string("HDF5: cannot ") + what);
  }
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)), close_(other.close_) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  operator hid_t() const noexcept { return id_; }  // NOLINT: used as the C API's hid_t

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const char* what) {
  if (status < 0) throw std::runtime_error(std::string("HDF5: cannot ") + what);
}

// Creation properties of a group or dataset (`cls`) that store no
// modification time, so that the same run writes the same bytes.
Handle creation_properties(hid_t cls) {
  Handle p(H5Pcreate(cls), H5Pclose, "create object properties");
  check(H5Pset_obj_track_times(p, false), "switch off modification times");
  return p;
}

// A scalar string: an attribute of `object`, or a dataset under `parent`.
void write_attribute(hid_t object, const char* name, std::string_view text, hid_t string_type, hid_t scalar) {
  const std::string value(text);
  const char* data = value.c_str();
  Handle a(H5Acreate2(object, name, string_type, scalar, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, "create an attribute");
  check(H5Awrite(a, string_type, &data), "write an attribute");
}

void write_text(hid_t parent, const char* name, std::string_view text, hid_t string_type, hid_t scalar) {
  const std::string value(text);
  const char* data = value.c_str();
  const Handle dcpl = creation_properties(H5P_DATASET_CREATE);
  Handle d(H5Dcreate2(parent, name, string_type, scalar, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose,
           "create a text dataset");
  check(H5Dwrite(d, string_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &data), "write a text dataset");
}

// Not every HDF5 build is thread-safe, and the thread-safe ones serialise
// their calls anyway: one file at a time (runs of `labrador run -j` write
// in parallel).
std::mutex hdf5_mutex;

}  // namespace

void write_timeseries_hdf5(const Recorder& rec, std::string_view summary_json, std::string_view scenario_toml,
                           const std::filesystem::path& path) {
  const std::lock_guard lock(hdf5_mutex);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // failures are reported by the exception, not printed

  const std::size_t rows = rec.rows();
  const std::size_t series = rec.columns().size() + 1;  // time, then each column: a row as stored
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create the file");

  Handle string_type(H5Tcopy(H5T_C_S1), H5Tclose, "create a string type");
  check(H5Tset_size(string_type, H5T_VARIABLE), "size a string type");
  check(H5Tset_cset(string_type, H5T_CSET_UTF8), "set a string type's character set");
  Handle scalar(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar dataspace");
  const Handle gcpl = creation_properties(H5P_GROUP_CREATE);
  check(H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED), "track creation order");
  Handle group(H5Gcreate2(file, "timeseries", H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose, "create /timeseries");

  const hsize_t dims[1] = {rows};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose, "create a dataspace");
  // Every value is written once: no fill values first.
  const Handle dcpl = creation_properties(H5P_DATASET_CREATE);
  check(H5Pset_fill_time(dcpl, H5D_FILL_TIME_NEVER), "disable fill values");

  // The series are gathered from the row-major rows eight at a time (a
  // cache line of each row) into column buffers, each written whole. The
  // buffers are small enough to come from the heap: fresh memory is
  // page-faulted in, which costs more than the copy.
  std::vector<const double*> row(rows);
  for (std::size_t r = 0; r < rows; ++r) row[r] = rec.row(r).data();
  constexpr std::size_t tile = 8;  // doubles in a cache line
  std::vector<std::vector<double>> columns(tile, std::vector<double>(rows));
  for (std::size_t s = 0; s < series; ++s) {
    if (s % tile == 0) {
      const std::size_t n = std::min(tile, series - s);
      for (std::size_t r = 0; r < rows; ++r) {
        const double* x = row[r] + s;
        for (std::size_t k = 0; k < n; ++k) columns[k][r] = x[k];
      }
    }
    const std::vector<double>& column = columns[s % tile];
    const bool is_time = s == 0;
    const std::string name = is_time ? "time" : rec.columns()[s - 1].name;
    Handle d(H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose,
             "create a dataset");
    check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, column.data()), "write a dataset");
    write_attribute(d, "unit", is_time ? "s" : rec.columns()[s - 1].signal->unit, string_type, scalar);
    write_attribute(d, "meaning", is_time ? "Time of the sample" : rec.columns()[s - 1].signal->meaning, string_type,
                    scalar);
  }
  write_text(file, "summary", summary_json, string_type, scalar);
  write_text(file, "scenario", scenario_toml, string_type, scalar);
  check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush the file");
}

void write_table_hdf5(std::string_view group_name, const std::vector<Hdf5Column>& columns,
                      const std::vector<std::pair<std::string, std::string>>& texts, const std::filesystem::path& path) {
  const std::lock_guard lock(hdf5_mutex);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create the file");
  Handle string_type(H5Tcopy(H5T_C_S1), H5Tclose, "create a string type");
  check(H5Tset_size(string_type, H5T_VARIABLE), "size a string type");
  check(H5Tset_cset(string_type, H5T_CSET_UTF8), "set a string type's character set");
  Handle scalar(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar dataspace");
  const Handle gcpl = creation_properties(H5P_GROUP_CREATE);
  check(H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED), "track creation order");
  const std::string gname(group_name);
  Handle group(H5Gcreate2(file, gname.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose, "create a group");
  const Handle dcpl = creation_properties(H5P_DATASET_CREATE);
  for (const Hdf5Column& c : columns) {
    const bool text = !c.texts.empty();
    const hsize_t dims[1] = {text ? c.texts.size() : c.numbers.size()};
    Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose, "create a dataspace");
    Handle d(H5Dcreate2(group, c.name.c_str(), text ? hid_t(string_type) : H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl,
                        H5P_DEFAULT),
             H5Dclose, "create a dataset");
    if (text) {
      std::vector<const char*> data;
      for (const std::string& t : c.texts) data.push_back(t.c_str());
      check(H5Dwrite(d, string_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write a dataset");
    } else {
      check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.numbers.data()), "write a dataset");
    }
    if (!c.unit.empty()) write_attribute(d, "unit", c.unit, string_type, scalar);
  }
  for (const auto& [name, t] : texts) write_text(file, name.c_str(), t, string_type, scalar);
  check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush the file");
}

}  // namespace labrador::io
