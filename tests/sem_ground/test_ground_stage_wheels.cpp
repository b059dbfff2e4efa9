// The ground stage (run_ground_stage) with per-wheel contact forces, on small coarse boxes (f_max 8 Hz):
//   - mirror symmetry: without a road the box is symmetric about the vehicle's centre line y = 0, so two
//     wheels at y = +-1 m with equal forces give equal vertical velocities at y = +8 and -8 m (receivers
//     d-8m and d8m); one loaded wheel gives the larger response on its side, the mirrored wheel the mirrored
//     response, and the two together their sum (linearity);
//   - a per-axle file and the equivalent per-wheel file (wheels at -+track/2, half the force each) give the
//     same receivers.csv;
//   - receivers on both sides (distances, names, duplicates), the wheels in case.toml and run.json, and
//     bad input: an explicit track width with a per-wheel file, a wheel off the road strip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>
#include <vector>

#include "../support/files.hpp"
#include "../support/input_errors.hpp"
#include "ground_stage.hpp"
#include "roadvib/common/csv.hpp"

namespace fs = std::filesystem;
using namespace roadvib;
using roadvib::test::input_error;

namespace {

fs::path work_dir() {
  static const fs::path d = fs::temp_directory_path() / ("roadvib_ground_wheels_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// One axle's wheels at x(t) = -0.5 + 2 t m (0..0.4 s, 1 ms samples), F_static 20 kN each, F_dynamic a
// 0.2 s Hann pulse of amplitude[j] (its content below 10 Hz).
double pulse(double t) { return t < 0.2 ? std::pow(std::sin(M_PI * t / 0.2), 2) : 0.0; }

/// A per-wheel contact_forces.csv (the per-axle sums beside it, as the vehicle step writes both).
fs::path write_wheel_file(const std::string& name, const std::vector<double>& y, const std::vector<double>& amplitude) {
  const fs::path p = work_dir() / name;
  std::ofstream f(p);
  f << "t_s,x_axle1_m,F_static_axle1_N,F_dynamic_axle1_N,F_axle1_N";
  for (std::size_t j = 1; j <= y.size(); ++j)
    f << fmt::format(",x_wheel{0}_m,y_wheel{0}_m,F_static_wheel{0}_N,F_dynamic_wheel{0}_N,F_wheel{0}_N,contact_wheel{0}", j);
  f << "\n";
  for (int i = 0; i <= 400; ++i) {
    const double t = 1e-3 * i, x = -0.5 + 2 * t;
    double fd = 0;
    for (double a : amplitude) fd += a * pulse(t);
    f << fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", t, x, 20e3 * double(y.size()), fd, 20e3 * double(y.size()) + fd);
    for (std::size_t j = 0; j < y.size(); ++j)
      f << fmt::format(",{:.17g},{:.17g},20000,{:.17g},{:.17g},1", x, y[j], amplitude[j] * pulse(t),
                       20e3 + amplitude[j] * pulse(t));
    f << "\n";
  }
  return p;
}

/// The same axle as a per-axle file (no wheel columns): F = the sum of the two wheels.
fs::path write_axle_file(const std::string& name, double amplitude_sum) {
  const fs::path p = work_dir() / name;
  std::ofstream f(p);
  f << "t_s,x_axle1_m,F_static_axle1_N,F_dynamic_axle1_N,F_axle1_N\n";
  for (int i = 0; i <= 400; ++i) {
    const double t = 1e-3 * i, x = -0.5 + 2 * t;
    f << fmt::format("{:.17g},{:.17g},40000,{:.17g},{:.17g}\n", t, x, amplitude_sum * pulse(t),
                     40e3 + amplitude_sum * pulse(t));
  }
  return p;
}

/// A small, fast case: no road, receivers at y = +-8 m, 3 m elements, the dynamic part, 0.3 s.
stages::GroundCase small_case(const fs::path& forces, const std::string& out) {
  stages::GroundCase c;
  c.forces = forces.string();
  c.out = (work_dir() / out).string();
  c.receivers = "-8,8";
  c.road.clear();
  c.fmax = 8, c.size = 3, c.depth = 12, c.margin = 4, c.y_margin = 4, c.duration = 0.3, c.ramp = 0, c.load = "dynamic";
  c.snapshot_every = 0;
  // The dashpots alone at order 4: a small box (the default perfectly matched layer at 8 Hz would be
  // wider than the model); the symmetries tested hold whatever the border.
  c.absorbing_layer = "none", c.order = 4;
  return c;
}

Table run(const stages::GroundCase& c) {
  stages::run_ground_stage(c);
  return read_csv(fs::path(c.out) / "receivers.csv");
}

const std::vector<double>& column(const Table& t, const std::string& name) { return t.data[t.column(name)]; }

double peak(const std::vector<double>& v) {
  double p = 0;
  for (double x : v) p = std::max(p, std::abs(x));
  return p;
}

/// max |a - b| over max |a|.
double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d / peak(a);
}

}  // namespace

TEST(GroundStageWheels, MirrorSymmetryAboutTheCentreLine) {
  const double A = 10e3;
  const Table both = run(small_case(write_wheel_file("both.csv", {1, -1}, {A, A}), "both"));
  const Table left = run(small_case(write_wheel_file("left.csv", {1, -1}, {A, 0}), "left"));
  const Table right = run(small_case(write_wheel_file("right.csv", {1, -1}, {0, A}), "right"));
  const auto& plus = column(both, "d-8m_vz_m_s");  // y = +8 m
  const auto& minus = column(both, "d8m_vz_m_s");  // y = -8 m
  ASSERT_GT(peak(plus), 0);
  EXPECT_LT(relative_difference(plus, minus), 1e-9);
  // One wheel loaded: the larger response on its side, the mirrored wheel gives the mirrored response.
  const auto &lp = column(left, "d-8m_vz_m_s"), &lm = column(left, "d8m_vz_m_s");
  const auto &rp = column(right, "d-8m_vz_m_s"), &rm = column(right, "d8m_vz_m_s");
  EXPECT_GT(peak(lp), 1.05 * peak(lm)) << "7 m from the loaded wheel against 9 m";
  EXPECT_LT(relative_difference(lp, rm), 1e-9);
  EXPECT_LT(relative_difference(lm, rp), 1e-9);
  EXPECT_GT(relative_difference(lp, lm), 0.05) << "the one-sided load must differ between the sides";
  // Linearity: both wheels = the sum of each alone.
  std::vector<double> sum(lp.size());
  for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = lp[i] + rp[i];
  EXPECT_LT(relative_difference(plus, sum), 1e-9);
  // The receivers on the +y side are named d-{d}m; the one at y = -8 m keeps its name.
  EXPECT_EQ(both.columns[1], "d-8m_ux_m");
  EXPECT_EQ(both.columns[10], "d8m_ux_m");
}

TEST(GroundStageWheels, PerAxleFileEqualsTheEquivalentPerWheelFile) {
  // With the default road, the total load (boundary springs) and receivers on both sides.
  auto c_axle = small_case(write_axle_file("axle.csv", 2 * 7e3), "axle");
  auto c_wheel = small_case(write_wheel_file("wheel.csv", {1, -1}, {7e3, 7e3}), "wheel");
  for (auto* c : {&c_axle, &c_wheel}) {
    c->road = stages::GroundCase().road;
    c->size = 0;  // the resolution target's ~10 m elements: the road's substeps stay few
    c->load = "total", c->ramp = 0.1, c->receivers = "0,8,-8";
  }
  run(c_axle);
  run(c_wheel);
  const std::string a = roadvib::test::slurp(fs::path(c_axle.out) / "receivers.csv");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, roadvib::test::slurp(fs::path(c_wheel.out) / "receivers.csv"));
  // The wheels in the resolved case and run.json: the per-axle file's track, the per-wheel file's own y.
  const std::string ta = roadvib::test::slurp(fs::path(c_axle.out) / "case.toml");
  EXPECT_NE(ta.find("# loads: 1 axles as 2 wheels at y = -1, 1 m (track 2 m)"), std::string::npos) << ta;
  EXPECT_NE(ta.find("track_width_m = 2.0"), std::string::npos) << ta;
  const std::string tw = roadvib::test::slurp(fs::path(c_wheel.out) / "case.toml");
  EXPECT_NE(tw.find("# loads: 2 wheels (the file's per-wheel columns) at y = 1, -1 m"), std::string::npos) << tw;
  EXPECT_EQ(tw.find("track_width_m"), std::string::npos) << tw;
  const auto ja = nlohmann::json::parse(roadvib::test::slurp(fs::path(c_axle.out) / "run.json"));
  const auto jw = nlohmann::json::parse(roadvib::test::slurp(fs::path(c_wheel.out) / "run.json"));
  EXPECT_EQ(ja["wheel_columns"], false);
  EXPECT_EQ(ja["track_width_m"], 2.0);
  EXPECT_EQ(jw["wheel_columns"], true);
  EXPECT_TRUE(jw["track_width_m"].is_null());
  ASSERT_EQ(jw["wheels"].size(), 2u);
  EXPECT_EQ(jw["wheels"][0]["wheel"], 1);
  EXPECT_EQ(jw["wheels"][0]["y_min_m"], 1.0);
  EXPECT_EQ(jw["wheels"][1]["y_max_m"], -1.0);
  EXPECT_EQ(ja["wheels"][1]["axle"], 1);
  EXPECT_EQ(ja["wheels"][1]["y_min_m"], 1.0);
}

