#include "io/hdf5_writer.hpp"

#include <hdf5.h>
#include <sys/mman.h>  // memfd_create
#include <unistd.h>    // dup2, close

#include <algorithm>
#include <exception>
#include <memory>
#include <mutex>
#include <string_view>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace labrador::io {
namespace {

// Why the HDF5 call that just failed did: where a system call failed, its
// message ("No space left on device", which the file driver quotes in its
// error), else the innermost error HDF5 reported. Clears HDF5's error stack.
std::string failure_cause() {
  std::string cause;
  const auto innermost = [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
    std::string& text = *static_cast<std::string*>(out);
    const std::string_view desc = e->desc != nullptr ? e->desc : "";
    constexpr std::string_view quoted = "error message = '";
    if (const std::size_t at = desc.find(quoted); at != std::string_view::npos) {
      const std::size_t from = at + quoted.size();
      text = desc.substr(from, desc.find('\'', from) - from);
      return 1;  // the system's message: stop here
    }
    if (n == 0) text = desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &cause);
  H5Eclear2(H5E_DEFAULT);
  return cause.empty() ? std::string("HDF5 gave no reason") : cause;
}

// "No space left on device (HDF5 could not write a dataset)": the cause
// first, for the caller to put after the file's name.
[[noreturn]] void fail(const char* what) {
  throw std::runtime_error(failure_cause() + " (HDF5 could not " + what + ")");
}

// An HDF5 identifier, closed when it goes out of scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const char* what) : id_(id), close_(close) {
    if (id_ < 0) fail(what);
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
  if (status < 0) fail(what);
}

// The file being written, created only where none exists (H5F_ACC_EXCL:
// O_EXCL, so a file or a planted symbolic link at the path is refused, not
// followed or overwritten).
//
// A full disk: once a flush of HDF5's metadata has failed, HDF5 1.10 cannot
// close the file (its metadata cache is left mid-flush, so every later flush
// fails), keeps its identifier with its state half freed, and its clean-up
// at exit crashes on it. So the library is asked not to clean up at exit
// (start_hdf5; the writers close everything they open), and a file given up
// on — closed while an exception unwinds — has its descriptor pointed at an
// anonymous memory file first: what the close still writes goes nowhere, and
// the disk space of the unfinished file, which the caller removes, is freed.
class File {
 public:
  File(const std::filesystem::path& path, hid_t fapl)
      : handle_(H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, fapl), H5Fclose, "create the file") {}
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File() {
    if (std::uncaught_exceptions() > unwinding_) discard_writes();
  }
  operator hid_t() const noexcept { return handle_; }  // NOLINT: used as the C API's hid_t

 private:
  void discard_writes() const noexcept {
    void* fd = nullptr;
    const int scratch = ::memfd_create("labrador-unfinished-h5", MFD_CLOEXEC);
    if (scratch < 0) return;
    if (H5Fget_vfd_handle(handle_, H5P_DEFAULT, &fd) >= 0 && fd != nullptr) ::dup2(scratch, *static_cast<int*>(fd));
    ::close(scratch);
    H5Eclear2(H5E_DEFAULT);
  }

  Handle handle_;
  int unwinding_ = std::uncaught_exceptions();
};

// Creation properties of a group or dataset (`cls`) that store no
// modification time, so that the same run writes the same bytes.
Handle creation_properties(hid_t cls) {
  Handle p(H5Pcreate(cls), H5Pclose, "create object properties");
  check(H5Pset_obj_track_times(p, false), "switch off modification times");
  return p;
}

// A scalar string: an attribute of `object`, or a dataset under `parent`.
// Variable-length UTF-8 text, the type of every text dataset and attribute.
Handle utf8_string_type() {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose, "create a string type");
  check(H5Tset_size(t, H5T_VARIABLE), "size a string type");
  check(H5Tset_cset(t, H5T_CSET_UTF8), "set a string type's character set");
  return t;
}

