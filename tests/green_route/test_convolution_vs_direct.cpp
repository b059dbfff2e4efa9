// The Green's-function route against the moving-load run (ground_response's two methods on the same case):
// a two-axle vehicle at 30 km/h with and without the road, and a standing load (v = 0) switched on by the
// ramp. Both boxes are one lattice along x (the receiver line and the load on element edges), but the
// moving-load run's box follows the load path and the impulse runs' is centred on the load, so their
// borders differ, and on this small, coarse model (10.8 m elements, 8 Hz) that is what is left. Held here,
// in the resolved band (below 0.8 f_max) at 8 and 16 m: PPV_z within 1 % for the moving vehicle; the
// relative L2 of the velocity vector within 2 % for the standing load. Printed, not held: the moving
// vehicle's L2 (vz 1.7-2.5 %, vx up to 22 % at 16 m, where the x faces are nearest), and the receiver 2 m
// from the centre line, 1 m from a wheel track (the velocity's L2 0.9 % with the road, 2.1 % without).
#include "green_cases.hpp"

using namespace roadvib;
using namespace roadvib::test;

namespace {

const std::vector<std::string> kReceivers = {"d2m", "d8m", "d16m"};  // the case's receivers

enum class Held { ppv_z, l2 };

void expect_same(const stages::GroundCase& c, const std::string& what, Held held) {
  const Table direct = run_stage(c, "direct");
  const Table green = run_stage(c, "green");
  for (const auto& r : kReceivers) {
    const auto one = compare_band(green, direct, {r}, c.fmax);
    std::printf("%s, %s: relative L2 vx %.2f %%, vy %.2f %%, vz %.2f %%, all %.2f %%; PPV_z %.3f %%\n", what.c_str(),
                r.c_str(), 100 * one.l2_component[0], 100 * one.l2_component[1], 100 * one.l2_component[2], 100 * one.l2,
                100 * one.ppv_z);
  }
  const auto cmp = compare_band(green, direct, {"d8m", "d16m"}, c.fmax);
  if (held == Held::ppv_z) {
    EXPECT_LT(cmp.ppv_z, 0.01) << what;
  } else {
    EXPECT_LT(cmp.l2, 0.02) << what;
  }
}

}  // namespace

TEST(GreenRoute, MovingVehicleOnTheRoadEqualsTheMovingLoadRun) {
  auto c = small_green_case(write_two_axle_forces("moving_road.csv", 30 / 3.6, 3.5), "moving_road", true);
  expect_same(c, "30 km/h, road, total load", Held::ppv_z);
}

TEST(GreenRoute, MovingVehicleWithoutRoadEqualsTheMovingLoadRun) {
  auto c = small_green_case(write_two_axle_forces("moving_soil.csv", 30 / 3.6, 3.5), "moving_soil", false);
  c.load = "dynamic";
  expect_same(c, "30 km/h, no road, dynamic load", Held::ppv_z);
}

TEST(GreenRoute, StandingLoadEqualsTheStandingLoadRun) {
  // v = 0: the axles stand at x = -1 and -5 m; the ramp switches their weight on over 0.5 s.
  auto c = small_green_case(write_two_axle_forces("standing.csv", 0, 2.0, -1), "standing", true);
  c.t_start = 0.001, c.duration = 1.5;
  expect_same(c, "standing load, road", Held::l2);
}
