// The two largest-eigenvalue estimators over an operator callback, on a fixed-fixed chain with masses m_i
// (M^-1 K through the symmetric M^-1/2 K M^-1/2, and in the M inner product): Lanczos converges to the
// dense eigensolver's value from above within rel_tol; the power iteration approaches it from below and
// gives the same Rayleigh quotient in both inner products; the start vector is reproducible and zero where
// masked.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "roadvib/fem/largest_eigenvalue.hpp"

#include "chain_matrix.hpp"

using namespace roadvib::fem;

namespace {

constexpr int kN = 60;

Eigen::VectorXd masses() {
  Eigen::VectorXd m(kN);
  for (int i = 0; i < kN; ++i) m[i] = 1.0 + 0.5 * std::sin(0.7 * i);
  return m;
}

double dense_lambda_max(const SparseMatrix& K, const Eigen::VectorXd& m) {
  const Eigen::VectorXd s = m.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd S = s.asDiagonal() * Eigen::MatrixXd(K) * s.asDiagonal();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S).eigenvalues().maxCoeff();
}

}  // namespace

TEST(LargestEigenvalue, LanczosConvergesFromAbove) {
  const SparseMatrix K = test::fixed_chain_stiffness(kN, 1e4);
  const Eigen::VectorXd m = masses(), s = m.cwiseSqrt().cwiseInverse();
  const auto product = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& q_prev, double beta_prev, Eigen::VectorXd& w) {
    w = s.cwiseProduct(K * s.cwiseProduct(q)) - beta_prev * q_prev;
    return w.dot(q);
  };
  const auto start = start_vector(kN, 7);
  const SpectralOptions opt;
  const SpectralEstimate e = lanczos_largest(Eigen::Map<const Eigen::VectorXd>(start.data(), kN), product,
                                             [](const Eigen::VectorXd& v) { return v.norm(); }, 1e300, 0.0, opt);
  const double exact = dense_lambda_max(K, m);
  EXPECT_TRUE(e.converged);
  EXPECT_LE(e.ritz_value, exact * (1 + 1e-12));
  EXPECT_GE(e.lambda_max, exact * (1 - 1e-12));
  EXPECT_LE(e.lambda_max, exact * (1 + opt.rel_tol));
}

TEST(LargestEigenvalue, PowerIterationFromBelowInEitherInnerProduct) {
  const SparseMatrix K = test::fixed_chain_stiffness(kN, 1e4);
  const Eigen::VectorXd m = masses();
  const double exact = dense_lambda_max(K, m);
  const auto x0 = start_vector(kN, 12345);
  // Symmetric form S = M^-1/2 K M^-1/2, Euclidean inner product.
  const double sym = power_iteration_largest(x0, 2000, [&](const std::vector<double>& x, std::vector<double>& y) {
    Eigen::VectorXd z(kN);
    for (int i = 0; i < kN; ++i) z[i] = x[std::size_t(i)] / std::sqrt(m[i]);
    const Eigen::VectorXd kz = K * z;
    for (int i = 0; i < kN; ++i) y[std::size_t(i)] = kz[i] / std::sqrt(m[i]);
  });
  // M^-1 K in the M inner product, from the start vector mapped accordingly (x = M^-1/2 x0).
  std::vector<double> x1(kN), w(kN);
  for (int i = 0; i < kN; ++i) x1[std::size_t(i)] = x0[std::size_t(i)] / std::sqrt(m[i]), w[std::size_t(i)] = m[i];
  const double gen = power_iteration_largest(x1, 2000, [&](const std::vector<double>& x, std::vector<double>& y) {
    const Eigen::VectorXd kx = K * Eigen::Map<const Eigen::VectorXd>(x.data(), kN);
    for (int i = 0; i < kN; ++i) y[std::size_t(i)] = kx[i] / m[i];
  }, w);
  EXPECT_LE(sym, exact * (1 + 1e-12));
  EXPECT_GT(sym, 0.99 * exact);
  EXPECT_NEAR(gen, sym, 1e-9 * exact);
}

TEST(LargestEigenvalue, StartVectorIsReproducibleAndMasked) {
  const std::vector<std::uint8_t> mask{0, 1, 0, 1};
  const auto a = start_vector(4, 3, &mask), b = start_vector(4, 3, &mask), c = start_vector(2, 3);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a[1], 0);
  EXPECT_EQ(a[3], 0);
  EXPECT_EQ(a[0], c[0]);  // no number is drawn for a masked entry
  EXPECT_EQ(a[2], c[1]);
  for (double v : c) EXPECT_LE(std::abs(v), 1.0);
}
