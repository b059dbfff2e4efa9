// The Green's functions' HDF5 container (green_store.hpp): a bitwise round trip of every value, the layout
// other HDF5 tools see (chunks, checksum filter, lag grid), the atomic write, and the files it refuses with
// an InputError naming the file: missing, not HDF5, another format, inconsistent dimensions, damaged data.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "roadvib/common/error.hpp"
#include "roadvib/green/green_store.hpp"

namespace fs = std::filesystem;
using namespace roadvib::green;

namespace {

/// A TrackGreen with every attribute set and a distinct value in every element of data (a few of them
/// special: -0, infinities, a subnormal, a NaN, so that only a bitwise copy compares equal).
TrackGreen make_green(std::size_t n_receivers, std::size_t n_edges, int order, std::size_t n_t) {
  TrackGreen g;
  g.key_text = "soil: E = 1.2e8 Pa, \xcf\x81 = 1900 kg/m\xc2\xb3\nroad: asphalt 0.1 m\nfmax = 80 Hz\n";
  g.key_hash = "0123456789abcdef";
  g.version = "0.1.0-test";
  g.track_y_m = -0.95;
  g.patch_length_m = 0.21;
  g.patch_width_m = 0.32;
  g.order = order;
  for (std::size_t e = 0; e < n_edges; ++e) g.x_edges_m.push_back(0.75 * static_cast<double>(e) + 1e-9 * double(e * e));
  for (std::size_t i = 0; i + 1 < 2 * n_edges; ++i) g.x_m.push_back(0.75 * (static_cast<double>(i) - double(n_edges - 1)) + 1e-12 * i);
  for (std::size_t a = 0; a < load_classes(order); ++a) g.load_x_m.push_back(0.1 + 0.2 * double(a) + 1e-13 * a);
  for (std::size_t r = 0; r < n_receivers; ++r) {
    g.receiver_distance_m.push_back(2.5 + 3.25 * static_cast<double>(r));
    g.receiver_z_m.push_back(r == 0 ? 0.1 : -1e-3 * static_cast<double>(r));
  }
  g.dt_s = 1.0 / 1024;
  g.step_dt_s = 1.0 / 4096;
  g.lag0 = n_t / 3;
  g.n_t = n_t;
  g.pulse = {60.5, 95.25, 1e-3, 0.0625};
  g.x_max_m = g.x_edges_m.back();
  g.duration_s = 1.75;
  g.fmax_hz = 100;
  g.data.resize(g.n_classes() * n_receivers * g.x_m.size() * kGreenComponents * n_t);
  for (std::size_t i = 0; i < g.data.size(); ++i) g.data[i] = static_cast<float>(i) * 0.5f - 1000.25f;
  if (g.data.size() >= 5) {
    g.data[0] = -0.0f;
    g.data[1] = std::numeric_limits<float>::infinity();
    g.data[2] = -std::numeric_limits<float>::infinity();
    g.data[3] = std::numeric_limits<float>::denorm_min();
    g.data[4] = std::numeric_limits<float>::quiet_NaN();
  }
  return g;
}

void expect_same_header(const TrackGreen& a, const TrackGreen& b) {
  EXPECT_EQ(a.key_text, b.key_text);
  EXPECT_EQ(a.key_hash, b.key_hash);
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.track_y_m, b.track_y_m);
  EXPECT_EQ(a.patch_length_m, b.patch_length_m);
  EXPECT_EQ(a.patch_width_m, b.patch_width_m);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.x_edges_m, b.x_edges_m);
  EXPECT_EQ(a.load_x_m, b.load_x_m);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.receiver_distance_m, b.receiver_distance_m);
  EXPECT_EQ(a.receiver_z_m, b.receiver_z_m);
  EXPECT_EQ(a.dt_s, b.dt_s);
  EXPECT_EQ(a.step_dt_s, b.step_dt_s);
  EXPECT_EQ(a.lag0, b.lag0);
  EXPECT_EQ(a.n_t, b.n_t);
  EXPECT_EQ(a.pulse.f_pass_hz, b.pulse.f_pass_hz);
  EXPECT_EQ(a.pulse.f_stop_hz, b.pulse.f_stop_hz);
  EXPECT_EQ(a.pulse.ripple, b.pulse.ripple);
  EXPECT_EQ(a.pulse.half_length_s, b.pulse.half_length_s);
  EXPECT_EQ(a.x_max_m, b.x_max_m);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.fmax_hz, b.fmax_hz);
}

