// The Green's functions' HDF5 container (green_store.hpp): atomic write, header and full read, with the
// format, dimension and checksum checks that name the file.
#include "roadvib/green/green_store.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "roadvib/common/error.hpp"

namespace roadvib::green {

namespace {

constexpr const char* kFormat = "roadvib-green-2";
constexpr const char* kUnits =
    "x_edges_m, load_x_m, x_m, receiver_distance_m, receiver_z_m: m; lag_s: s; displacement_m_per_N: m/N; "
    "velocity_m_s_per_N: m/s/N; acceleration_m_s2_per_N: m/s^2/N; track_y_m, twin_track_y_m, patch_length_m, patch_width_m, "
    "x_max_m: m; dt_s, step_dt_s, duration_s, pulse_half_length_s: s; fmax_hz, pulse_f_pass_hz, pulse_f_stop_hz: Hz";
constexpr const char* kDescription =
    "Surface response per newton of an x-invariant road to a band-limited vertical impulse on the line of "
    "surface nodes at x = load_x_m[class] (one per load class: the GLL nodes of the element [0, h] up to its "
    "middle), spread across a tyre patch's width about y = track_y_m (with a second line about y = "
    "twin_track_y_m, loaded with it, when that attribute is present), recorded at the element edges x = x_m and "
    "y = -receiver_distance_m, series [class][receiver][x][x y z][lag].";

/// One 5D dataset: its name and the first of its three components in TrackGreen::data.
struct Series5d {
  const char* name;
  std::size_t first_component;
};
constexpr std::array<Series5d, 3> kSeries{{{"displacement_m_per_N", 0},
                                           {"velocity_m_s_per_N", 3},
                                           {"acceleration_m_s2_per_N", 6}}};
constexpr std::size_t kXyz = 3;

/// Largest chunk in bytes: HDF5 stores a chunk's size in 32 bits (under 4 GiB) and the Fletcher-32 filter
/// appends 4 bytes; 2 GiB keeps well clear of both and of 32-bit signed sizes in filter code paths.
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{1} << 31;

/// An HDF5 call failed or the file's content is not what it should be; turned into InputError(file, what).
class Failure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The most specific message of HDF5's current error stack (empty when there is none).
std::string hdf5_detail() {
  std::string detail;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
        if (e->desc) *static_cast<std::string*>(out) = e->desc;
        return 1;  // the first frame walked upward is the innermost one: stop there
      },
      &detail);
  return detail;
}

[[noreturn]] void fail_hdf5(const std::string& what) {
  const std::string detail = hdf5_detail();
  H5Eclear2(H5E_DEFAULT);
  throw Failure(detail.empty() ? what : fmt::format("{} ({})", what, detail));
}

void check(herr_t rc, const std::string& what) {
  if (rc < 0) fail_hdf5(what);
}

