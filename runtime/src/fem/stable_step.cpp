// Stable step of explicit central difference (see stable_step.hpp): the Lanczos products for a lumped
// and a consistent mass (fem/largest_eigenvalue.hpp runs the iteration), the Gershgorin bound, the limits.
#include "roadvib/fem/stable_step.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "roadvib/common/error.hpp"
#include "roadvib/fem/mass_solve.hpp"

namespace roadvib::fem {

namespace {
void check_sizes(const SparseMatrix& A, const Eigen::VectorXd& m) {
  if (A.rows() != A.cols() || A.rows() != m.size())
    throw std::invalid_argument("stable step: matrix and mass vector sizes differ");
  for (Eigen::Index i = 0; i < m.size(); ++i)
    if (!(m[i] > 0)) throw InputError("mass_kg", fmt::format("lumped mass of DOF {} must be > 0, got {:g}", i, m[i]));
}
}  // namespace

double gershgorin_bound_mass_scaled(const SparseMatrix& A, const Eigen::VectorXd& mass_kg) {
  check_sizes(A, mass_kg);
  const Eigen::VectorXd s = mass_kg.cwiseSqrt().cwiseInverse();
  Eigen::VectorXd row = Eigen::VectorXd::Zero(A.rows());
  for (int j = 0; j < A.outerSize(); ++j)  // column j of a symmetric matrix = row j
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) row[it.row()] += std::abs(it.value()) * s[it.row()] * s[j];
  return A.rows() ? row.maxCoeff() : 0.0;
}

SpectralEstimate lambda_max_mass_scaled(const SparseMatrix& A, const Eigen::VectorXd& mass_kg,
                                        const SpectralOptions& opt) {
  const double bound = gershgorin_bound_mass_scaled(A, mass_kg);
  const Eigen::Index n = A.rows();
  if (n == 0 || A.nonZeros() == 0 || bound == 0) {
    SpectralEstimate e;
    e.gershgorin_bound = bound;
    e.converged = true;
    return e;
  }
  const Eigen::VectorXd s = mass_kg.cwiseSqrt().cwiseInverse();
  const auto product = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& q_prev, double beta_prev, Eigen::VectorXd& w) {
    w.noalias() = A * q.cwiseProduct(s);  // S q with S = M^-1/2 A M^-1/2
    w = w.cwiseProduct(s) - beta_prev * q_prev;
    return w.dot(q);
  };
  const auto start = start_vector(static_cast<std::size_t>(n), 12345);
  SpectralEstimate e = lanczos_largest(Eigen::Map<const Eigen::VectorXd>(start.data(), n), product,
                                       [](const Eigen::VectorXd& v) { return v.norm(); }, bound, bound, opt);
  e.gershgorin_bound = bound;
  return e;
}

SpectralEstimate lambda_max_generalized(const SparseMatrix& A, ConsistentMassSolver& mass, const SpectralOptions& opt) {
  const SparseMatrix& M = mass.matrix();
  if (A.rows() != A.cols() || A.rows() != M.rows())
    throw std::invalid_argument("stable step: matrix and mass matrix sizes differ");
  const Eigen::Index n = A.rows();
  if (n == 0 || A.nonZeros() == 0) {
    SpectralEstimate e;
    e.converged = true;
    return e;
  }
  Eigen::VectorXd Aq(n), Mv(n);
  // Lanczos on M^-1 A in the M inner product: alpha = q' A q = <M^-1 A q, q>_M.
  const auto product = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& q_prev, double beta_prev, Eigen::VectorXd& w) {
    Aq.noalias() = A * q;
    w.setZero();
    mass.solve(Aq, w);  // w = M^-1 A q
    w -= beta_prev * q_prev;
    return Aq.dot(q);
  };
  const auto m_norm = [&](const Eigen::VectorXd& v) {
    mass.apply(v, Mv);
    return std::sqrt(std::max(0.0, v.dot(Mv)));
  };
  const auto start = start_vector(static_cast<std::size_t>(n), 12345);
  const SpectralEstimate e = lanczos_largest(Eigen::Map<const Eigen::VectorXd>(start.data(), n), product, m_norm,
                                             std::numeric_limits<double>::infinity(), 0.0, opt);
  if (!e.converged)
    throw SolverError(fmt::format("stable step: Lanczos with the consistent mass did not converge in {} steps",
                                  std::min<Eigen::Index>(opt.max_iterations, n)));
  return e;
}

double lagged_damping_limit_s(double omega_max_rad_s, double xi_max) {
  return 2.0 / (omega_max_rad_s * (std::sqrt(1.0 + xi_max * xi_max) + xi_max));
}

StableStep compute_stable_step(const SparseMatrix& K, const SparseMatrix& C, const Eigen::VectorXd& mass_kg,
                               SpectrumMethod method, const SpectralOptions& opt) {
  StableStep st;
  auto lam = [&](const SparseMatrix& A) {
    if (method == SpectrumMethod::gershgorin) return gershgorin_bound_mass_scaled(A, mass_kg);
    const SpectralEstimate e = lambda_max_mass_scaled(A, mass_kg, opt);
    if (!e.converged)  // fall back to the guaranteed bound rather than trust an unconverged estimate
      return e.gershgorin_bound;
    return e.lambda_max;
  };
  const double lk = lam(K);
  if (!(lk > 0)) throw InputError("K", "stiffness matrix has no positive eigenvalue: no stable step");
  st.omega_max_rad_s = std::sqrt(lk);
  if (C.rows() == K.rows() && C.nonZeros() > 0) st.lambda_c_max_1_s = lam(C);
  st.xi_max = st.lambda_c_max_1_s / (2 * st.omega_max_rad_s);
  st.dt_undamped_s = 2.0 / st.omega_max_rad_s;
  st.dt_lagged_s = lagged_damping_limit_s(st.omega_max_rad_s, st.xi_max);
  return st;
}

StableStep compute_stable_step(const SparseMatrix& K, const SparseMatrix& C, ConsistentMassSolver& mass,
                               const SpectralOptions& opt) {
  StableStep st;
  const double lk = lambda_max_generalized(K, mass, opt).lambda_max;
  if (!(lk > 0)) throw InputError("K", "stiffness matrix has no positive eigenvalue: no stable step");
  st.omega_max_rad_s = std::sqrt(lk);
  if (C.rows() == K.rows() && C.nonZeros() > 0) st.lambda_c_max_1_s = lambda_max_generalized(C, mass, opt).lambda_max;
  st.xi_max = st.lambda_c_max_1_s / (2 * st.omega_max_rad_s);
  st.dt_undamped_s = 2.0 / st.omega_max_rad_s;
  st.dt_lagged_s = lagged_damping_limit_s(st.omega_max_rad_s, st.xi_max);
  return st;
}

void require_stable_step(double dt_s, double limit_s, const char* scheme) {
  if (!(dt_s > 0)) throw InputError("--dt-s", fmt::format("time step must be > 0, got {:g} s", dt_s));
  if (dt_s > limit_s)
    throw InputError("--dt-s", fmt::format("explicit step {:.6g} s exceeds the stable limit {:.6g} s of the "
                                           "central difference ({}); use --dt-s <= {:.6g}",
                                           dt_s, limit_s, scheme, limit_s));
}

}  // namespace roadvib::fem