bool bitwise_equal(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

/// Runs f, expecting an InputError whose what() contains every one of `parts`.
void expect_input_error(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const roadvib::InputError& e) {
    const std::string what = e.what();
    for (const std::string& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
  }
}

std::vector<std::string> folder_entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// Replaces the 1D float64 dataset `name` of an existing file by one of `values`.
void replace_vector(const fs::path& file, const char* name, const std::vector<double>& values) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  ASSERT_GE(H5Ldelete(f, name, H5P_DEFAULT), 0);
  const hsize_t dims[1] = {values.size()};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t d = H5Dcreate2(f, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(d, 0);
  ASSERT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
  H5Dclose(d);
  H5Sclose(space);
  H5Fclose(f);
}

class GreenStore : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("roadvib-green-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_F(GreenStore, RoundTripIsBitwiseAndLeavesNoTemporaryFile) {
  const TrackGreen g = make_green(2, 3, 2, 7);
  ASSERT_EQ(g.n_x(), 5u);
  const fs::path file = dir_ / "cache" / "track-a.h5";  // the folder "cache" does not exist yet
  write_track_green(file, g);
  EXPECT_TRUE(fs::is_regular_file(file));
  EXPECT_EQ(folder_entries(file.parent_path()), std::vector<std::string>{"track-a.h5"});

  const TrackGreen back = read_track_green(file);
  expect_same_header(back, g);
  EXPECT_TRUE(bitwise_equal(back.data, g.data));
  EXPECT_EQ(back.series(1, 1, 3, 7)[4], g.series(1, 1, 3, 7)[4]);

  // Writing again replaces the file.
  TrackGreen h = g;
  for (float& v : h.data) v = -v;
  h.key_hash = "fedcba9876543210";
  write_track_green(file, h);
  EXPECT_EQ(folder_entries(file.parent_path()), std::vector<std::string>{"track-a.h5"});
  const TrackGreen back2 = read_track_green(file);
  expect_same_header(back2, h);
  EXPECT_TRUE(bitwise_equal(back2.data, h.data));
}

TEST_F(GreenStore, HeaderReadsNoData) {
  const TrackGreen g = make_green(3, 4, 3, 11);
  const fs::path file = dir_ / "g.h5";
  write_track_green(file, g);
  const TrackGreen h = read_track_green_header(file);
  expect_same_header(h, g);
  EXPECT_EQ(h.n_t, 11u);
  EXPECT_TRUE(h.data.empty());
}

TEST_F(GreenStore, LayoutSeenByOtherHdf5Readers) {
  const TrackGreen g = make_green(2, 3, 2, 7);
  const fs::path file = dir_ / "g.h5";
  write_track_green(file, g);

  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  // lag_s[k] = (k - lag0) dt_s
  {
    const hid_t d = H5Dopen2(f, "lag_s", H5P_DEFAULT);
    ASSERT_GE(d, 0);
    std::vector<double> lag(g.n_t);
    ASSERT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, lag.data()), 0);
    for (std::size_t k = 0; k < g.n_t; ++k)
      EXPECT_DOUBLE_EQ(lag[k], (static_cast<double>(k) - static_cast<double>(g.lag0)) * g.dt_s);
    H5Dclose(d);
  }
  const std::array<std::pair<const char*, std::size_t>, 3> series{
      {{"displacement_m_per_N", 0}, {"velocity_m_s_per_N", 3}, {"acceleration_m_s2_per_N", 6}}};
  for (const auto& [name, c0] : series) {
    SCOPED_TRACE(name);
    const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    ASSERT_GE(d, 0);
    const hid_t type = H5Dget_type(d);
    EXPECT_TRUE(H5Tequal(type, H5T_IEEE_F32LE) > 0);
    H5Tclose(type);
    const hid_t space = H5Dget_space(d);
    std::array<hsize_t, 5> dims{};
    ASSERT_EQ(H5Sget_simple_extent_ndims(space), 5);
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    H5Sclose(space);
    EXPECT_EQ(dims, (std::array<hsize_t, 5>{2, 2, 5, 3, 7}));  // order 2: load classes 0 and 1
    const hid_t dcpl = H5Dget_create_plist(d);
    std::array<hsize_t, 5> chunk{};
    ASSERT_EQ(H5Pget_chunk(dcpl, 5, chunk.data()), 5);
    EXPECT_EQ(chunk, (std::array<hsize_t, 5>{1, 1, 5, 3, 7}));
    bool fletcher = false;
    for (int i = 0; i < H5Pget_nfilters(dcpl); ++i) {
      unsigned flags = 0;
      std::size_t n = 0;
      fletcher |= H5Pget_filter2(dcpl, static_cast<unsigned>(i), &flags, &n, nullptr, 0, nullptr, nullptr) ==
                  H5Z_FILTER_FLETCHER32;
    }
    EXPECT_TRUE(fletcher);
    H5Pclose(dcpl);
    // Component c0 + 1 (y) of load class 1 at receiver 1, x index 2 is the file's [1][1][2][1][:].
    std::vector<float> all(2 * 2 * 5 * 3 * 7);
    ASSERT_GE(H5Dread(d, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data()), 0);
    for (std::size_t k = 0; k < 7; ++k)
      EXPECT_EQ(all[(((1 * 2 + 1) * 5 + 2) * 3 + 1) * 7 + k], g.series(1, 1, 2, c0 + 1)[k]);
    H5Dclose(d);
  }
  for (const char* a : {"format", "units", "description", "key_text", "dt_s", "lag0", "order"})
    EXPECT_GT(H5Aexists(f, a), 0) << a;
  H5Fclose(f);
}

