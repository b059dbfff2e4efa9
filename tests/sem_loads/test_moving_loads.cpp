// MovingTyreLoads: wheels at y_path -+ track / 2 with half the axle force each, x and force interpolated
// linearly in time (against hand-computed interpolants), the total or only the dynamic part, x_shift_m, and
// every bad input: a force file that does not cover the run, a load that moves off the box in x, a patch
// that leaves the road strip or the box in y, a patch larger than the road or the box, bad options.
// Per-wheel histories: each wheel loads its own patch at its own x and y (a y history interpolated in time),
// checked by the force and its first moments against hand-computed values; a per-axle history and the
// same wheels numbered as a per-wheel file gives bitwise the same nodal forces; a wheel that leaves the
// road strip (now or later in the run) or the box is named.
#include <cmath>
#include <gtest/gtest.h>
#include <string>

#include "../support/input_errors.hpp"
#include "load_boxes.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/sem/moving_load.hpp"

using namespace roadvib;
using namespace roadvib::sem;

namespace {

// Box x, y = -2..2 m (1 m elements), order 3. Two axles: x1 = -0.5, 0, 1 m at t = 0, 0.1, 0.3 s (the speed
// changes), x2 = x1 - 0.8 m; F_static 1000 / 1500 N, F_dynamic as below.
ElasticBox box3() { return test::make_box(3, {-2, -1, 0, 1, 2}, {-2, -1, 0, 1, 2}); }
AxleForces two_axles() {
  return test::make_forces({0, 0.1, 0.3}, {{-0.5, 0, 1}, {-1.3, -0.8, 0.2}}, {1000, 1500},
                           {{0, 2000, 1000}, {0, -300, 600}});
}

struct Sums {
  double f = 0, fx = 0, fy = 0, f_low = 0, fy_low = 0;  // *_low: nodes with y < y_path (the first wheel)
};

Sums sums(const ElasticBox& box, const MovingTyreLoads& loads, double t) {
  std::vector<std::pair<std::size_t, double>> out;
  loads.nodal_forces(t, out);
  Sums s;
  for (const auto& n : test::locate(box, out)) {
    EXPECT_TRUE(n.on_top_z);
    s.f -= n.fz_N, s.fx -= n.fz_N * n.x_m, s.fy -= n.fz_N * n.y_m;
    if (n.y_m < loads.options().y_path_m) s.f_low -= n.fz_N, s.fy_low -= n.fz_N * n.y_m;
  }
  return s;
}

using roadvib::test::input_error;

// Three wheels on box3 at t = 0, 0.1, 0.3 s: wheels 1 and 2 side by side (wheel 2's y moves from -0.6 to
// 0 m), wheel 3 behind them; F_static 1000 / 900 / 1500 N.
WheelForces three_wheels(std::vector<double> y1 = {0.8, 0.8, 0.8}, std::vector<double> x2 = {0.5, 0.7, 1.0}) {
  return test::make_wheel_forces({0, 0.1, 0.3}, {{0.5, 0.7, 1.0}, x2, {-1.0, -0.8, -0.5}},
                                 {y1, {-0.6, -0.4, 0.0}, {0.3, 0.3, 0.3}}, {1000, 900, 1500},
                                 {{0, 200, 100}, {0, -100, 300}, {0, 50, -50}});
}

}  // namespace

TEST(SemMovingLoads, WheelsSplitTheAxleForceAcrossTheTrack) {
  // y elements of 0.5 m: the wheels at -0.9 and 1.1 m straddle the edges y = -1 and y = 1, and the nodes
  // of their elements (y in -1.5..-0.5 and 0.5..1.5 m) are apart, so y < y_path selects the first wheel.
  const auto box = test::make_box(3, {-2, -1, 0, 1, 2}, {-2, -1.5, -1, -0.5, 0, 0.5, 1, 1.5, 2});
  MovingLoadOptions o;
  o.y_path_m = 0.1;
  const MovingTyreLoads loads(box, two_axles(), o);
  const double t = 0.1, F1 = 3000, F2 = 1200, x1 = 0, x2 = -0.8;
  const auto s = sums(box, loads, t);
  EXPECT_NEAR(s.f, F1 + F2, 1e-12 * (F1 + F2));
  EXPECT_NEAR(s.fx, F1 * x1 + F2 * x2, 1e-12 * (F1 + F2));
  EXPECT_NEAR(s.fy, (F1 + F2) * 0.1, 1e-12 * (F1 + F2) * 0.1);
  EXPECT_NEAR(s.f_low, 0.5 * (F1 + F2), 1e-12 * (F1 + F2));
  EXPECT_NEAR(s.fy_low, 0.5 * (F1 + F2) * -0.9, 1e-12 * (F1 + F2));
  const auto p = loads.patches(t);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p[0].y_m, -0.9);
  EXPECT_DOUBLE_EQ(p[1].y_m, 1.1);
  EXPECT_DOUBLE_EQ(p[0].force_N, 1500);
  EXPECT_DOUBLE_EQ(p[3].force_N, 600);
}