/// Owns one hid_t and closes it with the matching H5?close.
template <herr_t (*Close)(hid_t)>
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, const std::string& what) : id_(id) {
    if (id_ < 0) fail_hdf5(what);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
    }
    return *this;
  }
  ~Handle() { reset(); }
  hid_t get() const { return id_; }
  /// Closes now, reporting a failure (a file's close writes what is still buffered).
  void close(const std::string& what) {
    const hid_t id = std::exchange(id_, H5I_INVALID_HID);
    if (id >= 0) check(Close(id), what);
  }

 private:
  void reset() {
    if (id_ >= 0) Close(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t id_ = H5I_INVALID_HID;
};

using File = Handle<H5Fclose>;
using Dataset = Handle<H5Dclose>;
using Attribute = Handle<H5Aclose>;
using Dataspace = Handle<H5Sclose>;
using Datatype = Handle<H5Tclose>;
using PropList = Handle<H5Pclose>;

/// Errors become our messages only (no HDF5 stack printed on stderr).
void quiet_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

Datatype utf8_string_type(std::size_t size, const std::string& what) {
  Datatype t(H5Tcopy(H5T_C_S1), what);
  check(H5Tset_size(t.get(), size), what);
  check(H5Tset_cset(t.get(), H5T_CSET_UTF8), what);
  return t;
}

/// What is inconsistent in the grids (empty when nothing): the same rules for writing and reading.
std::string grid_problem(const TrackGreen& g) {
  if (g.order < 1) return fmt::format("order is {}, expected a positive element order", g.order);
  if (g.x_edges_m.size() < 2)
    return fmt::format("x_edges_m has {} values, expected at least 2 (one element)", g.x_edges_m.size());
  const std::size_t n_x = recorded_edges(g.x_edges_m.size() - 1);
  if (g.x_m.size() != n_x)
    return fmt::format("x_m has {} values, expected {} (2 (x_edges_m {} - 1) + 1)", g.x_m.size(), n_x, g.x_edges_m.size());
  if (g.load_x_m.size() != load_classes(g.order))
    return fmt::format("load_x_m has {} values, expected {} (order {} / 2 + 1 load classes)", g.load_x_m.size(),
                       load_classes(g.order), g.order);
  if (g.receiver_z_m.size() != g.receiver_distance_m.size())
    return fmt::format("receiver_z_m has {} values, receiver_distance_m {} (one per receiver each)",
                       g.receiver_z_m.size(), g.receiver_distance_m.size());
  return {};
}

// ---- writing ----

void write_string_attribute(hid_t obj, const char* name, const std::string& value) {
  const std::string what = fmt::format("writing attribute {}", name);
  Datatype type = utf8_string_type(H5T_VARIABLE, what);
  Dataspace space(H5Screate(H5S_SCALAR), what);
  Attribute attr(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), what);
  const char* p = value.c_str();
  check(H5Awrite(attr.get(), type.get(), &p), what);
}

void write_double_attribute(hid_t obj, const char* name, double value) {
  const std::string what = fmt::format("writing attribute {}", name);
  Dataspace space(H5Screate(H5S_SCALAR), what);
  Attribute attr(H5Acreate2(obj, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), what);
  check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value), what);
}

void write_int_attribute(hid_t obj, const char* name, std::int64_t value) {
  const std::string what = fmt::format("writing attribute {}", name);
  Dataspace space(H5Screate(H5S_SCALAR), what);
  Attribute attr(H5Acreate2(obj, name, H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), what);
  check(H5Awrite(attr.get(), H5T_NATIVE_INT64, &value), what);
}

void write_vector(hid_t file, const char* name, const std::vector<double>& v) {
  const std::string what = fmt::format("writing dataset /{}", name);
  const hsize_t dims[1] = {v.size()};
  Dataspace space(H5Screate_simple(1, dims, nullptr), what);
  Dataset d(H5Dcreate2(file, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), what);
  if (!v.empty()) check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), what);
}

/// Chunk [1][1][cx][3][ct]: one class and receiver, all of x and lag unless that exceeds kMaxChunkBytes (then
/// fewer x, and fewer lags only if a single x is still too large).
std::array<hsize_t, 5> chunk_dims(std::size_t n_x, std::size_t n_t) {
  const std::uint64_t per_x = std::uint64_t{kXyz} * n_t * sizeof(float);
  if (per_x <= kMaxChunkBytes) {
    const std::uint64_t cx = std::min<std::uint64_t>(n_x, kMaxChunkBytes / per_x);
    return {1, 1, cx, kXyz, n_t};
  }
  return {1, 1, 1, kXyz, kMaxChunkBytes / (kXyz * sizeof(float))};
}