TEST_F(GreenStore, InconsistentInputIsNotWritten) {
  TrackGreen g = make_green(2, 3, 2, 7);
  g.data.pop_back();
  const fs::path file = dir_ / "g.h5";
  expect_input_error([&] { write_track_green(file, g); }, {file.string(), "data has"});
  g = make_green(2, 3, 2, 7);
  g.x_m.pop_back();
  expect_input_error([&] { write_track_green(file, g); }, {file.string(), "x_m has 4 values, expected 5"});
  g = make_green(2, 3, 2, 7);
  g.load_x_m.push_back(0.5);
  expect_input_error([&] { write_track_green(file, g); }, {file.string(), "load_x_m has 3 values, expected 2"});
  EXPECT_TRUE(folder_entries(dir_).empty());
}

TEST_F(GreenStore, RefusesMissingFile) {
  const fs::path file = dir_ / "nothing.h5";
  expect_input_error([&] { read_track_green(file); }, {file.string(), "no such file"});
  expect_input_error([&] { read_track_green_header(file); }, {file.string(), "no such file"});
}

TEST_F(GreenStore, RefusesTextFile) {
  const fs::path file = dir_ / "text.h5";
  std::ofstream(file) << "x_m,velocity\n0,1\n";
  expect_input_error([&] { read_track_green(file); }, {file.string(), "not an HDF5 file"});
}

TEST_F(GreenStore, RefusesAnotherFormat) {
  const fs::path file = dir_ / "other.h5";
  {
    const hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const char value[] = "someone-else-3";
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, sizeof value);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(f, "format", type, space, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(H5Awrite(a, type, value), 0);
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
    H5Fclose(f);
  }
  expect_input_error([&] { read_track_green_header(file); },
                     {file.string(), "not a roadvib Green's-function file", "someone-else-3"});

  // An HDF5 file with no format attribute at all.
  const fs::path bare = dir_ / "bare.h5";
  H5Fclose(H5Fcreate(bare.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  expect_input_error([&] { read_track_green(bare); }, {bare.string(), "format"});
}

TEST_F(GreenStore, RefusesInconsistentDimensions) {
  const TrackGreen g = make_green(2, 3, 2, 7);
  const fs::path file = dir_ / "g.h5";
  write_track_green(file, g);
  replace_vector(file, "receiver_z_m", {0, 0, 0});
  expect_input_error([&] { read_track_green_header(file); }, {file.string(), "receiver_z_m has 3 values"});

  write_track_green(file, g);
  replace_vector(file, "x_m", {0, 1, 2});
  expect_input_error([&] { read_track_green(file); }, {file.string(), "x_m has 3 values, expected 5"});

  // A series with one receiver too many: the dimension is named.
  write_track_green(file, g);
  replace_vector(file, "receiver_distance_m", {1, 2, 3});
  replace_vector(file, "receiver_z_m", {0, 0, 0});
  expect_input_error([&] { read_track_green(file); },
                     {file.string(), "/velocity_m_s_per_N has 2 receivers (dimension 1), expected 3"});
}

TEST_F(GreenStore, DamagedDataFailTheirChecksum) {
  const TrackGreen g = make_green(3, 5, 2, 2000);
  ASSERT_EQ(g.n_x(), 9u);
  const fs::path file = dir_ / "g.h5";
  write_track_green(file, g);

  // Find the bytes of 4 samples in the middle of one velocity series (distinct values: one place) and flip them.
  const float* p = g.series(1, 1, 4, 4) + 1000;
  const std::string needle(reinterpret_cast<const char*>(p), 4 * sizeof(float));
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::size_t at = bytes.find(needle);
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(bytes.find(needle, at + 1), std::string::npos);
  EXPECT_GT(at, bytes.size() / 4);
  {
    std::fstream io(file, std::ios::binary | std::ios::in | std::ios::out);
    std::string flipped = needle;
    for (char& c : flipped) c = static_cast<char>(~c);
    io.seekp(static_cast<std::streamoff>(at));
    io.write(flipped.data(), static_cast<std::streamsize>(flipped.size()));
    ASSERT_TRUE(io.good());
  }

  // The metadata are intact (the header still reads); the series are refused.
  EXPECT_EQ(read_track_green_header(file).n_t, 2000u);
  expect_input_error([&] { read_track_green(file); }, {file.string(), "fail their checksum"});
}

}  // namespace
