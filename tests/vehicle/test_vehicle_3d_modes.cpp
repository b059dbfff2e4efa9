// Natural frequencies and damping ratios of the shipped 3D models (generated, linearised at the static
// equilibrium on a flat road with the point-follower tyre) against the linear models M, K, C assembled
// by hand from the parameters (hand_models_3d.hpp: rigid-body small-motion kinematics).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <cstdio>

#include "hand_models_3d.hpp"
#include "roadvib/vehicle/analyses.hpp"

using namespace roadvib;

class Modes3d : public ::testing::TestWithParam<std::string> {};

TEST_P(Modes3d, MatchHandDerivedLinearModel) {
  const std::string name = GetParam();
  vehicle::VehicleCase c = test::flat_point_case();
  c.model = name;
  auto s = test::prepare(c);
  auto hand = test::hand3d::make_hand(name, *s.model);
  const int n = s.model->n_free();
  const auto names = hand->coordinates();
  ASSERT_EQ(static_cast<int>(names.size()), n);
  for (int j = 0; j < n; ++j) ASSERT_EQ(s.model->coordinates()[j].name, names[j]) << "free coordinate " << j;

  const auto H = hand->linear();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(H.K, H.M);
  std::vector<double> f_hand;
  for (int i = 0; i < n; ++i) f_hand.push_back(std::sqrt(ges.eigenvalues()[i]) / (2 * M_PI));
  std::sort(f_hand.begin(), f_hand.end());
  // Damped poles of the hand model (first-order form), upper half plane.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -H.M.inverse() * H.K;
  A.bottomRightCorner(n, n) = -H.M.inverse() * H.C;
  Eigen::EigenSolver<Eigen::MatrixXd> es(A);
  std::vector<std::complex<double>> poles;
  for (int i = 0; i < 2 * n; ++i)
    if (es.eigenvalues()[i].imag() >= 0) poles.push_back(es.eigenvalues()[i]);

  auto& sys = *s.pv.system;
  const Eigen::VectorXd qe = vehicle::static_equilibrium(sys, 0.0, Eigen::VectorXd::Zero(n));
  const auto lin = vehicle::linearise(sys, 0.0, qe);
  ASSERT_EQ(static_cast<int>(lin.modes.size()), n);
  // Each reported mode's pole against the hand pole whose modulus is nearest its undamped circular
  // frequency (the pairing the report uses), each hand pole used once.
  std::vector<bool> used(poles.size(), false);
  for (int i = 0; i < n; ++i) {
    const auto& md = lin.modes[i];
    EXPECT_NEAR(md.f_undamped_hz, f_hand[i], 1e-3 * f_hand[i]) << name << " mode " << i << " (" << md.dominant << ")";
    int best = -1;
    for (std::size_t k = 0; k < poles.size(); ++k)
      if (!used[k] && (best < 0 || std::abs(std::abs(poles[k]) - 2 * M_PI * f_hand[i]) <
                                       std::abs(std::abs(poles[best]) - 2 * M_PI * f_hand[i])))
        best = static_cast<int>(k);
    ASSERT_GE(best, 0);
    used[best] = true;
    const double fd = std::abs(poles[best].imag()) / (2 * M_PI), zeta = -poles[best].real() / std::abs(poles[best]);
    std::printf("%s mode %d: %.4f Hz undamped (hand %.4f), %.4f Hz damped (hand %.4f), zeta %.4f (hand %.4f), %s\n",
                name.c_str(), i, md.f_undamped_hz, f_hand[i], md.f_damped_hz, fd, md.damping_ratio, zeta,
                md.dominant.c_str());
    EXPECT_NEAR(md.f_damped_hz, fd, 1e-3 * std::max(fd, md.f_undamped_hz)) << name << " mode " << i;
    EXPECT_NEAR(md.damping_ratio, zeta, 1e-3 * zeta) << name << " mode " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, Modes3d, ::testing::ValuesIn(test::hand3d::models_3d()),
                         [](const auto& tp) { return tp.param; });
