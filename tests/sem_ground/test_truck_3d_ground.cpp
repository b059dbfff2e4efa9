// The 3D two-axle truck through both steps (vehicle stage, then the ground stage on a small coarse box
// without the road, receivers at y = +8 and -8 m): over a full-width obstacle the truck does not roll and
// the ground response is mirror-symmetric about its centre line; over a pothole under its left wheels
// (y > 0) the left wheels are loaded more and the ground moves more on the left side (ratio printed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "ground_stage.hpp"
#include "roadvib/common/csv.hpp"
#include "vehicle_stage.hpp"

namespace fs = std::filesystem;
using namespace roadvib;

namespace {

fs::path work_dir() {
  static const fs::path d = fs::temp_directory_path() / ("roadvib_truck_3d_ground_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

/// receivers.csv of the ground stage (f_max 8 Hz, 3 m elements, no road, the dynamic part of the loads)
/// driven by truck_3d over `obstacle` (y_from_m: the obstacle's lateral extent starts there, if given).
Table run_both(const std::string& name, const std::string& obstacle, std::optional<double> y_from_m) {
  stages::VehicleStageCase v;
  v.vehicle.model = "truck_3d";
  v.vehicle.road.kind = obstacle;
  v.vehicle.road.y_from_m = y_from_m;
  v.vehicle.progress = false;
  v.out = (work_dir() / (name + "_vehicle")).string();
  stages::run_vehicle_stage(v);
  stages::GroundCase g;
  g.forces = (fs::path(v.out) / "contact_forces.csv").string();
  g.out = (work_dir() / (name + "_ground")).string();
  g.receivers = "-8,8";
  g.road.clear();
  g.fmax = 8, g.size = 3, g.depth = 12, g.margin = 4, g.y_margin = 4, g.ramp = 0, g.load = "dynamic";
  g.t_start = 1.5, g.duration = 1.0;  // from the front axle 2.5 m before the obstacle until the rear axle is past it
  g.snapshot_every = 0;
  g.absorbing_layer = "none", g.order = 4;  // a small box: the dashpots alone (the symmetry holds whatever the border)
  stages::run_ground_stage(g);
  return read_csv(fs::path(g.out) / "receivers.csv");
}

double peak(const std::vector<double>& v) {
  double p = 0;
  for (double x : v) p = std::max(p, std::abs(x));
  return p;
}

}  // namespace

TEST(Truck3dGround, FullWidthObstacleGivesAMirrorSymmetricResponse) {
  const Table t = run_both("trapezoid", "trapezoid", std::nullopt);
  const auto& left = t.data[t.column("d-8m_vz_m_s")];  // y = +8 m
  const auto& right = t.data[t.column("d8m_vz_m_s")];  // y = -8 m
  double d = 0;
  for (std::size_t i = 0; i < left.size(); ++i) d = std::max(d, std::abs(left[i] - right[i]));
  std::printf("PPV_z %.4g mm/s at y = +8 m and %.4g mm/s at -8 m; max difference %.2e of the peak\n",
              1e3 * peak(left), 1e3 * peak(right), d / peak(left));
  ASSERT_GT(peak(left), 0.0);
  EXPECT_LT(d / peak(left), 1e-9);
}

TEST(Truck3dGround, PotholeUnderTheLeftWheelsShakesTheLeftSideMore) {
  const Table t = run_both("pothole", "pothole", 0.0);
  const double left = peak(t.data[t.column("d-8m_vz_m_s")]), right = peak(t.data[t.column("d8m_vz_m_s")]);
  std::printf("PPV_z %.4g mm/s at y = +8 m (the pothole's side), %.4g mm/s at -8 m: ratio %.3f\n", 1e3 * left,
              1e3 * right, left / right);
  EXPECT_GT(left / right, 1.1);
}
