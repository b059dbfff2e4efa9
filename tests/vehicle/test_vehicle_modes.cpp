// Natural frequencies and damping ratios of the linearised generated truck against the eigenvalues
// of a 4-DOF linear half-truck written out by hand here (bounce z, pitch theta nose-down positive,
// axle hops z1, z2; front mount moves by z - a theta, rear by z + b theta).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>

#include "roadvib/vehicle/analyses.hpp"
#include "vehicle_test_util.hpp"

using namespace roadvib;

TEST(Linearisation, TruckModesMatchHandWritten4DofModel) {
  vehicle::VehicleCase c = test::flat_point_case();
  auto s = test::prepare(c);
  const auto& m = *s.model;
  auto P = [&](const char* n) { return test::param(m, n); };
  const double a = P("cg_behind_front_m"), b = P("wheelbase_m") - a;
  const double k1 = P("k_susp1_N_m"), k2 = P("k_susp2_N_m"), c1 = P("c_susp1_N_s_m"), c2 = P("c_susp2_N_s_m");
  const double kt1 = P("k_tyre1_N_m"), kt2 = P("k_tyre2_N_m"), ct1 = P("c_tyre1_N_s_m"), ct2 = P("c_tyre2_N_s_m");

  // Hand model: V = k1/2 (z - a th - z1)^2 + k2/2 (z + b th - z2)^2 + kt1/2 z1^2 + kt2/2 z2^2.
  Eigen::Matrix4d M = Eigen::Vector4d(P("m_body_kg"), P("I_pitch_kg_m2"), P("m_axle1_kg"), P("m_axle2_kg")).asDiagonal();
  auto stiff = [&](double s1, double s2, double t1, double t2) {
    Eigen::Matrix4d K;
    K << s1 + s2, -a * s1 + b * s2, -s1, -s2,
        -a * s1 + b * s2, a * a * s1 + b * b * s2, a * s1, -b * s2,
        -s1, a * s1, s1 + t1, 0,
        -s2, -b * s2, 0, s2 + t2;
    return K;
  };
  const Eigen::Matrix4d K = stiff(k1, k2, kt1, kt2), C = stiff(c1, c2, ct1, ct2);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix4d> ges(K, M);
  std::vector<double> f_hand;
  for (int i = 0; i < 4; ++i) f_hand.push_back(std::sqrt(ges.eigenvalues()[i]) / (2 * M_PI));
  std::sort(f_hand.begin(), f_hand.end());
  // Damped poles of the hand model.
  Eigen::Matrix<double, 8, 8> A = Eigen::Matrix<double, 8, 8>::Zero();
  A.topRightCorner<4, 4>().setIdentity();
  A.bottomLeftCorner<4, 4>() = -M.inverse() * K;
  A.bottomRightCorner<4, 4>() = -M.inverse() * C;
  Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>> es(A);
  std::vector<std::complex<double>> poles;
  for (int i = 0; i < 8; ++i)
    if (es.eigenvalues()[i].imag() > 0) poles.push_back(es.eigenvalues()[i]);
  std::sort(poles.begin(), poles.end(), [](auto x, auto y) { return std::abs(x) < std::abs(y); });
  ASSERT_EQ(poles.size(), 4u) << "all four hand-model modes are underdamped";

  auto r = vehicle::run_vehicle(*s.pv.system, [&] { auto o = s.pv.run; o.duration_s = 0.01; return o; }());
  auto lin = vehicle::linearise(*s.pv.system, 0.0, r.q_static);
  ASSERT_EQ(lin.modes.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(lin.modes[i].f_undamped_hz, f_hand[i], 1e-3 * f_hand[i]) << "mode " << i;
    const double fd = poles[i].imag() / (2 * M_PI), zeta = -poles[i].real() / std::abs(poles[i]);
    EXPECT_NEAR(lin.modes[i].f_damped_hz, fd, 1e-3 * fd) << "mode " << i;
    EXPECT_NEAR(lin.modes[i].damping_ratio, zeta, 1e-3 * zeta) << "mode " << i;
  }
  // Validation-case.md's derived figures: axle hops about 9.9 and 10.8 Hz, body modes 1.2 to 1.5 Hz.
  EXPECT_NEAR(lin.modes[2].f_undamped_hz, 9.9, 0.3);
  EXPECT_NEAR(lin.modes[3].f_undamped_hz, 10.8, 0.3);
}
