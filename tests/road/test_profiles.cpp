// Deterministic profiles against closed forms: heights and slopes at known points, slope against a
// finite difference of the height, area by quadrature against the closed-form area, input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "../support/input_errors.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/road/profiles.hpp"

using namespace roadvib::road;
using std::numbers::pi;

namespace {
// Composite midpoint rule over [a, b] with n intervals.
double area(const Profile& p, double a, double b, int n = 200000) {
  const double h = (b - a) / n;
  double s = 0;
  for (int i = 0; i < n; ++i) s += p.height_m(a + (i + 0.5) * h);
  return s * h;
}

using roadvib::test::item_of;
}  // namespace

TEST(Profiles, TrapezoidValidationCaseClosedForm) {
  auto p = make_trapezoid(0.0, 0.054, 0.5, 0.7, 0.5);
  EXPECT_DOUBLE_EQ(p->height_m(-1.0), 0.0);
  EXPECT_NEAR(p->height_m(0.25), 0.027, 1e-15);
  EXPECT_NEAR(p->height_m(0.5), 0.054, 1e-15);
  EXPECT_NEAR(p->height_m(0.85), 0.054, 1e-15);
  EXPECT_NEAR(p->height_m(1.45), 0.027, 1e-15);
  EXPECT_NEAR(p->height_m(1.7), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(p->height_m(3.0), 0.0);
  EXPECT_NEAR(p->slope(0.1), 0.108, 1e-14);   // 54 mm over 0.5 m: 10.8 % (validation-case plateau)
  EXPECT_NEAR(p->slope(1.0), 0.0, 1e-14);
  EXPECT_NEAR(p->slope(1.6), -0.108, 1e-14);
  // right-sided at the kinks
  EXPECT_NEAR(p->slope(0.0), 0.108, 1e-14);
  EXPECT_NEAR(p->slope(0.5), 0.0, 1e-14);
  EXPECT_NEAR(p->slope(1.2), -0.108, 1e-14);
  EXPECT_NEAR(p->slope(1.7), 0.0, 1e-14);
  EXPECT_DOUBLE_EQ(p->x_begin_m(), 0.0);
  EXPECT_NEAR(p->x_end_m(), 1.7, 1e-15);
  EXPECT_EQ(p->kinks_m().size(), 4u);
  EXPECT_NE(p->describe().find("0.054 m"), std::string::npos) << p->describe();
}

TEST(Profiles, SmoothShapesClosedForm) {
  const double x0 = 2.0, H = 0.12, L = 1.7;
  auto hs = make_half_sine(x0, H, L);
  EXPECT_NEAR(hs->height_m(x0 + L / 2), H, 1e-15);
  EXPECT_NEAR(hs->height_m(x0 + L / 6), H / 2, 1e-15);  // sin(pi/6) = 1/2
  EXPECT_NEAR(hs->slope(x0 + L / 3), H * pi / L * 0.5, 1e-14);
  EXPECT_DOUBLE_EQ(hs->height_m(x0 - 0.1), 0.0);
  auto cs = make_cosine(x0, H, L);
  EXPECT_NEAR(cs->height_m(x0 + L / 4), H / 2, 1e-15);
  EXPECT_NEAR(cs->height_m(x0 + L / 2), H, 1e-15);
  EXPECT_NEAR(cs->slope(x0 + L / 4), H * pi / L, 1e-14);
  EXPECT_NEAR(cs->slope(x0), 0.0, 1e-15);
  auto st = make_step(1.0, 0.02);
  EXPECT_DOUBLE_EQ(st->height_m(std::nextafter(1.0, 0.0)), 0.0);
  EXPECT_DOUBLE_EQ(st->height_m(1.0), 0.02);
  auto ss = make_step(1.0, 0.02, 0.1);
  EXPECT_NEAR(ss->height_m(1.05), 0.01, 1e-15);
  EXPECT_NEAR(ss->slope(1.05), 0.02 * pi / 0.2, 1e-13);
  EXPECT_NEAR(ss->height_m(1.2), 0.02, 1e-15);
  auto pr = make_pothole(0.0, 0.05, 1.0, PotholeShape::ramps, 0.1);
  EXPECT_NEAR(pr->height_m(0.05), -0.025, 1e-15);
  EXPECT_NEAR(pr->height_m(0.5), -0.05, 1e-15);
  EXPECT_NEAR(pr->slope(0.95), 0.5, 1e-13);
  auto pv = make_pothole(0.0, 0.05, 1.0, PotholeShape::ramps, 0.0);  // vertical walls
  EXPECT_NEAR(pv->height_m(-1e-12), 0.0, 1e-15);
  EXPECT_NEAR(pv->height_m(0.0), -0.05, 1e-15);
  EXPECT_NEAR(pv->height_m(1.0), 0.0, 1e-15);
  auto pc = make_pothole(0.0, 0.05, 1.0, PotholeShape::cosine);
  EXPECT_NEAR(pc->height_m(0.5), -0.05, 1e-15);
  EXPECT_NEAR(pc->slope(0.25), -0.05 * pi, 1e-13);
}

TEST(Profiles, SlopeMatchesFiniteDifferenceOfHeight) {
  const std::vector<std::pair<std::string, ProfilePtr>> profiles = {
      {"trapezoid", make_trapezoid(0.3, 0.054, 0.5, 0.7, 0.5)},
      {"half-sine", make_half_sine(0.3, 0.12, 1.7)},
      {"cosine", make_cosine(0.3, 0.054, 1.7)},
      {"smooth step", make_step(0.3, 0.03, 0.2)},
      {"pothole ramps", make_pothole(0.3, 0.05, 1.0, PotholeShape::ramps, 0.1)},
      {"pothole cosine", make_pothole(0.3, 0.05, 1.0, PotholeShape::cosine)}};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(-0.5, 2.5);
  const double e = 1e-6;
  for (const auto& [name, p] : profiles) {
    auto kinks = p->kinks_m();
    int checked = 0;
    for (int i = 0; i < 500; ++i) {
      const double x = ux(rng);
      bool near_kink = false;
      for (double k : kinks) near_kink |= std::abs(x - k) < 2 * e;
      if (near_kink) continue;
      const double fd = (p->height_m(x + e) - p->height_m(x - e)) / (2 * e);
      EXPECT_NEAR(p->slope(x), fd, 1e-7) << name << " at x = " << x;
      ++checked;
    }
    EXPECT_GT(checked, 450) << name;
  }
}

TEST(Profiles, AreaByQuadratureMatchesClosedForm) {
  const double H = 0.054, L = 1.7;
  EXPECT_NEAR(area(*make_trapezoid(0, H, 0.5, 0.7, 0.5), -1, 3), H * (0.7 + 0.5), 1e-9);
  EXPECT_NEAR(area(*make_half_sine(0, H, L), -1, 3), 2 * H * L / pi, 1e-9);
  EXPECT_NEAR(area(*make_cosine(0, H, L), -1, 3), H * L / 2, 1e-9);
  EXPECT_NEAR(area(*make_pothole(0, 0.05, 1.0, PotholeShape::ramps, 0.1), -1, 3), -0.05 * (1.0 - 0.1), 1e-9);
  EXPECT_NEAR(area(*make_pothole(0, 0.05, 1.0, PotholeShape::cosine), -1, 3), -0.05 * 1.0 / 2, 1e-9);
  EXPECT_NEAR(area(*make_step(0, 0.02, 0.2), -1, 1), 0.02 * (1.0 - 0.1), 1e-9);  // cosine rise: mean H/2
}

TEST(Profiles, BadInputNamesTheItem) {
  EXPECT_EQ(item_of([] { make_half_sine(0, 0.05, 0.0); }), "length_m");  // zero-length obstacle
  EXPECT_EQ(item_of([] { make_cosine(0, 0.05, -1.0); }), "length_m");
  EXPECT_EQ(item_of([] { make_trapezoid(0, 0.05, 0.0, 0.7, 0.5); }), "ramp_up_m");
  EXPECT_EQ(item_of([] { make_trapezoid(0, 0.05, 0.5, -0.1, 0.5); }), "flat_m");
  EXPECT_EQ(item_of([] { make_trapezoid(0, 0.05, 0.5, 0.7, NAN); }), "ramp_down_m");
  EXPECT_EQ(item_of([] { make_trapezoid(0, NAN, 0.5, 0.7, 0.5); }), "height_m");
  EXPECT_EQ(item_of([] { make_half_sine(INFINITY, 0.05, 1.0); }), "x_start_m");
  EXPECT_EQ(item_of([] { make_step(0, 0.0); }), "height_m");
  EXPECT_EQ(item_of([] { make_step(0, 0.05, -0.1); }), "rise_m");
  EXPECT_EQ(item_of([] { make_pothole(0, -0.05, 1.0, PotholeShape::cosine); }), "depth_m");
  EXPECT_EQ(item_of([] { make_pothole(0, 0.05, 0.0, PotholeShape::cosine); }), "length_m");
  EXPECT_EQ(item_of([] { make_pothole(0, 0.05, 1.0, PotholeShape::ramps, 0.6); }), "ramp_m");
}
