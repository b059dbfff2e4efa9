// The ground stage's plausibility warnings, found before it runs (prepare_ground) and kept in run.json: a
// force file of a plausible truck wheel gives none; forces a million times larger, a dynamic force of 20
// times the static load, a pulling (negative) tyre, wheels at 200 and 1000 km/h, a receiver at the box's
// absorbing boundary and one that the run's fastest wave cannot reach each give their warning; a whole
// (small) run with the million-times forces has it in run.json's warnings.
#include <gtest/gtest.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>
#include <vector>

#include "../support/files.hpp"
#include "ground_setup.hpp"
#include "ground_stage.hpp"

namespace fs = std::filesystem;
using namespace roadvib;

namespace {

fs::path work_dir() {
  static const fs::path d = fs::temp_directory_path() / ("roadvib_ground_plausibility_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

/// A per-axle file of one axle at `kmh` from x = -10 m, 1 ms samples over 2 s: F_static 40 kN, the dynamic part
/// dynamic(t), both times `scale`.
fs::path write_forces(const std::string& name, double kmh, double scale = 1,
                      const std::function<double(double)>& dynamic = [](double) { return 0.0; }) {
  const fs::path p = work_dir() / name;
  std::ofstream f(p);
  f << "t_s,x_axle1_m,F_static_axle1_N,F_dynamic_axle1_N,F_axle1_N\n";
  for (int i = 0; i <= 2000; ++i) {
    const double t = 1e-3 * i, fs_ = 40e3 * scale, fd = dynamic(t) * scale;
    f << fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", t, -10 + kmh / 3.6 * t, fs_, fd, fs_ + fd);
  }
  return p;
}

stages::GroundCase small_case(const fs::path& forces) {
  stages::GroundCase c;
  c.forces = forces.string(), c.out = (work_dir() / "out").string();
  c.fmax = 8, c.receivers = "0,8", c.t_start = 0.5, c.duration = 0.3, c.depth = 10, c.margin = 9, c.y_margin = 9;
  c.absorbing_layer = "none", c.order = 4;  // a small box: the dashpots alone (the border is tested below)
  return c;
}

std::string warnings_of(const stages::GroundCase& c) {
  std::string s;
  for (const auto& w : stages::prepare_ground(c).warnings) s += w + "\n";
  return s;
}

}  // namespace

TEST(GroundPlausibility, APlausibleTruckWheelGivesNone) {
  EXPECT_EQ(warnings_of(small_case(write_forces("plain.csv", 30))), "");
}

TEST(GroundPlausibility, ForcesFarBeyondATyres) {
  EXPECT_NE(warnings_of(small_case(write_forces("million.csv", 30, 1e6))).find("beyond any road vehicle's wheel"),
            std::string::npos);
  const auto twenty = write_forces("twenty.csv", 30, 1, [](double t) { return t > 0.6 && t < 0.65 ? 20 * 40e3 : 0.0; });
  EXPECT_NE(warnings_of(small_case(twenty)).find("20 times its static load"), std::string::npos);
  // A tyre pulling the road: the total force below zero.
  const auto pulling = write_forces("pulling.csv", 30, 1, [](double t) { return t > 0.6 && t < 0.65 ? -60e3 : 0.0; });
  EXPECT_NE(warnings_of(small_case(pulling)).find("a tyre cannot pull the road"), std::string::npos);
}

TEST(GroundPlausibility, WheelsFasterThanRoadTrafficAndThanTheSoilsWaves) {
  const std::string fast = warnings_of(small_case(write_forces("kmh200.csv", 200)));
  EXPECT_NE(fast.find("beyond road traffic"), std::string::npos) << fast;
  stages::GroundCase c = small_case(write_forces("kmh1000.csv", 1000));
  c.t_start = 0.02, c.duration = 0.03;
  const std::string supersonic = warnings_of(c);
  EXPECT_NE(supersonic.find("1000 km/h"), std::string::npos) << supersonic;
  EXPECT_NE(supersonic.find("faster than the soil's slowest shear wave"), std::string::npos) << supersonic;
}

TEST(GroundPlausibility, ReceiversAtTheBoundaryOrOutOfReach) {
  stages::GroundCase c = small_case(write_forces("plain2.csv", 30));
  c.y_margin = 0.5;  // the dashpots' faces alone
  const std::string edge = warnings_of(c);
  EXPECT_NE(edge.find("receiver d8m lies 0.5 m from the box's absorbing boundary"), std::string::npos) << edge;
  EXPECT_NE(edge.find("--y-margin-m"), std::string::npos) << edge;
  // Inside a perfectly matched layer (the default) the border is the box's faces beyond the layer, which is
  // matched to the soil at its inner face: no margin is needed there.
  c.absorbing_layer = "auto", c.absorbing_kind = "pml", c.y_margin = 0.0;
  const std::string matched = warnings_of(c);
  EXPECT_EQ(matched.find("absorbing boundary"), std::string::npos) << matched;
  // 2 km away: the fastest wave (500 m/s) needs 4 s, the run lasts 0.3 s.
  c = small_case(write_forces("plain3.csv", 30));
  c.receivers = "0,2000";
  const std::string far = warnings_of(c);
  EXPECT_NE(far.find("receiver d2000m lies"), std::string::npos) << far;
  EXPECT_NE(far.find("records nothing of the loads"), std::string::npos) << far;
}

TEST(GroundPlausibility, TheWarningsAreInRunJson) {
  stages::GroundCase c = small_case(write_forces("million_run.csv", 30, 1e6));
  c.out = (work_dir() / "million_run").string(), c.snapshot_every = 0;
  fs::remove_all(c.out);
  stages::run_ground_stage(c);
  const auto j = nlohmann::json::parse(roadvib::test::slurp(fs::path(c.out) / "run.json"));
  std::string all;
  for (const auto& w : j["warnings"]) all += w.get<std::string>() + "\n";
  EXPECT_NE(all.find("beyond any road vehicle's wheel"), std::string::npos) << all;
  EXPECT_TRUE(j.contains("estimate"));
  fs::remove_all(work_dir());
}
