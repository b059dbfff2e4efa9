// Roads that differ between the wheel tracks, through the vehicle step: the 3D truck over a pothole under
// its left wheels only rolls and loads its two sides differently (contact_forces.csv's wheel columns);
// a speed cushion narrower than the truck's track is straddled (no dynamic force) while the car's
// narrower track hits it; a planar model on such a road, and a track width given to a 3D model, are
// refused naming the option.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "roadvib/common/error.hpp"
#include "roadvib/vehicle/vehicle_run.hpp"
#include "vehicle_test_util.hpp"

using namespace roadvib;

namespace {

vehicle::VehicleCase pothole_case(const char* model) {
  vehicle::VehicleCase c;
  c.model = model;
  c.tyre = "disc";
  c.progress = false;
  c.road.kind = "pothole";
  c.road.y_from_m = 0.0;  // under the left wheels (y > 0) only
  return c;
}

double peak_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

std::string error_item(const vehicle::VehicleCase& c) {
  try {
    (void)test::prepare(c);
  } catch (const InputError& e) {
    return e.item();
  }
  return "";
}

}  // namespace

TEST(OneSidedRoad, TruckRollsOverAPotholeUnderItsLeftWheels) {
  auto s = test::prepare(pothole_case("truck_3d"));
  const auto r = vehicle::run_vehicle(*s.pv.system, s.pv.run);
  const auto& t = r.contact;
  const auto& roll = r.motion.data[r.motion.column("phi_body_rad")];
  const double roll_peak = peak_abs(roll);
  double ratio_min = 1e300;
  for (int axle = 0; axle < 2; ++axle) {
    const int left = 2 * axle + 1, right = 2 * axle + 2;
    EXPECT_GT(t.data[t.column("y_wheel" + std::to_string(left) + "_m")][0], 0.0);
    EXPECT_LT(t.data[t.column("y_wheel" + std::to_string(right) + "_m")][0], 0.0);
    const double pl = peak_abs(t.data[t.column("F_dynamic_wheel" + std::to_string(left) + "_N")]);
    const double pr = peak_abs(t.data[t.column("F_dynamic_wheel" + std::to_string(right) + "_N")]);
    std::printf("axle %d: peak dynamic force left %.2f kN, right %.2f kN (ratio %.2f)\n", axle + 1, pl / 1e3, pr / 1e3,
                pl / pr);
    ratio_min = std::min(ratio_min, pl / pr);
    // Each axle's columns stay the sums of its wheels.
    const auto& Fa = t.data[t.column("F_axle" + std::to_string(axle + 1) + "_N")];
    const auto& Fl = t.data[t.column("F_wheel" + std::to_string(left) + "_N")];
    const auto& Fr = t.data[t.column("F_wheel" + std::to_string(right) + "_N")];
    for (std::size_t k = 0; k < t.rows(); ++k) ASSERT_NEAR(Fa[k], Fl[k] + Fr[k], 1e-9 * Fa[0]);
  }
  std::printf("peak body roll %.3e rad\n", roll_peak);
  // The wheels in the pothole are loaded far more than those on the flat side, and the body rolls.
  EXPECT_GT(ratio_min, 1.5);
  EXPECT_GT(roll_peak, 1e-3);
}

TEST(OneSidedRoad, FullWidthPotholeDoesNotRollTheTruck) {
  auto c = pothole_case("truck_3d");
  c.road.y_from_m.reset();
  auto s = test::prepare(c);
  const auto r = vehicle::run_vehicle(*s.pv.system, s.pv.run);
  EXPECT_LT(peak_abs(r.motion.data[r.motion.column("phi_body_rad")]), 1e-12);
}

TEST(OneSidedRoad, SpeedCushionStraddledByTheTruckHitByTheCar) {
  // A cushion 1.7 m wide on the centre line: the truck's wheels at -+1.0 m pass beside it, the car's at
  // -+0.775 m run over it.
  for (const auto& [model, hits] : {std::pair{"truck_3d", false}, std::pair{"car_3d", true}}) {
    vehicle::VehicleCase c;
    c.model = model;
    c.tyre = "disc";
    c.progress = false;
    c.road.kind = "cosine";
    c.road.height_m = 0.065;
    c.road.length_m = 2.5;
    c.road.y_from_m = -0.85;
    c.road.y_to_m = 0.85;
    auto s = test::prepare(c);
    const auto r = vehicle::run_vehicle(*s.pv.system, s.pv.run);
    const double peak = *std::max_element(r.peak_dynamic_wheel_N.begin(), r.peak_dynamic_wheel_N.end());
    const double weight = *std::max_element(r.static_wheel_N.begin(), r.static_wheel_N.end());
    std::printf("%s: peak dynamic wheel force %.3g N of a static %.3g N\n", model, peak, weight);
    if (hits)
      EXPECT_GT(peak, 0.1 * weight) << model;
    else
      EXPECT_LT(peak, 1e-9 * weight) << model;
  }
}

TEST(OneSidedRoad, PlanarModelIsRefused) {
  EXPECT_EQ(error_item(pothole_case("truck_2d")), "--obstacle-y-from-m");
  vehicle::VehicleCase c;
  c.model = "truck_2d";
  c.progress = false;
  c.road.roughness = road::RoughnessSpec{};
  c.road.roughness->tracks = road::RoughnessTracks::two;
  EXPECT_EQ(error_item(c), "--roughness-tracks");
  c.road.roughness->tracks = road::RoughnessTracks::one;
  EXPECT_EQ(error_item(c), "");
}

TEST(OneSidedRoad, TrackWidthOfA3dModelIsRefused) {
  vehicle::VehicleCase c;
  c.model = "car_3d";
  c.progress = false;
  c.track_width_m = 1.6;
  EXPECT_EQ(error_item(c), "--track-width-m");
}