TEST(SemMovingLoads, InterpolatesPositionAndForceInTime) {
  const auto box = box3();
  MovingLoadOptions o;
  o.x_shift_m = 0.3;
  const MovingTyreLoads loads(box, two_axles(), o);
  // t = 0.05: halfway in the first interval; t = 0.25: three quarters into the second; t = 0.3: the last sample.
  struct Expect {
    double t, x1, F1, x2, F2;
  };
  for (const Expect& e : {Expect{0.05, -0.25, 2000, -1.05, 1350}, Expect{0.25, 0.75, 2250, -0.05, 1875},
                          Expect{0.3, 1.0, 2000, 0.2, 2100}, Expect{0.0, -0.5, 1000, -1.3, 1500}}) {
    SCOPED_TRACE(::testing::Message() << "t = " << e.t);
    const auto p = loads.patches(e.t);
    EXPECT_NEAR(p[0].x_m, e.x1 + 0.3, 1e-14);
    EXPECT_NEAR(p[2].x_m, e.x2 + 0.3, 1e-14);
    EXPECT_NEAR(2 * p[0].force_N, e.F1, 1e-11);
    EXPECT_NEAR(2 * p[2].force_N, e.F2, 1e-11);
    const auto s = sums(box, loads, e.t);
    EXPECT_NEAR(s.f, e.F1 + e.F2, 1e-12 * (e.F1 + e.F2));
    EXPECT_NEAR(s.fx, e.F1 * (e.x1 + 0.3) + e.F2 * (e.x2 + 0.3), 1e-12 * (e.F1 + e.F2));
  }
}

TEST(SemMovingLoads, DynamicPartOnly) {
  const auto box = box3();
  MovingLoadOptions o;
  o.load = LoadPart::dynamic;
  const MovingTyreLoads loads(box, two_axles(), o);
  EXPECT_NEAR(sums(box, loads, 0.0).f, 0, 1e-12);  // the run starts in static equilibrium
  const auto s = sums(box, loads, 0.2);            // F_dynamic: 1500 and 150 N at x1 = 0.5, x2 = -0.3
  EXPECT_NEAR(s.f, 1650, 1e-12 * 1650);
  EXPECT_NEAR(s.fx, 1500 * 0.5 + 150 * -0.3, 1e-12 * 1650);
  EXPECT_EQ(parse_load_part("dynamic"), LoadPart::dynamic);
  EXPECT_EQ(parse_load_part("total"), LoadPart::total);
  EXPECT_EQ(input_error([] { parse_load_part("both"); }).item(), "--load");
}