void write_series(hid_t file, const Series5d& s, const TrackGreen& g) {
  const std::string what = fmt::format("writing dataset /{}", s.name);
  const hsize_t n_c = g.n_classes(), n_r = g.n_receivers(), n_x = g.n_x(), n_t = g.n_t;
  const hsize_t file_dims[5] = {n_c, n_r, n_x, kXyz, n_t};
  Dataspace file_space(H5Screate_simple(5, file_dims, nullptr), what);
  PropList dcpl(H5Pcreate(H5P_DATASET_CREATE), what);
  const std::array<hsize_t, 5> chunk = chunk_dims(g.n_x(), g.n_t);
  check(H5Pset_chunk(dcpl.get(), 5, chunk.data()), what);
  check(H5Pset_fletcher32(dcpl.get()), what);
  Dataset d(H5Dcreate2(file, s.name, H5T_IEEE_F32LE, file_space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
            what);
  // TrackGreen::data is [class][receiver][x][9 components][lag]: select this dataset's three components in memory.
  const hsize_t mem_dims[5] = {n_c, n_r, n_x, kGreenComponents, n_t};
  Dataspace mem_space(H5Screate_simple(5, mem_dims, nullptr), what);
  const hsize_t start[5] = {0, 0, 0, s.first_component, 0}, count[5] = {n_c, n_r, n_x, kXyz, n_t};
  check(H5Sselect_hyperslab(mem_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), what);
  check(H5Dwrite(d.get(), H5T_NATIVE_FLOAT, mem_space.get(), file_space.get(), H5P_DEFAULT, g.data.data()), what);
}

void check_writable(const std::filesystem::path& file, const TrackGreen& g) {
  const auto bad = [&](const std::string& message) { throw InputError(file.string(), message); };
  if (const std::string problem = grid_problem(g); !problem.empty()) bad(problem);
  if (g.n_receivers() == 0 || g.n_t == 0)
    bad(fmt::format("nothing to write: {} receivers, {} samples (both must be positive)", g.n_receivers(), g.n_t));
  const std::size_t expected = g.n_classes() * g.n_receivers() * g.n_x() * kGreenComponents * g.n_t;
  if (g.data.size() != expected)
    bad(fmt::format("data has {} values, expected {} ({} load classes x {} receivers x {} x x {} components x {} samples)",
                    g.data.size(), expected, g.n_classes(), g.n_receivers(), g.n_x(), kGreenComponents, g.n_t));
  if (g.lag0 > static_cast<std::size_t>(std::numeric_limits<std::int64_t>::max())) bad("lag0 out of range");
}

void write_file(const std::filesystem::path& tmp, const TrackGreen& g) {
  File f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
         fmt::format("cannot create {}", tmp.string()));
  const hid_t root = f.get();
  write_string_attribute(root, "format", kFormat);
  write_string_attribute(root, "roadvib_version", g.version);
  write_string_attribute(root, "key_hash", g.key_hash);
  write_string_attribute(root, "key_text", g.key_text);
  write_double_attribute(root, "track_y_m", g.track_y_m);
  if (g.paired()) write_double_attribute(root, "twin_track_y_m", g.twin_track_y_m);
  write_double_attribute(root, "patch_length_m", g.patch_length_m);
  write_double_attribute(root, "patch_width_m", g.patch_width_m);
  write_int_attribute(root, "order", g.order);
  write_double_attribute(root, "dt_s", g.dt_s);
  write_double_attribute(root, "step_dt_s", g.step_dt_s);
  write_int_attribute(root, "lag0", static_cast<std::int64_t>(g.lag0));
  write_double_attribute(root, "x_max_m", g.x_max_m);
  write_double_attribute(root, "duration_s", g.duration_s);
  write_double_attribute(root, "fmax_hz", g.fmax_hz);
  write_double_attribute(root, "pulse_f_pass_hz", g.pulse.f_pass_hz);
  write_double_attribute(root, "pulse_f_stop_hz", g.pulse.f_stop_hz);
  write_double_attribute(root, "pulse_ripple", g.pulse.ripple);
  write_double_attribute(root, "pulse_half_length_s", g.pulse.half_length_s);
  write_string_attribute(root, "units", kUnits);
  write_string_attribute(root, "description", kDescription);

  write_vector(root, "x_edges_m", g.x_edges_m);
  write_vector(root, "load_x_m", g.load_x_m);
  write_vector(root, "x_m", g.x_m);
  write_vector(root, "receiver_distance_m", g.receiver_distance_m);
  write_vector(root, "receiver_z_m", g.receiver_z_m);
  std::vector<double> lag(g.n_t);
  for (std::size_t k = 0; k < g.n_t; ++k) lag[k] = (static_cast<double>(k) - static_cast<double>(g.lag0)) * g.dt_s;
  write_vector(root, "lag_s", lag);
  for (const Series5d& s : kSeries) write_series(root, s, g);
  f.close("closing the file");
}

