// The tyre models' range against a run (tyre::validity_warnings): the validation case (the trapezoid of
// 54 mm at 30 km/h) gives no warning for any model; a speed beyond the quasi-static models' 100 km/h (120
// and 1000 km/h), an obstacle higher than half the radius (a 2 m bump, a 100 m high profile), a step under
// the point follower (not under the enveloping disc), an integration or output step too coarse for the
// road's shortest feature each give their warning.
#include <gtest/gtest.h>

#include <string>

#include "roadvib/road/profiles.hpp"
#include "tyre_test_util.hpp"

using namespace roadvib;

namespace {

tyre::RunConditions at_kmh(double kmh) {
  tyre::RunConditions r;
  r.speed_m_s = kmh / 3.6, r.dt_s = 1e-4, r.output_dt_s = 5e-4, r.x_min_m = -5, r.x_max_m = 15;
  return r;
}

std::string joined(const std::vector<std::string>& w) {
  std::string s;
  for (const auto& x : w) s += x + "\n";
  return s;
}

bool has(const std::vector<std::string>& w, const std::string& words) { return joined(w).find(words) != std::string::npos; }

}  // namespace

TEST(TyreValidity, TheValidationCaseIsInsideEveryModelsRange) {
  const auto plateau = road::make_trapezoid(1.0, 0.054, 0.5, 0.7, 0.5);
  for (const char* kind : {"point", "disc", "cam"})
    EXPECT_TRUE(tyre::validity_warnings(kind, tyretest::front_tyre(), *plateau, at_kmh(30)).empty())
        << kind << ": " << joined(tyre::validity_warnings(kind, tyretest::front_tyre(), *plateau, at_kmh(30)));
}

TEST(TyreValidity, SpeedsBeyondTheQuasiStaticRange) {
  const auto plateau = road::make_trapezoid(1.0, 0.054, 0.5, 0.7, 0.5);
  EXPECT_TRUE(tyre::validity_warnings("disc", tyretest::front_tyre(), *plateau, at_kmh(90)).empty());
  for (double kmh : {120.0, 1000.0}) {
    const auto w = tyre::validity_warnings("disc", tyretest::front_tyre(), *plateau, at_kmh(kmh));
    EXPECT_TRUE(has(w, "km/h is beyond the tyre models' range")) << kmh << ": " << joined(w);
  }
}

TEST(TyreValidity, ObstaclesHigherThanHalfTheRadius) {
  // A 2 m plateau and a 100 m high half-sine (R0 0.5 m); a 0.2 m plateau is within half the radius.
  for (double h : {2.0, 100.0}) {
    const auto bump = road::make_half_sine(1.0, h, 3.0);
    for (const char* kind : {"point", "disc", "cam"}) {
      const auto w = tyre::validity_warnings(kind, tyretest::front_tyre(), *bump, at_kmh(30));
      EXPECT_TRUE(has(w, "times the tyre's unloaded radius")) << kind << " " << h << ": " << joined(w);
    }
  }
  const auto low = road::make_trapezoid(1.0, 0.2, 0.5, 0.7, 0.5);
  EXPECT_FALSE(has(tyre::validity_warnings("disc", tyretest::front_tyre(), *low, at_kmh(30)), "unloaded radius"));
}

TEST(TyreValidity, AStepUnderThePointFollower) {
  const auto step = road::make_step(1.0, 0.054);
  EXPECT_TRUE(has(tyre::validity_warnings("point", tyretest::front_tyre(), *step, at_kmh(30)), "the point follower has no "
                                                                                               "enveloping"));
  // The enveloping models spread it over the contact length themselves.
  EXPECT_FALSE(has(tyre::validity_warnings("disc", tyretest::front_tyre(), *step, at_kmh(30)), "step"));
}

TEST(TyreValidity, StepsTooCoarseForTheRoadsShortestFeature) {
  const auto plateau = road::make_trapezoid(1.0, 0.054, 0.5, 0.7, 0.5);
  auto run = at_kmh(30);
  run.dt_s = 0.01;  // 83 mm per step, more than a quarter of the 0.2 m contact length
  EXPECT_TRUE(has(tyre::validity_warnings("cam", tyretest::front_tyre(), *plateau, run), "--dt-s"));
  run.dt_s = 1e-4, run.output_dt_s = 0.02;  // 167 mm per output sample
  EXPECT_TRUE(has(tyre::validity_warnings("cam", tyretest::front_tyre(), *plateau, run), "--output-dt-s"));
  // The point follower sees the pothole's 50 mm walls: a step of 20 mm per integration step is too coarse.
  const auto pothole = road::make_pothole(2.0, 0.03, 0.5, road::PotholeShape::ramps, 0.05);
  run.output_dt_s = 5e-4, run.dt_s = 2.4e-3;
  EXPECT_TRUE(has(tyre::validity_warnings("point", tyretest::front_tyre(), *pothole, run), "--dt-s"));
}
