// Point follower: static deflection (closed form), Fz >= 0 in every state, lift-off, the damping term
// on a slope, Jacobian entries against finite differences.
#include <random>

#include "roadvib/road/profiles.hpp"
#include "tyre_test_util.hpp"

using namespace roadvib;

TEST(PointFollower, StaticDeflection) {
  const auto p = tyretest::front_tyre();
  auto t = tyre::make_tyre("point", p, road::make_flat(), -10, 10);
  const double W = 46.6e3;  // front axle static load of the validation truck
  const auto f = t->evaluate(3.0, p.R0_m - W / p.k_N_m, 8.33, 0.0);
  EXPECT_TRUE(f.in_contact);
  EXPECT_NEAR(f.Fz_N, W, 1e-9 * W);
  EXPECT_EQ(f.Fx_N, 0.0);
  EXPECT_NEAR(f.deflection_m, W / p.k_N_m, 1e-15);
  EXPECT_EQ(f.dF_dpos[1][1], -p.k_N_m);
  EXPECT_EQ(f.dF_dvel[1][1], -p.c_N_s_m);
}

TEST(PointFollower, NeverPullsAndLiftsOff) {
  const auto p = tyretest::front_tyre();
  auto road = road::make_half_sine(0.0, 0.054, 1.7);
  auto t = tyre::make_tyre("point", p, road, -10, 10);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> ux(-0.5, 2.2), uz(0.40, 0.60), uv(-5.0, 5.0);
  int pulled = 0, lifted = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = ux(rng), z = uz(rng), vz = uv(rng), vx = 8.33;
    const auto f = t->evaluate(x, z, vx, vz);
    ASSERT_GE(f.Fz_N, 0.0);
    const double rho = road->height_m(x) - (z - p.R0_m);
    const double F = p.k_N_m * rho + p.c_N_s_m * (road->slope(x) * vx - vz);
    if (rho > 0 && F <= 0) ++pulled;  // damping would pull: clamped
    if (rho <= 0) ++lifted;
    if (rho > 0 && F > 0)
      EXPECT_NEAR(f.Fz_N, F, 1e-9 * std::abs(F) + 1e-9);
    else
      EXPECT_TRUE(!f.in_contact && f.Fz_N == 0.0 && f.dF_dpos[1][1] == 0.0);
  }
  EXPECT_GT(pulled, 100);  // the sample exercises the clamp ...
  EXPECT_GT(lifted, 100);  // ... and lift-off
}

TEST(PointFollower, JacobianMatchesFiniteDifferences) {
  const auto p = tyretest::front_tyre();
  auto t = tyre::make_tyre("point", p, road::make_cosine(0.0, 0.054, 1.7), -10, 10);
  for (double x : {0.2, 0.6, 1.1, 1.5})
    tyretest::expect_jacobian_matches_fd(*t, x, 0.49, 8.33, 0.3, 1e-5, "x = " + std::to_string(x));
}