// ---- reading ----

File open_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(file.string(), "no such file");
  if (H5Fis_hdf5(file.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    throw InputError(file.string(), "not an HDF5 file");
  }
  return File(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot be opened");
}

Attribute open_attribute(hid_t obj, const char* name) {
  const htri_t exists = H5Aexists(obj, name);
  if (exists < 0) fail_hdf5(fmt::format("reading attribute {}", name));
  if (exists == 0) throw Failure(fmt::format("attribute {} is missing", name));
  return Attribute(H5Aopen(obj, name, H5P_DEFAULT), fmt::format("reading attribute {}", name));
}

/// The attribute's dataspace must hold exactly one value.
void require_scalar(hid_t attr, const char* name) {
  Dataspace space(H5Aget_space(attr), fmt::format("reading attribute {}", name));
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw Failure(fmt::format("attribute {} is not a single value", name));
}

/// A string attribute, variable- or fixed-length (files written by other tools too).
std::string read_string_attribute(hid_t obj, const char* name) {
  const std::string what = fmt::format("reading attribute {}", name);
  Attribute attr = open_attribute(obj, name);
  require_scalar(attr.get(), name);
  Datatype ftype(H5Aget_type(attr.get()), what);
  if (H5Tget_class(ftype.get()) != H5T_STRING) throw Failure(fmt::format("attribute {} is not a string", name));
  const htri_t variable = H5Tis_variable_str(ftype.get());
  if (variable < 0) fail_hdf5(what);
  if (variable > 0) {
    Datatype mtype = utf8_string_type(H5T_VARIABLE, what);
    check(H5Tset_cset(mtype.get(), H5Tget_cset(ftype.get())), what);
    char* p = nullptr;
    check(H5Aread(attr.get(), mtype.get(), &p), what);
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  const std::size_t size = H5Tget_size(ftype.get());
  if (size == 0) fail_hdf5(what);
  std::string s(size, '\0');
  check(H5Aread(attr.get(), ftype.get(), s.data()), what);
  if (const std::size_t nul = s.find('\0'); nul != std::string::npos) s.resize(nul);
  if (H5Tget_strpad(ftype.get()) == H5T_STR_SPACEPAD) s.erase(s.find_last_not_of(' ') + 1);
  return s;
}

double read_double_attribute(hid_t obj, const char* name) {
  const std::string what = fmt::format("reading attribute {}", name);
  Attribute attr = open_attribute(obj, name);
  require_scalar(attr.get(), name);
  Datatype ftype(H5Aget_type(attr.get()), what);
  const H5T_class_t cls = H5Tget_class(ftype.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) throw Failure(fmt::format("attribute {} is not a number", name));
  double v = 0;
  check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v), what);
  return v;
}

std::int64_t read_int_attribute(hid_t obj, const char* name) {
  const std::string what = fmt::format("reading attribute {}", name);
  Attribute attr = open_attribute(obj, name);
  require_scalar(attr.get(), name);
  Datatype ftype(H5Aget_type(attr.get()), what);
  if (H5Tget_class(ftype.get()) != H5T_INTEGER) throw Failure(fmt::format("attribute {} is not an integer", name));
  std::int64_t v = 0;
  check(H5Aread(attr.get(), H5T_NATIVE_INT64, &v), what);
  return v;
}