// A group that lists its members in the order they were written (h5py and
// pandas show the columns as the CSV has them).
Handle ordered_group(hid_t file, const char* name) {
  const Handle gcpl = creation_properties(H5P_GROUP_CREATE);
  check(H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED), "track creation order");
  return Handle(H5Gcreate2(file, name, H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose, "create a group");
}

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
  // One string is converted: HDF5's default 1 MiB conversion buffer, cleared
  // for every write, cost more than the rest of the file's metadata.
  Handle dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose, "create transfer properties");
  check(H5Pset_buffer(dxpl, 4096, nullptr, nullptr), "size the conversion buffer");
  check(H5Dwrite(d, string_type, H5S_ALL, H5S_ALL, dxpl, &data), "write a text dataset");
}

// One dataset: time, a train signal (1-D), or a vehicle or wheelset signal
// at each recorded place (2-D, a column per place): `width` columns of a row
// as stored from `first` (0: time).
struct Series {
  std::string name;  // "time", "speed", "ws.creepage"
  std::string_view unit;
  std::string_view meaning;
  bool per_place = false;
  std::size_t first = 0;
  std::size_t width = 1;
  std::vector<std::string> column_names;  // per_place only: "ws3.creepage", …
};

// "ws3.creepage" → "ws.creepage": the dataset of a signal at every place.
std::string per_place_name(const std::string& column) {
  const std::size_t dot = column.find('.');
  std::string place = column.substr(0, dot);
  std::erase_if(place, [](char c) { return c >= '0' && c <= '9'; });
  return place + column.substr(dot);
}

// The datasets in recording order. output_selection records a signal's
// places side by side, so each dataset is a block of adjacent columns.
std::vector<Series> series_of(const Recorder& rec) {
  std::vector<Series> out{{"time", "s", "Time of the sample", false, 0, 1, {}}};
  const Signal* last = nullptr;
  for (std::size_t c = 0; c < rec.columns().size(); ++c) {
    const Column& column = rec.columns()[c];
    const Signal* signal = column.signal;
    const bool per_place = signal->scope != SignalScope::train;
    if (per_place && signal == last) {
      ++out.back().width;
    } else {
      const std::string name = per_place ? per_place_name(column.name) : column.name;
      if (std::any_of(out.begin(), out.end(), [&](const Series& s) { return s.name == name; }))
        throw std::logic_error("HDF5: the columns of " + name + " are not side by side");
      out.push_back({name, signal->unit, signal->meaning, per_place, c + 1, 1, {}});
    }
    if (per_place) out.back().column_names.push_back(column.name);
    last = signal;
  }
  return out;
}

// A 1-D array of strings as attribute `name` of `object`.
void write_names(hid_t object, const char* name, const std::vector<std::string>& names, hid_t string_type) {
  std::vector<const char*> data;
  for (const std::string& n : names) data.push_back(n.c_str());
  const hsize_t dims[1] = {data.size()};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose, "create a dataspace");
  Handle a(H5Acreate2(object, name, string_type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, "create an attribute");
  check(H5Awrite(a, string_type, data.data()), "write an attribute");
}

// Before any other HDF5 call of the process: no clean-up at exit (File).
void start_hdf5() {
  static const bool started = (H5dont_atexit(), true);
  (void)started;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // failures are reported by the exception, not printed
}

// Not every HDF5 build is thread-safe, and the thread-safe ones serialise
// their calls anyway: one file at a time (runs of `labrador run -j` write
// in parallel).
std::mutex hdf5_mutex;

// Rows gathered per pass: about 1 MiB of them, read once, in order, and
// written as one slab of each dataset. Measured for the 4-car stop
// (bench/output_bench.cpp --only hdf5, CPU): 64 KiB and 256 KiB cost 2.3× and
// 1.4× as much (more, smaller writes), 4 MiB 1.7× (a fresh mapping to fault in).
constexpr std::size_t block_doubles = std::size_t{1} << 17;

}  // namespace