TEST(GroundStageWheels, BadInputNamesTheItemAndWritesNothing) {
  const fs::path wheels = write_wheel_file("bad_wheels.csv", {1, -1}, {1e3, 1e3});
  auto c = small_case(wheels, "bad");
  c.track = 2.0;  // the file gives each wheel's y
  auto e = input_error([&] { stages::run_ground_stage(c); });
  EXPECT_EQ(e.item(), "--track-width-m");
  EXPECT_NE(std::string(e.what()).find("per-wheel columns"), std::string::npos) << e.what();
  // Wheel 1 at y = 5.3 m: its patch leaves the road strip y = -1.75..5.25 m.
  c = small_case(write_wheel_file("off_road.csv", {5.3, 3.3}, {1e3, 1e3}), "bad");
  c.road = stages::GroundCase().road;
  e = input_error([&] { stages::run_ground_stage(c); });
  EXPECT_EQ(e.item(), "--forces y_wheel1_m");
  EXPECT_NE(std::string(e.what()).find("wheel 1 (y = 5.3 m"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("leaves the road strip y = -1.75..5.25 m"), std::string::npos) << e.what();
  c = small_case(wheels, "bad");
  c.receivers = "-8,0,8,-8";
  EXPECT_EQ(input_error([&] { stages::run_ground_stage(c); }).item(), "--receivers-m");
  EXPECT_FALSE(fs::exists(work_dir() / "bad"));
}

TEST(GroundStageWheels, ReceiversOnBothSides) {
  EXPECT_EQ(stages::parse_distances("-8,0,8", "--receivers-m"), (std::vector<double>{-8, 0, 8}));
  EXPECT_EQ(stages::parse_distances("-2:2", "--receivers-m"), (std::vector<double>{-2, -1, 0, 1, 2}));
  const auto z = stages::parse_distances("-0", "--receivers-m");
  ASSERT_EQ(z.size(), 1u);
  EXPECT_FALSE(std::signbit(z[0]));
  EXPECT_EQ(stages::receiver_name(8), "d8m");
  EXPECT_EQ(stages::receiver_name(2.5), "d2.5m");
  EXPECT_EQ(stages::receiver_name(0), "d0m");
  EXPECT_EQ(stages::receiver_name(-0.0), "d0m");
  EXPECT_EQ(stages::receiver_name(-8), "d-8m");
  for (const char* dup : {"8,8", "0,-0", "-1.5,2,-1.5"}) {
    const auto e = input_error([&] { stages::parse_distances(dup, "--receivers-m"); });
    EXPECT_EQ(e.item(), "--receivers-m") << dup;
    EXPECT_NE(std::string(e.what()).find("given twice"), std::string::npos) << e.what();
  }
}