/// Opens a dataset that must exist, hold floating-point values and have `rank` dimensions; returns its dims.
Dataset open_dataset(hid_t file, const char* name, int rank, std::vector<hsize_t>& dims) {
  const std::string what = fmt::format("reading dataset /{}", name);
  const htri_t exists = H5Lexists(file, name, H5P_DEFAULT);
  if (exists < 0) fail_hdf5(what);
  if (exists == 0) throw Failure(fmt::format("dataset /{} is missing", name));
  Dataset d(H5Dopen2(file, name, H5P_DEFAULT), what);
  Datatype type(H5Dget_type(d.get()), what);
  if (H5Tget_class(type.get()) != H5T_FLOAT)
    throw Failure(fmt::format("dataset /{} does not hold floating-point values", name));
  Dataspace space(H5Dget_space(d.get()), what);
  const int r = H5Sget_simple_extent_ndims(space.get());
  if (r < 0) fail_hdf5(what);
  if (r != rank) throw Failure(fmt::format("dataset /{} has {} dimensions, expected {}", name, r, rank));
  dims.assign(static_cast<std::size_t>(rank), 0);
  if (H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0) fail_hdf5(what);
  return d;
}

std::vector<double> read_vector(hid_t file, const char* name) {
  std::vector<hsize_t> dims;
  Dataset d = open_dataset(file, name, 1, dims);
  std::vector<double> v(dims[0]);
  if (!v.empty())
    check(H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()),
          fmt::format("reading dataset /{}", name));
  return v;
}

/// Opens one 5D dataset and checks its dims against [n_classes][n_receivers][n_x][3][n_t] (n_t == 0: take its own).
Dataset open_series(hid_t file, const Series5d& s, TrackGreen& g) {
  std::vector<hsize_t> dims;
  Dataset d = open_dataset(file, s.name, 5, dims);
  if (g.n_t == 0) g.n_t = dims[4];
  const std::array<std::pair<hsize_t, const char*>, 5> expected{{{g.n_classes(), "load classes (the length of load_x_m)"},
                                                                 {g.n_receivers(), "receivers"},
                                                                 {g.n_x(), "x (the length of x_m)"},
                                                                 {kXyz, "components"},
                                                                 {g.n_t, "samples"}}};
  for (std::size_t i = 0; i < 5; ++i)
    if (dims[i] != expected[i].first)
      throw Failure(fmt::format("dataset /{} has {} {} (dimension {}), expected {}", s.name, dims[i],
                                expected[i].second, i, expected[i].first));
  return d;
}

void read_header(hid_t f, TrackGreen& g) {
  const std::string format = read_string_attribute(f, "format");
  if (format != kFormat)
    throw Failure(fmt::format("not a roadvib Green's-function file (format '{}', expected '{}')", format, kFormat));
  g.version = read_string_attribute(f, "roadvib_version");
  g.key_hash = read_string_attribute(f, "key_hash");
  g.key_text = read_string_attribute(f, "key_text");
  g.track_y_m = read_double_attribute(f, "track_y_m");
  const htri_t twin = H5Aexists(f, "twin_track_y_m");  // paired entries only
  if (twin < 0) fail_hdf5("reading attribute twin_track_y_m");
  g.twin_track_y_m = twin > 0 ? read_double_attribute(f, "twin_track_y_m") : std::numeric_limits<double>::quiet_NaN();
  if (twin > 0 && !std::isfinite(g.twin_track_y_m))
    throw Failure(fmt::format("twin_track_y_m is {}, expected a finite y", g.twin_track_y_m));
  g.patch_length_m = read_double_attribute(f, "patch_length_m");
  g.patch_width_m = read_double_attribute(f, "patch_width_m");
  const std::int64_t order = read_int_attribute(f, "order");
  if (order < 1 || order > std::numeric_limits<int>::max())
    throw Failure(fmt::format("order is {}, expected a positive element order", order));
  g.order = static_cast<int>(order);
  g.dt_s = read_double_attribute(f, "dt_s");
  g.step_dt_s = read_double_attribute(f, "step_dt_s");
  const std::int64_t lag0 = read_int_attribute(f, "lag0");
  if (lag0 < 0) throw Failure(fmt::format("lag0 is {}, expected a sample index >= 0", lag0));
  g.lag0 = static_cast<std::size_t>(lag0);
  g.x_max_m = read_double_attribute(f, "x_max_m");
  g.duration_s = read_double_attribute(f, "duration_s");
  g.fmax_hz = read_double_attribute(f, "fmax_hz");
  g.pulse.f_pass_hz = read_double_attribute(f, "pulse_f_pass_hz");
  g.pulse.f_stop_hz = read_double_attribute(f, "pulse_f_stop_hz");
  g.pulse.ripple = read_double_attribute(f, "pulse_ripple");
  g.pulse.half_length_s = read_double_attribute(f, "pulse_half_length_s");

  g.x_edges_m = read_vector(f, "x_edges_m");
  g.load_x_m = read_vector(f, "load_x_m");
  g.x_m = read_vector(f, "x_m");
  g.receiver_distance_m = read_vector(f, "receiver_distance_m");
  g.receiver_z_m = read_vector(f, "receiver_z_m");
  if (const std::string problem = grid_problem(g); !problem.empty()) throw Failure(problem);

  // n_t from the velocity dataset, then every series must agree with it.
  g.n_t = 0;
  open_series(f, kSeries[1], g);
  for (const Series5d& s : kSeries) open_series(f, s, g);
  std::vector<hsize_t> lag_dims;
  open_dataset(f, "lag_s", 1, lag_dims);
  if (lag_dims[0] != g.n_t)
    throw Failure(fmt::format("lag_s has {} values, expected {} (samples)", lag_dims[0], g.n_t));
}

