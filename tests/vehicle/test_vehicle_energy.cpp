// Undamped free vibration of the generated truck on a flat road (all dampings zero, point-follower
// tyres): the mechanical energy, written out by hand here from the body motions, is conserved by the
// trapezoidal (rho_inf = 1) integrator; drift below 1e-6 of the vibration energy over 10 s.
#include <gtest/gtest.h>

#include <cstdio>

#include "roadvib/vehicle/analyses.hpp"
#include "roadvib/vehicle/integrator.hpp"
#include "vehicle_test_util.hpp"

using namespace roadvib;

TEST(FreeVibration, UndampedTruckConservesEnergy) {
  vehicle::VehicleCase c = test::flat_point_case();
  for (const char* n : {"c_susp1_N_s_m", "c_susp2_N_s_m", "c_tyre1_N_s_m", "c_tyre2_N_s_m"}) c.parameters[n] = 0.0;
  auto s = test::prepare(c);
  auto P = [&](const char* n) { return test::param(*s.model, n); };
  const double mb = P("m_body_kg"), Ib = P("I_pitch_kg_m2"), m1 = P("m_axle1_kg"), m2 = P("m_axle2_kg"), g = P("g_m_s2");
  const double a = P("cg_behind_front_m"), L = P("wheelbase_m"), b = L - a, h = P("cg_height_m");
  const double k1 = P("k_susp1_N_m"), k2 = P("k_susp2_N_m"), kt1 = P("k_tyre1_N_m"), kt2 = P("k_tyre2_N_m");
  const double l01 = P("l_susp1_m"), l02 = P("l_susp2_m");
  // Energy of the vertical-plane motion (the constant forward kinetic energy left out).
  auto energy = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    const double zb = q[0], th = q[1], z1 = q[2], z2 = q[3];
    const double T = 0.5 * (mb * qd[0] * qd[0] + Ib * qd[1] * qd[1] + m1 * qd[2] * qd[2] + m2 * qd[3] * qd[3]);
    const double l1 = std::hypot(a * (std::cos(th) - 1), h + zb - a * std::sin(th) - z1);
    const double l2 = std::hypot(b * (1 - std::cos(th)), h + zb + b * std::sin(th) - z2);
    const double V = 0.5 * k1 * (l1 - l01) * (l1 - l01) + 0.5 * k2 * (l2 - l02) * (l2 - l02) + 0.5 * kt1 * z1 * z1 +
                     0.5 * kt2 * z2 * z2 + g * (mb * zb + m1 * z1 + m2 * z2);
    return T + V;
  };
  auto& sys = *s.pv.system;
  Eigen::VectorXd qe = vehicle::static_equilibrium(sys, 0.0, Eigen::VectorXd::Zero(4));
  const double E_eq = energy(qe, Eigen::VectorXd::Zero(4));
  Eigen::VectorXd q0 = qe + Eigen::Vector4d(0.02, 0.004, -0.003, 0.002);
  vehicle::IntegratorOptions o;
  o.dt_s = 1e-3;
  o.rho_inf = 1.0;
  vehicle::Integrator integ(sys, o);
  integ.initialise(0.0, q0, Eigen::VectorXd::Zero(4));
  const double E0 = energy(integ.q(), integ.qd()), Evib = E0 - E_eq;
  ASSERT_GT(Evib, 10.0);
  double worst = 0;
  while (integ.t() < 10.0 - 1e-9) {
    integ.step();
    worst = std::max(worst, std::abs(energy(integ.q(), integ.qd()) - E0));
    ASSERT_TRUE(sys.tyres()[0]->last().in_contact && sys.tyres()[1]->last().in_contact);
  }
  std::printf("vibration energy %.3f J, worst drift %.3e relative over %ld steps\n", Evib, worst / Evib, integ.steps());
  EXPECT_LT(worst / Evib, 1e-6) << "energy drift relative to the vibration energy " << Evib << " J";
}
