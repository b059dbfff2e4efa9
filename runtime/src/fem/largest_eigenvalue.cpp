// Lanczos and power iteration for the largest eigenvalue (see largest_eigenvalue.hpp).
#include "roadvib/fem/largest_eigenvalue.hpp"

#include "roadvib/common/interrupt.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

namespace roadvib::fem {

std::vector<double> start_vector(std::size_t n, unsigned seed, const std::vector<std::uint8_t>* zero) {
  std::vector<double> x(n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) x[i] = zero && (*zero)[i] ? 0.0 : uni(rng);
  return x;
}

namespace {

/// The top Ritz pair of the k x k Lanczos tridiagonal (alpha, beta): e gets the Ritz value, the bound
/// theta + |b s_k| (capped), the iteration count; true when converged (or on breakdown).
bool ritz_check(const std::vector<double>& alpha, const std::vector<double>& beta, double b, bool breakdown, double cap,
                const SpectralOptions& opt, SpectralEstimate& e) {
  const auto k = static_cast<Eigen::Index>(alpha.size());
  const Eigen::VectorXd diag = Eigen::Map<const Eigen::VectorXd>(alpha.data(), k);
  const Eigen::VectorXd sub = Eigen::Map<const Eigen::VectorXd>(beta.data(), k - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
  es.computeFromTridiagonal(diag, sub, Eigen::ComputeEigenvectors);
  const double theta = es.eigenvalues()[k - 1];
  const double resid = breakdown ? 0.0 : std::abs(b * es.eigenvectors()(k - 1, k - 1));
  e.ritz_value = theta;
  e.lambda_max = std::min(theta + resid, cap);
  e.iterations = static_cast<int>(k);
  e.converged = breakdown || resid <= opt.rel_tol * theta;
  return e.converged;
}

}  // namespace

SpectralEstimate lanczos_largest(Eigen::VectorXd q, const LanczosProduct& product, const LanczosNorm& norm, double cap,
                                 double breakdown_scale, const SpectralOptions& opt) {
  SpectralEstimate e;
  const Eigen::Index n = q.size();
  q /= norm(q);
  Eigen::VectorXd q_prev = Eigen::VectorXd::Zero(n), w = Eigen::VectorXd::Zero(n);
  std::vector<double> alpha, beta;
  double beta_prev = 0, a_max = 0;
  const int m_max = static_cast<int>(std::min<Eigen::Index>(opt.max_iterations, n));
  for (int j = 0; j < m_max; ++j) {
    throw_if_interrupted();
    const double a = product(q, q_prev, beta_prev, w);
    w -= a * q;
    const double b = norm(w);
    alpha.push_back(a);
    beta.push_back(b);
    const int k = j + 1;
    a_max = std::max(a_max, std::abs(a));
    const bool breakdown = b <= 1e-13 * (breakdown_scale > 0 ? breakdown_scale : a_max);
    if ((k % 5 == 0 || breakdown || k == m_max) && ritz_check(alpha, beta, b, breakdown, cap, opt, e)) break;
    q_prev = q;
    q = w / b;
    beta_prev = b;
  }
  return e;
}

double power_iteration_largest(std::vector<double> x, int iterations, const PowerProduct& product,
                               const std::vector<double>& w, const InnerProduct& dot) {
  const std::size_t n = x.size();
  const bool weighted = !w.empty();
  std::vector<double> y(n);
  double lambda = 0;
  for (int it = 0; it < iterations; ++it) {
    throw_if_interrupted();  // long before a run's first step: SIGINT and SIGTERM are heard here too
    double nx = 0;
    if (dot)
      nx = dot(x, x);
    else
      for (std::size_t i = 0; i < n; ++i) nx += weighted ? w[i] * x[i] * x[i] : x[i] * x[i];
    nx = std::sqrt(nx);
    if (nx == 0) return 0;
    for (std::size_t i = 0; i < n; ++i) x[i] /= nx;
    product(x, y);
    double rq = 0;
    if (dot)
      rq = dot(y, x);
    else
      for (std::size_t i = 0; i < n; ++i) rq += weighted ? w[i] * y[i] * x[i] : y[i] * x[i];
    lambda = rq;
    std::swap(x, y);
  }
  return lambda;
}

}  // namespace roadvib::fem