void write_timeseries_hdf5(const Recorder& rec, std::string_view summary_json, std::string_view scenario_toml,
                           const std::filesystem::path& path) {
  const std::lock_guard lock(hdf5_mutex);
  start_hdf5();

  // Each dataset is written in slabs far larger than HDF5's sieve buffer
  // would help with; without it the data goes straight to the file instead of
  // through a 1 MiB buffer cleared for every dataset.
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "create file access properties");
  check(H5Pset_sieve_buf_size(fapl, 0), "switch off the sieve buffer");
  const File file(path, fapl);

  const Handle string_type = utf8_string_type();
  Handle scalar(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar dataspace");
  const Handle group = ordered_group(file, "timeseries");
  // Every value is written once: no fill values first.
  const Handle dcpl = creation_properties(H5P_DATASET_CREATE);
  check(H5Pset_fill_time(dcpl, H5D_FILL_TIME_NEVER), "disable fill values");

  const std::size_t rows = rec.rows();
  const std::vector<Series> series = series_of(rec);
  std::vector<Handle> datasets;
  std::vector<Handle> file_spaces;
  for (const Series& s : series) {
    const hsize_t dims[2] = {rows, s.width};
    Handle& space =
        file_spaces.emplace_back(H5Screate_simple(s.per_place ? 2 : 1, dims, nullptr), H5Sclose, "create a dataspace");
    const Handle& d =
        datasets.emplace_back(H5Dcreate2(group, s.name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                              H5Dclose, "create a dataset");
    write_attribute(d, "unit", s.unit, string_type, scalar);
    write_attribute(d, "meaning", s.meaning, string_type, scalar);
    if (s.per_place) write_names(d, "columns", s.column_names, string_type);
  }

  // The row-major rows are gathered a block at a time into each dataset's
  // slab [rows of the block, its columns], which is contiguous in the file.
  const std::size_t row_length = rec.columns().size() + 1;
  const std::size_t block_rows = std::max<std::size_t>(1, block_doubles / row_length);
  // Every element is copied in before it is written: no zeroing first.
  const auto buffer = std::make_unique_for_overwrite<double[]>(std::min(block_rows, rows) * row_length);
  for (std::size_t r0 = 0; r0 < rows; r0 += block_rows) {
    const std::size_t n = std::min(block_rows, rows - r0);
    double* slab = buffer.get();
    for (const Series& s : series) {
      for (std::size_t r = 0; r < n; ++r) std::copy_n(rec.row(r0 + r).data() + s.first, s.width, slab + r * s.width);
      slab += n * s.width;
    }
    slab = buffer.get();
    for (std::size_t k = 0; k < series.size(); ++k) {
      const hsize_t start[2] = {r0, 0};
      const hsize_t count[2] = {n, series[k].width};
      check(H5Sselect_hyperslab(file_spaces[k], H5S_SELECT_SET, start, nullptr, count, nullptr), "select rows");
      const hsize_t values[1] = {n * count[1]};
      Handle memory(H5Screate_simple(1, values, nullptr), H5Sclose, "create a dataspace");
      check(H5Dwrite(datasets[k], H5T_NATIVE_DOUBLE, memory, file_spaces[k], H5P_DEFAULT, slab), "write a dataset");
      slab += values[0];
    }
  }
  write_text(file, "summary", summary_json, string_type, scalar);
  write_text(file, "scenario", scenario_toml, string_type, scalar);
  check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush the file");
}

struct Hdf5Table::Open {
  std::lock_guard<std::mutex> lock{hdf5_mutex};
  bool started = (start_hdf5(), true);
  File file;
  Handle string_type = utf8_string_type();
  Handle scalar{H5Screate(H5S_SCALAR), H5Sclose, "create a scalar dataspace"};
  Handle space;
  std::vector<Handle> datasets;
  hsize_t rows = 0;
  hsize_t at = 0;  // rows written

  Open(const std::filesystem::path& path, hsize_t n)
      : file(path, small_cache()), space(H5Screate_simple(1, &n, nullptr), H5Sclose, "create a dataspace"), rows(n) {}

  // Memory flat in the table's length (heaptrack, a 19,200-row runs.h5):
  // the text values live in HDF5's global heap, whose collections stay in
  // the metadata cache (up to 32 MiB by default), so it is kept to 1 MiB;
  // each dataset's sieve buffer held a slab of its own, so there is none
  // (the slabs go straight to the file); and write() empties HDF5's free lists.
  static Handle small_cache() {
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "create file access properties");
    check(H5Pset_sieve_buf_size(fapl, 0), "switch off the sieve buffer");
    H5AC_cache_config_t config;
    config.version = H5AC__CURR_CACHE_CONFIG_VERSION;
    check(H5Pget_mdc_config(fapl, &config), "read the metadata cache's settings");
    config.set_initial_size = true;
    config.initial_size = std::size_t{1} << 20;
    config.min_size = std::size_t{1} << 18;
    config.max_size = std::size_t{1} << 20;
    check(H5Pset_mdc_config(fapl, &config), "size the metadata cache");
    return fapl;
  }
};

