// Stable step of explicit central difference with a diagonal (lumped) mass: the largest eigenvalue
// of M^-1 K by Lanczos (fem/largest_eigenvalue.hpp: estimate plus residual bound, capped by a Gershgorin
// bound), and the limits
//   undamped:               dt <= 2 / omega_max                               (Belytschko, Liu, Moran,
//   damping velocity lagged: dt <= 2 / omega_max (sqrt(1 + xi^2) - xi)        Nonlinear Finite Elements,
//                                 xi = lambda_max(M^-1 C) / (2 omega_max)      section 6.2)
// For C = beta K, xi = beta omega_max / 2. For a general C the lagged limit is a sufficient bound,
// from lambda_max(M^-1 (dt/2 C + dt^2/4 K)) <= dt/2 lambda_C + dt^2/4 omega_max^2 < 1.
#pragma once

#include <Eigen/Core>

#include "roadvib/fem/largest_eigenvalue.hpp"
#include "roadvib/fem/linear_solver.hpp"

namespace roadvib::fem {

/// Largest eigenvalue of M^-1 A (A symmetric positive semi-definite, M = diag(mass_kg) > 0), by
/// Lanczos on M^-1/2 A M^-1/2 from a fixed pseudo-random start (deterministic).
SpectralEstimate lambda_max_mass_scaled(const SparseMatrix& A, const Eigen::VectorXd& mass_kg,
                                        const SpectralOptions& opt = {});

class ConsistentMassSolver;

/// Largest eigenvalue of M^-1 A for a consistent (non-diagonal) mass M: Lanczos on M^-1 A in the
/// M-inner product (self-adjoint there; the same as Lanczos on M^-1/2 A M^-1/2 with z = M^1/2 q, so the
/// same residual bound holds), one solve with M per step. No Gershgorin bound exists here
/// (gershgorin_bound = 0); throws SolverError when it does not converge.
SpectralEstimate lambda_max_generalized(const SparseMatrix& A, ConsistentMassSolver& mass, const SpectralOptions& opt = {});

/// Gershgorin bound of M^-1/2 A M^-1/2: max_i sum_j |A_ij| / sqrt(m_i m_j) (guaranteed upper bound
/// of lambda_max(M^-1 A); for a mesh it is the node-wise analogue of the element-by-element bound).
double gershgorin_bound_mass_scaled(const SparseMatrix& A, const Eigen::VectorXd& mass_kg);

enum class SpectrumMethod { lanczos, gershgorin };

struct StableStep {
  double omega_max_rad_s = 0;      // sqrt(lambda_max(M^-1 K)) by the chosen method
  double lambda_c_max_1_s = 0;     // lambda_max(M^-1 C) (C without the lumped dashpots)
  double xi_max = 0;               // lambda_c_max / (2 omega_max): damping ratio of the top mode
  double dt_undamped_s = 0;        // 2 / omega_max
  double dt_lagged_s = 0;          // 2 / omega_max (sqrt(1 + xi^2) - xi)
};

/// Stable limits for M u'' + C u' + K u = f with M = diag(mass_kg). Pass an empty C for no damping.
StableStep compute_stable_step(const SparseMatrix& K, const SparseMatrix& C, const Eigen::VectorXd& mass_kg,
                               SpectrumMethod method = SpectrumMethod::lanczos, const SpectralOptions& opt = {});

/// The same limits for a consistent mass M (the solver's matrix), by lambda_max_generalized.
StableStep compute_stable_step(const SparseMatrix& K, const SparseMatrix& C, ConsistentMassSolver& mass,
                               const SpectralOptions& opt = {});

/// 2 / omega (sqrt(1 + xi^2) - xi), written as 2 / (omega (sqrt(1 + xi^2) + xi)) to avoid cancellation.
double lagged_damping_limit_s(double omega_max_rad_s, double xi_max);

/// Throws InputError("--dt-s", ...) naming dt, the limit and the scheme when dt_s > limit_s.
void require_stable_step(double dt_s, double limit_s, const char* scheme);

}  // namespace roadvib::fem