TEST(SemMovingLoads, ForceFileMustCoverTheRun) {
  const auto box = box3();
  const MovingTyreLoads loads(box, two_axles());
  loads.validate(0, 0.3);
  const auto e = input_error([&] { loads.validate(0.05, 0.5); });
  EXPECT_EQ(e.item(), "--forces");
  EXPECT_NE(std::string(e.what()).find("covers t = 0..0.3 s"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("needs t = 0.05..0.5 s"), std::string::npos) << e.what();
  EXPECT_EQ(input_error([&] { loads.validate(-0.1, 0.2); }).item(), "--forces");
  std::vector<std::pair<std::size_t, double>> out;
  EXPECT_EQ(input_error([&] { loads.nodal_forces(0.31, out); }).item(), "--forces");
}

TEST(SemMovingLoads, LoadMustStayInTheBoxAlongX) {
  const auto box = box3();
  MovingLoadOptions o;
  o.x_shift_m = 1.0;  // axle 1 reaches x = 2 m (its patch 2.1 m) at t = 0.3 s; up to t = 0.2 s it stays inside
  const MovingTyreLoads loads(box, two_axles(), o);
  loads.validate(0, 0.2);
  const auto e = input_error([&] { loads.validate(0, 0.3); });
  EXPECT_EQ(e.item(), "--forces x_axle1_m");
  EXPECT_NE(std::string(e.what()).find("at t = 0.3 s"), std::string::npos) << e.what();
  std::vector<std::pair<std::size_t, double>> out;
  EXPECT_EQ(input_error([&] { loads.nodal_forces(0.3, out); }).item(), "--forces x_axle1_m");
  o.x_shift_m = -0.65;  // axle 2 starts at x = -1.95 m: its patch leaves the box at x = -2.05 m
  const MovingTyreLoads rear(box, two_axles(), o);
  EXPECT_EQ(input_error([&] { rear.validate(0, 0.3); }).item(), "--forces x_axle2_m");
  rear.validate(0.05, 0.3);
}

TEST(SemMovingLoads, PatchMustLieOnTheRoadAndInTheBox) {
  const auto box = box3();
  auto error_for = [&](MovingLoadOptions o) {
    return input_error([&] { MovingTyreLoads l(box, two_axles(), o); });
  };
  MovingLoadOptions o;
  o.y_path_m = 1.0;  // right wheel at y = 2 m: half its patch outside the box
  auto e = error_for(o);
  EXPECT_EQ(e.item(), "contact patch");
  EXPECT_NE(std::string(e.what()).find("leaves the box"), std::string::npos) << e.what();
  o = {};
  o.y_road_min_m = -1.5, o.y_road_max_m = 1.5, o.y_path_m = 0.4;  // right patch up to y = 1.525 m
  e = error_for(o);
  EXPECT_EQ(e.item(), "contact patch");
  EXPECT_NE(std::string(e.what()).find("leaves the road strip"), std::string::npos) << e.what();
  o.y_path_m = 0.3;  // up to 1.425 m: on the road
  MovingTyreLoads ok(box, two_axles(), o);
  o = {};
  o.y_road_min_m = 0.9, o.y_road_max_m = 1.1;  // a 0.2 m road for a 0.25 m patch
  e = error_for(o);
  EXPECT_EQ(e.item(), "contact patch");
  EXPECT_NE(std::string(e.what()).find("larger than the road"), std::string::npos) << e.what();
  o = {};
  o.patch_length_m = 4.5;
  e = error_for(o);
  EXPECT_EQ(e.item(), "contact patch");
  EXPECT_NE(std::string(e.what()).find("larger than the box"), std::string::npos) << e.what();
}

TEST(SemMovingLoads, BadOptionsNameTheItem) {
  const auto box = box3();
  auto item_for = [&](MovingLoadOptions o) {
    return input_error([&] { MovingTyreLoads l(box, two_axles(), o); }).item();
  };
  MovingLoadOptions o;
  o.patch_width_m = -0.25;
  EXPECT_EQ(item_for(o), "contact patch");
  o = {};
  o.track_width_m = 0.2;
  EXPECT_EQ(item_for(o), "track width");
  o = {};
  o.y_road_min_m = 1, o.y_road_max_m = -1;
  EXPECT_EQ(item_for(o), "road strip");
  o = {};
  o.x_shift_m = std::nan("");
  EXPECT_EQ(item_for(o), "x_shift_m");
}

TEST(SemMovingLoads, EachWheelLoadsItsOwnPatch) {
  const auto box = box3();
  MovingLoadOptions o;
  o.y_path_m = 0.1;
  o.track_width_m = 0.1;  // not used for per-wheel histories (it is less than the patch width)
  const MovingTyreLoads loads(box, three_wheels(), o);
  // t = 0.2 s, halfway through the second interval: x 0.85, 0.85, -0.65 m; y (vehicle frame) 0.8, -0.2,
  // 0.3 m; F 1150, 1000, 1500 N.
  const double F[3] = {1150, 1000, 1500}, x[3] = {0.85, 0.85, -0.65}, y[3] = {0.8, -0.2, 0.3};
  const auto p = loads.patches(0.2);
  ASSERT_EQ(p.size(), 3u);
  double f = 0, fx = 0, fy = 0;
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(p[j].wheel, j);
    EXPECT_NEAR(p[j].x_m, x[j], 1e-14);
    EXPECT_NEAR(p[j].y_m, 0.1 + y[j], 1e-14);
    EXPECT_NEAR(p[j].force_N, F[j], 1e-11);
    f += F[j], fx += F[j] * x[j], fy += F[j] * (0.1 + y[j]);
  }
  const auto s = sums(box, loads, 0.2);
  EXPECT_NEAR(s.f, f, 1e-12 * f);
  EXPECT_NEAR(s.fx, fx, 1e-12 * f);
  EXPECT_NEAR(s.fy, fy, 1e-12 * f);
  EXPECT_EQ(loads.wheel_name(2), "wheel 3");
}

