// Undamped free vibration of the shipped 3D models on a flat road (every damping zero, point-follower
// tyres, trapezoidal rule: rho_inf = 1, dt = 1e-4 s, 10 s): the mechanical energy written out by hand
// from the body positions and velocities (hand_models_3d.hpp, exact rotations) is conserved. The start
// is a small perturbation of the static equilibrium in every coordinate, so the motion is nearly linear
// (the trapezoidal rule conserves the energy of a linear system exactly).
#include <gtest/gtest.h>

#include <cstdio>

#include "hand_models_3d.hpp"
#include "roadvib/vehicle/analyses.hpp"
#include "roadvib/vehicle/integrator.hpp"

using namespace roadvib;

class Energy3d : public ::testing::TestWithParam<std::string> {};

TEST_P(Energy3d, UndampedFreeVibrationConservesEnergy) {
  const std::string name = GetParam();
  vehicle::VehicleCase c = test::flat_point_case();
  c.model = name;
  {
    auto probe = models::make_model(name);
    for (const auto& p : probe->parameter_info())
      if (p.unit == "N s/m") c.parameters[std::string(p.name)] = 0.0;
  }
  auto s = test::prepare(c);
  auto hand = test::hand3d::make_hand(name, *s.model);
  auto& sys = *s.pv.system;
  const int n = sys.n_free();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd qe = vehicle::static_equilibrium(sys, 0.0, zero);
  const double E_eq = hand->energy(qe, zero);
  // Perturbation: 1 mm and 2e-4 rad scaled by a pattern of magnitudes and signs, so that every mode moves.
  Eigen::VectorXd dq(n);
  for (int j = 0; j < n; ++j) {
    const double base = s.model->coordinates()[j].unit == "m" ? 1e-3 : 2e-4;
    dq[j] = base * (0.5 + 0.125 * ((3 * j) % 5)) * (j % 2 == 0 ? 1 : -1);
  }
  vehicle::IntegratorOptions o;
  o.dt_s = 1e-4;
  o.rho_inf = 1.0;
  vehicle::Integrator integ(sys, o);
  integ.initialise(0.0, qe + dq, zero);
  const double E0 = hand->energy(integ.q(), integ.qd()), Evib = E0 - E_eq;
  ASSERT_GT(Evib, 0.0);
  double worst = 0;
  while (integ.t() < 10.0 - 1e-9) {
    integ.step();
    worst = std::max(worst, std::abs(hand->energy(integ.q(), integ.qd()) - E0));
    for (const auto* t : sys.tyres()) ASSERT_TRUE(t->last().in_contact) << t->name() << " at t = " << integ.t();
  }
  std::printf("%s: vibration energy %.6f J, worst drift %.3e relative over %ld steps\n", name.c_str(), Evib, worst / Evib,
              integ.steps());
  EXPECT_LT(worst / Evib, 1e-8) << name << ": energy drift relative to the vibration energy " << Evib << " J";
}

INSTANTIATE_TEST_SUITE_P(Models, Energy3d, ::testing::ValuesIn(test::hand3d::models_3d()),
                         [](const auto& tp) { return tp.param; });
