// Static loads of the shipped 3D models on a flat road: every tyre's vertical force at the static
// equilibrium equals the hand moment balance (hand_models_3d.hpp: axle loads about the front axle, left =
// right by the lateral symmetry, the tandem split by the balance beams' equal arms).
// With the default data the tyres deflect unequally and the body settles pitched by about 1e-3 rad: the
// spring lines then tilt at second order (mount x = X cos theta), which moves the loads by a few 1e-8
// relative; the brief's 1e-6 bounds that. With tyre stiffnesses proportional to the hand loads every tyre
// deflects the same, the equilibrium is level and the balance holds to the equilibrium solver's residual
// (1e-11 of the largest generalized force, i.e. up to about 1e-10 of the smallest wheel load).
#include <gtest/gtest.h>

#include <cstdio>

#include "hand_models_3d.hpp"
#include "roadvib/vehicle/analyses.hpp"

using namespace roadvib;

namespace {

void check_static_loads(const std::string& name, const char* tyre, bool level, double tol) {
  vehicle::VehicleCase c = test::flat_point_case();
  c.model = name;
  c.tyre = tyre;
  if (level) {
    // Axle i's tyres (k_tyre{i}_per_side_N_m) stiffened in proportion to their hand load.
    auto probe = models::make_model(name);
    const auto F = test::hand3d::make_hand(name, *probe)->static_wheel_loads_N();
    const double k_ref = test::param(*probe, "k_tyre1_per_side_N_m");
    for (std::size_t i = 1; 2 * i < F.size(); ++i)
      c.parameters["k_tyre" + std::to_string(i + 1) + "_per_side_N_m"] = k_ref * F[2 * i] / F[0];
  }
  auto s = test::prepare(c);
  auto hand = test::hand3d::make_hand(name, *s.model);
  const auto F = hand->static_wheel_loads_N();
  auto& sys = *s.pv.system;
  ASSERT_EQ(sys.tyres().size(), F.size());
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(sys.n_free());
  const Eigen::VectorXd qe = vehicle::static_equilibrium(sys, 0.0, z);
  sys.set_state(0.0, qe, z, z);
  vehicle::Evaluation ev;
  sys.evaluate(false, ev);
  const double weight = hand->total_mass_kg() * test::param(*s.model, "g_m_s2");
  double total = 0;
  for (std::size_t i = 0; i < F.size(); ++i) {
    const double Fi = sys.tyres()[i]->last().Fz_N;
    std::printf("%s %s%s tyre %zu (%s): %.3f N, hand %.3f N, relative %.2e\n", name.c_str(), tyre,
                level ? " level" : "", i + 1, sys.tyres()[i]->name().c_str(), Fi, F[i], (Fi - F[i]) / F[i]);
    EXPECT_NEAR(Fi, F[i], tol * F[i]) << sys.tyres()[i]->name();
    total += Fi;
  }
  // Vertical balance holds at any pitch, to the solver residual.
  EXPECT_NEAR(total, weight, 1e-10 * weight) << "the tyres carry the whole weight";
  std::printf("%s: equilibrium pitch %.3e rad\n", name.c_str(), qe[s.model->coordinate_index("theta_body_rad")]);
}

}  // namespace

class Static3d : public ::testing::TestWithParam<std::tuple<std::string, const char*>> {};

TEST_P(Static3d, WheelLoadsEqualMomentBalance) {
  check_static_loads(std::get<0>(GetParam()), std::get<1>(GetParam()), false, 1e-6);
}

TEST_P(Static3d, LevelEquilibriumWheelLoadsEqualMomentBalanceToSolverResidual) {
  check_static_loads(std::get<0>(GetParam()), std::get<1>(GetParam()), true, 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Models, Static3d,
                         ::testing::Combine(::testing::ValuesIn(test::hand3d::models_3d()), ::testing::Values("point", "disc")),
                         [](const auto& tp) { return std::get<0>(tp.param) + "_" + std::get<1>(tp.param); });
