// Rolling rigid disc against closed forms: equal to the point follower on a flat road; on an exact step
// of height H < R0 contact starts at x_s - sqrt(R0^2 - (R0 - H)^2) and the centre rides on the corner,
// z_c = H - R0 + sqrt(R0^2 - d^2) (d = x_s - x_w), with the force along the radius through the corner;
// on a long ramp of slope s, z_c = h + R0 (sqrt(1 + s^2) - 1); on a half-sine the envelope is >= the
// road and touches its top; the horizontal force pushes back when climbing; Jacobian by finite differences.
#include <cmath>

#include "roadvib/road/profiles.hpp"
#include "tyre_test_util.hpp"

using namespace roadvib;

TEST(RigidDisc, FlatRoadEqualsPointFollower) { tyretest::expect_flat_road_equals_point_follower("disc"); }

TEST(RigidDisc, ExactStepClosedForm) {
  auto p = tyretest::front_tyre();
  const double R = p.R0_m, H = 0.054, xs = 2.0;
  auto disc = tyre::make_tyre("disc", p, road::make_step(xs, H), 0.0, 4.0);
  const double d0 = std::sqrt(R * R - (R - H) * (R - H));  // horizontal reach at first contact
  const double z = R - 0.005;                              // centre 5 mm below the unloaded height
  // before first contact: the flat road only
  EXPECT_NEAR(disc->evaluate(xs - d0 - 1e-3, z, 8.33, 0).z_road_m, 0.0, 1e-9);
  for (double d : {0.999 * d0, 0.8 * d0, 0.5 * d0, 0.2 * d0, 0.01 * d0}) {
    const double x = xs - d;
    const auto f = disc->evaluate(x, z, 0.0, 0.0);
    const double zc = H - R + std::sqrt(R * R - d * d);
    EXPECT_NEAR(f.z_road_m, zc, 1e-8) << "d = " << d;
    EXPECT_NEAR(f.x_contact_m, xs, 1e-6) << "contact on the corner, d = " << d;
    // force along the radius through the corner: Fx/Fz = -d / sqrt(R^2 - d^2), magnitude K rho
    const double F = p.k_N_m * (zc - (z - R));
    EXPECT_NEAR(f.Fx_N, -F * d / R, 1e-6 * F) << "d = " << d;
    EXPECT_NEAR(f.Fz_N, F * std::sqrt(R * R - d * d) / R, 1e-6 * F) << "d = " << d;
    EXPECT_LT(f.Fx_N, 0.0);  // pushes back while climbing
  }
  EXPECT_NEAR(disc->evaluate(xs + 0.3, z, 8.33, 0).z_road_m, H, 1e-9);  // on the upper level
}

TEST(RigidDisc, LongRampClosedForm) {
  auto p = tyretest::front_tyre();
  const double s = 0.1, R = p.R0_m;
  auto road = road::make_trapezoid(0.0, 1.0, 10.0, 1.0, 10.0);  // ramps of slope 0.1, 10 m long
  auto disc = tyre::make_tyre("disc", p, road, -1.0, 22.0);
  for (double x : {2.0, 5.0, 8.0}) {
    const auto f = disc->evaluate(x, road->height_m(x) + R - 0.004, 8.33, 0.0);
    EXPECT_NEAR(f.z_road_m, road->height_m(x) + R * (std::sqrt(1 + s * s) - 1), 1e-9) << x;
    EXPECT_NEAR(f.Fx_N / f.Fz_N, -s, 1e-9) << x;
    EXPECT_NEAR(f.x_contact_m, x + R * s / std::sqrt(1 + s * s), 1e-6);
  }
  const auto down = disc->evaluate(15.0, road->height_m(15.0) + R - 0.004, 8.33, 0.0);
  EXPECT_NEAR(down.Fx_N / down.Fz_N, s, 1e-9);  // pushes forward going down
}

TEST(RigidDisc, HalfSineEnvelopeAboveRoadAndTouchesTop) {
  auto p = tyretest::front_tyre();
  const double H = 0.054, L = 1.7;  // curvature H pi^2/L^2 = 0.18 1/m < 1/R0: the disc touches the top
  auto road = road::make_half_sine(0.0, H, L);
  auto disc = tyre::make_tyre("disc", p, road, -1.0, 3.0);
  for (int i = 0; i <= 400; ++i) {
    const double x = -1.0 + 4.0 * i / 400;
    const auto f = disc->evaluate(x, 0.6, 0, 0);  // no contact needed for the envelope
    EXPECT_GE(f.z_road_m, road->height_m(x) - 1e-12) << x;
  }
  EXPECT_NEAR(disc->evaluate(L / 2, 0.5, 0, 0).z_road_m, H, 1e-8);
  // climbing side pushes back, descending side pushes forward
  EXPECT_LT(disc->evaluate(0.4, 0.52, 8.33, 0).Fx_N, 0.0);
  EXPECT_GT(disc->evaluate(1.3, 0.52, 8.33, 0).Fx_N, 0.0);
}

TEST(RigidDisc, BridgesAPotholeOnItsEdges) {
  // vertical walls 0.3 m apart, 50 mm deep: the disc rests on both edges in the middle and sinks by
  // R0 - sqrt(R0^2 - (L/2)^2) = 23.0 mm (< depth)
  auto p = tyretest::front_tyre();
  const double R = p.R0_m, L = 0.3;
  auto disc = tyre::make_tyre("disc", p, road::make_pothole(0.0, 0.05, L, road::PotholeShape::ramps, 0.0), -1, 1);
  const double sink = R - std::sqrt(R * R - 0.25 * L * L);
  const auto f = disc->evaluate(0.5 * L, R - sink - 0.004, 8.33, 0.0);
  EXPECT_NEAR(f.z_road_m, -sink, 1e-8);
  // off the middle, the disc hangs on one edge: z_c = sqrt(R^2 - d^2) - R, d the distance to that edge
  for (double x : {0.05, 0.1, 0.2, 0.25}) {
    const double d = std::min(x, L - x);
    EXPECT_NEAR(disc->evaluate(x, 0.6, 0, 0).z_road_m, std::sqrt(R * R - d * d) - R, 1e-8) << x;
  }
}

TEST(RigidDisc, JacobianMatchesFiniteDifferences) {
  tyretest::expect_jacobian_on_bump_and_step("disc", 0.03, {0.9, 0.95, 0.99});
}