TEST(SemMovingLoads, PerAxleAndPerWheelNumberingGiveBitwiseTheSameForces) {
  const auto box = box3();
  MovingLoadOptions o;
  o.y_path_m = 0.1, o.track_width_m = 1.8;  // wheels at y = -0.8 and 1.0 m: not exact sums of the parts
  const MovingTyreLoads axles(box, two_axles(), o);
  // The same wheels as a per-wheel file numbers them: front to rear, within an axle from +y to -y.
  WheelForces w = wheels_from_axles(two_axles(), 1.8);
  ASSERT_EQ(w.n_wheels(), 4u);
  w.wheels = {w.wheels[1], w.wheels[0], w.wheels[3], w.wheels[2]};
  for (auto& h : w.wheels) h.axle = 0;
  w.per_wheel = true;
  const MovingTyreLoads wheels(box, w, o);
  EXPECT_EQ(axles.wheel_name(1), "axle 1's wheel at y_path_m + track/2");
  for (double t : {0.0, 0.05, 0.1, 0.25, 0.3}) {
    SCOPED_TRACE(::testing::Message() << "t = " << t);
    std::vector<std::pair<std::size_t, double>> a, b;
    axles.nodal_forces(t, a);
    wheels.nodal_forces(t, b);
    EXPECT_EQ(a, b);  // the same (dof, force) sequence, bit for bit
    EXPECT_FALSE(a.empty());
  }
}

TEST(SemMovingLoads, WheelOffTheRoadOrTheBoxIsNamed) {
  const auto box = box3();
  MovingLoadOptions o;
  o.y_road_min_m = -1.5, o.y_road_max_m = 1.5;
  MovingTyreLoads ok(box, three_wheels(), o);
  // Wheel 1 at y = 1.45 m: its patch reaches 1.575 m, beyond the road edge.
  auto e = input_error([&] { MovingTyreLoads l(box, three_wheels({1.45, 1.45, 1.45}), o); });
  EXPECT_EQ(e.item(), "--forces y_wheel1_m");
  EXPECT_NE(std::string(e.what()).find("wheel 1 (y = 1.45 m"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("leaves the road strip y = -1.5..1.5 m"), std::string::npos) << e.what();
  // Without a road, y = 1.95 m leaves the box (y = -2..2 m).
  e = input_error([&] { MovingTyreLoads l(box, three_wheels({1.95, 1.95, 1.95})); });
  EXPECT_EQ(e.item(), "--forces y_wheel1_m");
  EXPECT_NE(std::string(e.what()).find("leaves the box y = -2..2 m"), std::string::npos) << e.what();
  // A y history that leaves the road later: 1.2 m at t = 0.1 s (patch edge 1.325 m) to 1.5 m at t = 0.3 s,
  // off the road after t = 0.1 + 0.2 (1.375 - 1.2) / 0.3 = 0.2167 s.
  const MovingTyreLoads drifting(box, three_wheels({1.0, 1.2, 1.5}), o);
  drifting.validate(0, 0.2);
  e = input_error([&] { drifting.validate(0, 0.3); });
  EXPECT_EQ(e.item(), "--forces y_wheel1_m");
  EXPECT_NE(std::string(e.what()).find("at t = 0.3 s"), std::string::npos) << e.what();
  std::vector<std::pair<std::size_t, double>> out;
  drifting.nodal_forces(0.2, out);
  EXPECT_EQ(input_error([&] { drifting.nodal_forces(0.25, out); }).item(), "--forces y_wheel1_m");
}

TEST(SemMovingLoads, WheelLeavingTheBoxAlongXIsNamed) {
  const auto box = box3();
  MovingLoadOptions o;
  o.x_shift_m = 0.5;  // wheel 2 reaches x = 2 m (its patch 2.1 m) at t = 0.3 s; wheel 1 stays at 1.5 m
  const MovingTyreLoads loads(box, three_wheels({0.8, 0.8, 0.8}, {0.5, 0.7, 1.5}), o);
  loads.validate(0, 0.2);
  const auto e = input_error([&] { loads.validate(0, 0.3); });
  EXPECT_EQ(e.item(), "--forces x_wheel2_m");
  EXPECT_NE(std::string(e.what()).find("wheel 2's contact patch reaches x = 1.9..2.1 m at t = 0.3 s"), std::string::npos)
      << e.what();
}