template <class Body>
TrackGreen read(const std::filesystem::path& file, Body&& body) {
  quiet_hdf5();
  TrackGreen g;
  try {
    File f = open_file(file);
    read_header(f.get(), g);
    body(f.get(), g);
  } catch (const Failure& e) {
    throw InputError(file.string(), e.what());
  }
  return g;
}

}  // namespace

void write_track_green(const std::filesystem::path& file, const TrackGreen& g) {
  quiet_hdf5();
  check_writable(file, g);
  const std::filesystem::path folder = file.parent_path();
  if (!folder.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) throw InputError(file.string(), fmt::format("cannot create folder {}: {}", folder.string(), ec.message()));
  }
  std::filesystem::path tmp = file;
  tmp += fmt::format(".partial-{}", ::getpid());
  try {
    write_file(tmp, g);
  } catch (const Failure& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw InputError(file.string(), fmt::format("cannot be written: {}", e.what()));
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw InputError(file.string(), fmt::format("cannot rename {} to it: {}", tmp.string(), ec.message()));
  }
}

TrackGreen read_track_green_header(const std::filesystem::path& file) {
  return read(file, [](hid_t, TrackGreen&) {});
}

TrackGreen read_track_green(const std::filesystem::path& file) {
  return read(file, [](hid_t f, TrackGreen& g) {
    const hsize_t n_c = g.n_classes(), n_r = g.n_receivers(), n_x = g.n_x(), n_t = g.n_t;
    g.data.assign(n_c * n_r * n_x * kGreenComponents * n_t, 0.0f);
    if (g.data.empty()) return;
    for (const Series5d& s : kSeries) {
      const std::string what = fmt::format("reading dataset /{}", s.name);
      Dataset d = open_series(f, s, g);
      const hsize_t mem_dims[5] = {n_c, n_r, n_x, kGreenComponents, n_t};
      Dataspace mem_space(H5Screate_simple(5, mem_dims, nullptr), what);
      const hsize_t start[5] = {0, 0, 0, s.first_component, 0}, count[5] = {n_c, n_r, n_x, kXyz, n_t};
      check(H5Sselect_hyperslab(mem_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), what);
      if (H5Dread(d.get(), H5T_NATIVE_FLOAT, mem_space.get(), H5S_ALL, H5P_DEFAULT, g.data.data()) < 0) {
        H5Eclear2(H5E_DEFAULT);
        throw Failure("its data fail their checksum (a damaged file): delete it, it is recomputed");
      }
    }
  });
}

}  // namespace roadvib::green