Hdf5Table::Hdf5Table(const std::filesystem::path& path, std::string_view group, const std::vector<Hdf5Column>& columns,
                     std::size_t rows)
    : open_(std::make_unique<Open>(path, rows)) {
  Open& o = *open_;
  const Handle g = ordered_group(o.file, std::string(group).c_str());
  const Handle dcpl = creation_properties(H5P_DATASET_CREATE);
  for (const Hdf5Column& c : columns) {
    o.datasets.emplace_back(H5Dcreate2(g, c.name.c_str(), c.text ? hid_t(o.string_type) : H5T_IEEE_F64LE, o.space,
                                       H5P_DEFAULT, dcpl, H5P_DEFAULT),
                            H5Dclose, "create a dataset");
    if (!c.unit.empty()) write_attribute(o.datasets.back(), "unit", c.unit, o.string_type, o.scalar);
  }
}

Hdf5Table::~Hdf5Table() = default;

void Hdf5Table::write(const std::vector<Hdf5Column>& block) {
  Open& o = *open_;
  if (block.empty()) return;
  const hsize_t n = block.front().text ? block.front().texts.size() : block.front().numbers.size();
  if (n == 0) return;
  if (o.at + n > o.rows) throw std::logic_error("HDF5: more rows than the table has");
  // The block as a slab of every dataset, from row `at`.
  const hsize_t start[1] = {o.at}, count[1] = {n};
  const Handle memory(H5Screate_simple(1, count, nullptr), H5Sclose, "create a dataspace");
  check(H5Sselect_hyperslab(o.space, H5S_SELECT_SET, start, nullptr, count, nullptr), "select rows");
  for (std::size_t k = 0; k < block.size(); ++k) {
    if (block[k].text) {
      std::vector<const char*> data;
      for (const std::string& t : block[k].texts) data.push_back(t.c_str());
      check(H5Dwrite(o.datasets[k], o.string_type, memory, o.space, H5P_DEFAULT, data.data()), "write a dataset");
    } else {
      check(H5Dwrite(o.datasets[k], H5T_NATIVE_DOUBLE, memory, o.space, H5P_DEFAULT, block[k].numbers.data()),
            "write a dataset");
    }
  }
  o.at += n;
  check(H5garbage_collect(), "free its free lists");
}

void Hdf5Table::finish(const std::vector<std::pair<std::string, std::string>>& texts) {
  Open& o = *open_;
  for (const auto& [name, t] : texts) write_text(o.file, name.c_str(), t, o.string_type, o.scalar);
  check(H5Fflush(o.file, H5F_SCOPE_GLOBAL), "flush the file");
}

}  // namespace labrador::io
