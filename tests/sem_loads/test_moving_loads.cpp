// MovingTyreLoads: wheels at y_path -+ track / 2 with half the axle force each, x and force interpolated
// linearly in time (against hand-computed interpolants), the total or only the dynamic part, x_shift_m, and
// every bad input: a force file that does not cover the run, a load that moves off the box in x, a patch
// that leaves the road strip or the box in y, a patch larger than the road or the box, bad options.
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
