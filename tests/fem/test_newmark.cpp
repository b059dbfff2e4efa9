// Newmark average acceleration with CHOLMOD: (1) an undamped fixed-fixed chain of masses and springs
// conserves its energy (the scheme conserves the discrete energy of a linear system exactly); (2) a
// damped oscillator under a step load against its closed-form response, with second-order convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "roadvib/fem/newmark.hpp"

#include "chain_matrix.hpp"

using namespace roadvib::fem;

namespace {
SparseMatrix diag(int n, double v) {
  SparseMatrix D(n, n);
  D.setIdentity();
  return D * v;
}
SparseMatrix chain(int n, double k) { return test::fixed_chain_stiffness(n, k); }
}  // namespace

TEST(Newmark, UndampedChainConservesEnergy) {
  const int n = 200;
  SparseMatrix K = chain(n, 1e6), M = diag(n, 2.0), C(n, n);
  NewmarkAverageAcceleration nm(K, C, M, 1e-4);
  Eigen::VectorXd u0(n), v0 = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) u0[i] = std::sin(M_PI * (i + 1) / (n + 1)) * 1e-3 + ((i == n / 3) ? 1e-3 : 0.0);
  nm.initialise(u0, v0, Eigen::VectorXd::Zero(n));
  auto E = [&] { return 0.5 * nm.v().dot(M * nm.v()) + 0.5 * nm.u().dot(K * nm.u()); };
  const double E0 = E();
  double worst = 0;
  for (int s = 0; s < 5000; ++s) {
    nm.step(Eigen::VectorXd::Zero(n));
    worst = std::max(worst, std::abs(E() - E0) / E0);
  }
  std::printf("energy drift %.3e over 5000 steps; factor nonzeros %ld\n", worst, nm.solver().stats().factor_nonzeros);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(nm.solver().stats().factor_nonzeros, n - 1);
}

TEST(Newmark, DampedOscillatorStepResponseConvergesAtSecondOrder) {
  const double m = 10, k = 4e3, c = 20, F = 100;  // omega = 20 rad/s, zeta = 0.05
  const double w = std::sqrt(k / m), z = c / (2 * std::sqrt(k * m)), wd = w * std::sqrt(1 - z * z);
  auto exact = [&](double t) {
    return F / k * (1 - std::exp(-z * w * t) * (std::cos(wd * t) + z / std::sqrt(1 - z * z) * std::sin(wd * t)));
  };
  double prev = 0;
  for (double dt : {4e-3, 2e-3, 1e-3}) {
    SparseMatrix K = diag(1, k), C = diag(1, c), M = diag(1, m);
    NewmarkAverageAcceleration nm(K, C, M, dt);
    nm.initialise(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, F));
    double err = 0;
    const int N = static_cast<int>(std::lround(2.0 / dt));
    for (int s = 1; s <= N; ++s) {
      nm.step(Eigen::VectorXd::Constant(1, F));
      err = std::max(err, std::abs(nm.u()[0] - exact(s * dt)));
    }
    std::printf("dt %.0e: max error %.3e of the static deflection %.3e\n", dt, err, F / k);
    // Bound from the period elongation (omega dt)^2 / 12 accumulated over the 2 s.
    EXPECT_LT(err, std::pow(w * dt, 2) / 12 * w * 2.0 * F / k);
    if (prev > 0) {
      EXPECT_NEAR(prev / err, 4.0, 0.4) << "second order";
    }
    prev = err;
  }
}
