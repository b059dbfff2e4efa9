// Tandem elliptical cams against closed forms: equal to the point follower on a flat road; on a long
// ramp of slope s the effective height is h + delta (delta from the cam's tangency to the slope, solved
// in closed form) and tan(beta) = s exactly; on an exact step the single-cam height is
// H + g(x_s - x) - b (the cam resting on the corner), averaged over the two cams; the effective road is
// continuous where the road jumps; the 25 mm validity flag; Jacobian by finite differences.
#include <cmath>

#include "roadvib/road/profiles.hpp"
#include "tyre_test_util.hpp"

using namespace roadvib;

namespace {
// Superellipse upper half g(xi) = b (1 - |xi/a|^c)^(1/c), written out independently of the library.
double g_cam(double xi, double a, double b, double c) {
  return b * std::pow(1.0 - std::pow(std::abs(xi) / a, c), 1.0 / c);
}
}  // namespace

TEST(TandemCam, FlatRoadEqualsPointFollower) {
  const auto cam = tyretest::expect_flat_road_equals_point_follower("cam");
  EXPECT_TRUE(cam->warnings().empty());
  EXPECT_NE(cam->describe().find("c_e 1.8"), std::string::npos) << cam->describe();
  EXPECT_NE(cam->describe().find("l_s 0.16 m"), std::string::npos) << cam->describe();  // 0.8 x 0.20 m
}

TEST(TandemCam, LongRampHeightAndSlopeExact) {
  auto p = tyretest::front_tyre();
  const double s = 0.1, a = p.R0_m, b = p.R0_m, c = p.cam_c;
  // tangency of the cam to a line of slope s: g'(xi) = -s  =>  u^c = r^c / (1 + r^c), r = (s a / b)^(1/(c-1))
  const double r = std::pow(s * a / b, 1.0 / (c - 1.0));
  const double u = std::pow(std::pow(r, c) / (1.0 + std::pow(r, c)), 1.0 / c);
  const double delta = s * a * u + g_cam(a * u, a, b, c) - b;
  auto road = road::make_trapezoid(0.0, 1.0, 10.0, 1.0, 10.0);
  auto cam = tyre::make_tyre("cam", p, road, -1.0, 22.0);
  for (double x : {2.0, 5.0, 8.0}) {  // farther than a + l_s/2 from the ramp ends
    const auto f = cam->evaluate(x, road->height_m(x) + p.R0_m - 0.004, 8.33, 0.0);
    EXPECT_NEAR(f.z_road_m, road->height_m(x) + delta, 1e-9) << x;
    EXPECT_NEAR(-f.Fx_N / f.Fz_N, s, 1e-9) << x;  // tan(beta) = s
  }
}

TEST(TandemCam, ExactStepClosedFormAndSmoothing) {
  auto p = tyretest::front_tyre();
  const double a = p.R0_m, b = p.R0_m, c = p.cam_c, H = 0.02, xs = 1.0, ls = 0.8 * p.contact_length_m;
  // single cam on the step: 0 before the reach d0, H + g(d) - b on the corner, H on the upper level
  const double d0 = a * std::pow(1.0 - std::pow(1.0 - H / b, c), 1.0 / c);
  auto wc = [&](double x) {
    const double d = xs - x;
    if (d <= 0) return H;
    if (d >= d0) return 0.0;
    return H + g_cam(d, a, b, c) - b;
  };
  auto road = road::make_step(xs, H);
  auto cam = tyre::make_tyre("cam", p, road, 0.0, 2.0);
  double w_prev = 0, max_jump = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double x = 0.4 + 1e-3 * i;  // 0.4 .. 1.4 m, 1 mm apart
    const auto f = cam->evaluate(x, 0.6, 0, 0);
    const double w = 0.5 * (wc(x + ls / 2) + wc(x - ls / 2));
    EXPECT_NEAR(f.z_road_m, w, 1e-7) << x;
    if (i > 0) {
      max_jump = std::max(max_jump, std::abs(f.z_road_m - w_prev));
      EXPECT_GE(f.z_road_m, w_prev - 1e-9) << "monotone over an upward step, x = " << x;
    }
    w_prev = f.z_road_m;
    const auto fc = cam->evaluate(x, f.z_road_m + p.R0_m - 0.003, 0, 0);  // 3 mm deflection
    const double tanb = (wc(x + ls / 2) - wc(x - ls / 2)) / ls;
    EXPECT_NEAR(-fc.Fx_N / fc.Fz_N, tanb, 1e-5) << x;
  }
  EXPECT_LT(max_jump, 0.1 * H);  // the 20 mm jump of the road becomes a continuous effective road
  EXPECT_TRUE(cam->warnings().empty()) << "20 mm is inside the validated range";
}

TEST(TandemCam, ValidityFlagAbove25mm) {
  auto p = tyretest::front_tyre();
  EXPECT_FALSE(tyre::make_tyre("cam", p, road::make_step(1.0, 0.054), 0.0, 2.0)->warnings().empty());
  // the validation plateau rises 21.6 mm within one 0.20 m contact length: no flag
  EXPECT_TRUE(tyre::make_tyre("cam", p, road::make_trapezoid(1.0, 0.054, 0.5, 0.7, 0.5), 0.0, 4.0)->warnings().empty());
  EXPECT_FALSE(tyre::make_tyre("cam", p, road::make_trapezoid(1.0, 0.054, 0.3, 0.7, 0.3), 0.0, 4.0)->warnings().empty());
}

TEST(TandemCam, JacobianMatchesFiniteDifferences) {
  tyretest::expect_jacobian_on_bump_and_step("cam", 0.02, {0.9, 0.95, 1.02});
}
