// truck_3d against truck_2d over the default full-width obstacle (the validation trapezoid): in
// symmetric motion the 3D truck is the planar one with each side carrying half, so each of its wheels
// must carry half the planar axle's tyre force at every step, the body must move as the planar body and
// the roll angles stay zero. Both runs step the integrator themselves from their static equilibria.
#include <gtest/gtest.h>

#include <cstdio>

#include "roadvib/vehicle/analyses.hpp"
#include "roadvib/vehicle/integrator.hpp"
#include "vehicle_test_util.hpp"

using namespace roadvib;

class Truck3dVs2d : public ::testing::TestWithParam<const char*> {};

TEST_P(Truck3dVs2d, EachWheelCarriesHalfThePlanarAxleForce) {
  vehicle::VehicleCase c;
  c.tyre = GetParam();
  c.progress = false;
  c.model = "truck_2d";
  auto s2 = test::prepare(c);
  c.model = "truck_3d";
  auto s3 = test::prepare(c);
  auto& sys2 = *s2.pv.system;
  auto& sys3 = *s3.pv.system;
  ASSERT_EQ(sys2.tyres().size(), 2u);
  ASSERT_EQ(sys3.tyres().size(), 4u);
  ASSERT_DOUBLE_EQ(s2.pv.run.duration_s, s3.pv.run.duration_s);
  const auto& m3 = *s3.model;
  const int iz = m3.coordinate_index("z_body_m"), ith = m3.coordinate_index("theta_body_rad");
  const int roll[3] = {m3.coordinate_index("phi_body_rad"), m3.coordinate_index("phi_axle1_rad"),
                       m3.coordinate_index("phi_axle2_rad")};
  const int iz1 = m3.coordinate_index("z_axle1_m"), iz2 = m3.coordinate_index("z_axle2_m");

  vehicle::Integrator i2(sys2, s2.pv.run.integrator), i3(sys3, s3.pv.run.integrator);
  const Eigen::VectorXd q2 = vehicle::static_equilibrium(sys2, 0.0, Eigen::VectorXd::Zero(sys2.n_free()));
  const Eigen::VectorXd q3 = vehicle::static_equilibrium(sys3, 0.0, Eigen::VectorXd::Zero(sys3.n_free()));
  i2.initialise(0.0, q2, Eigen::VectorXd::Zero(sys2.n_free()));
  i3.initialise(0.0, q3, Eigen::VectorXd::Zero(sys3.n_free()));
  const double Fs[2] = {sys2.tyres()[0]->last().Fz_N, sys2.tyres()[1]->last().Fz_N};
  double worst_wheel = 0, worst_sum = 0, worst_q = 0, worst_roll = 0, peak_dyn = 0;
  const long n = std::lround(s2.pv.run.duration_s / s2.pv.run.integrator.dt_s);
  for (long k = 0; k <= n; ++k) {
    if (k > 0) {
      i2.step();
      i3.step();
    }
    for (int a = 0; a < 2; ++a) {
      const double F2 = sys2.tyres()[a]->last().Fz_N;
      const double Fl = sys3.tyres()[2 * a]->last().Fz_N, Fr = sys3.tyres()[2 * a + 1]->last().Fz_N;
      worst_wheel = std::max({worst_wheel, std::abs(Fl - F2 / 2) / (Fs[a] / 2), std::abs(Fr - F2 / 2) / (Fs[a] / 2)});
      worst_sum = std::max(worst_sum, std::abs(Fl + Fr - F2) / Fs[a]);
      peak_dyn = std::max(peak_dyn, std::abs(F2 - Fs[a]) / Fs[a]);
    }
    // Planar coordinates: z_body, theta, z_axle1, z_axle2.
    worst_q = std::max({worst_q, std::abs(i3.q()[iz] - i2.q()[0]), std::abs(i3.q()[ith] - i2.q()[1]),
                        std::abs(i3.q()[iz1] - i2.q()[2]), std::abs(i3.q()[iz2] - i2.q()[3])});
    for (int r : roll) worst_roll = std::max(worst_roll, std::abs(i3.q()[r]));
  }
  std::printf("%s tyre, %ld steps: peak dynamic force %.3f x static; worst wheel deviation %.2e, axle sum %.2e "
              "(relative to the static loads); coordinates %.2e m or rad; roll %.2e rad\n",
              GetParam(), n, peak_dyn, worst_wheel, worst_sum, worst_q, worst_roll);
  EXPECT_GT(peak_dyn, 0.1) << "the obstacle must excite the truck";
  EXPECT_LT(worst_wheel, 1e-9);
  EXPECT_LT(worst_sum, 1e-9);
  EXPECT_LT(worst_q, 1e-10);
  EXPECT_LT(worst_roll, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Tyres, Truck3dVs2d, ::testing::Values("point", "disc"));
