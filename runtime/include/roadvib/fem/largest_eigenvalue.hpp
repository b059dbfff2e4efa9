// The largest eigenvalue of M^-1 A, which sets the stable step of explicit schemes, over an operator
// callback (products with an operator self-adjoint in some inner product), by two algorithms:
//  - Lanczos (lanczos_largest), for the assembled systems (fem/stable_step.hpp, lumped or consistent mass):
//    an upper-side estimate, the top Ritz value plus its residual bound, checked every 5 steps against
//    rel_tol. No reorthogonalisation: the extreme Ritz value converges first and loss of orthogonality only
//    adds copies of converged values (Paige 1976; Golub and Van Loan, Matrix Computations, section 10.3); the
//    residual bound |beta_j s_j| of the top Ritz pair brackets an eigenvalue (Parlett, The Symmetric
//    Eigenvalue Problem, theorem 4.5.1).
//  - power iteration (power_iteration_largest), for the matrix-free spectral-element box and its local time
//    stepping operator (sem/explicit_stepper.hpp): a fixed number of products; the Rayleigh quotient is a
//    lower bound that approaches lambda_max as (lambda_2 / lambda_1)^(2k), and the box raises it by 5 %.
// They are different algorithms on purpose: Lanczos gives a converged estimate from above that is used
// without a safety factor, the power iteration a fixed cost and an estimate from below that the box's 5 %
// margin covers; the box's stable steps, and so every result of the spectral-element route, are defined by
// the latter. What they share is here: the operator-callback form and the reproducible start vector.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace roadvib::fem {

/// A reproducible start vector: uniform in [-1, 1] from mt19937_64(seed), 0 (no number drawn) where zero[i].
std::vector<double> start_vector(std::size_t n, unsigned seed, const std::vector<std::uint8_t>* zero = nullptr);

struct SpectralOptions {
  int max_iterations = 400;  // Lanczos steps (three vectors kept, no reorthogonalisation)
  double rel_tol = 1e-4;     // stop when the Ritz residual bound is below rel_tol * lambda (the estimate
                             // Ritz + residual then lies within rel_tol above an eigenvalue)
};

struct SpectralEstimate {
  double lambda_max = 0;        // upper-side estimate: top Ritz value + its residual bound, <= the cap
  double ritz_value = 0;        // top Ritz value (a lower bound of the true lambda_max)
  double gershgorin_bound = 0;  // guaranteed upper bound (lumped mass only; 0 otherwise)
  int iterations = 0;
  bool converged = false;
};

/// One Lanczos step's product for an operator Op self-adjoint in an inner product <.,.>: w = Op q -
/// beta_prev q_prev, returning alpha = <Op q, q> (computed as the operator allows it most accurately).
using LanczosProduct =
    std::function<double(const Eigen::VectorXd& q, const Eigen::VectorXd& q_prev, double beta_prev, Eigen::VectorXd& w)>;
/// The norm of that inner product.
using LanczosNorm = std::function<double(const Eigen::VectorXd& v)>;

/// Lanczos from q (normalised here) for at most min(max_iterations, size) steps. The estimate is capped at
/// `cap` (a guaranteed bound, or infinity); a |beta| at or below 1e-13 times breakdown_scale (0: the largest
/// |alpha| so far) is a breakdown: the Krylov space is invariant and the top Ritz value exact.
SpectralEstimate lanczos_largest(Eigen::VectorXd q, const LanczosProduct& product, const LanczosNorm& norm, double cap,
                                 double breakdown_scale, const SpectralOptions& opt = {});

/// y = A x for the power iteration (y has x's size; its contents on entry are unspecified).
using PowerProduct = std::function<void(const std::vector<double>& x, std::vector<double>& y)>;

/// `iterations` steps of the power iteration from x for an operator A self-adjoint in <x, y>_W =
/// sum_i w_i x_i y_i (weights empty: w_i = 1), x normalised in that inner product before each product;
/// returns the last Rayleigh quotient <A x, x>_W (0 if x vanishes). With `dot`, that inner product is
/// dot(x, y) instead (the weights unused): the box's, summed in an order that does not depend on how its
/// vectors are split over processes.
using InnerProduct = std::function<double(const std::vector<double>& x, const std::vector<double>& y)>;
double power_iteration_largest(std::vector<double> x, int iterations, const PowerProduct& product,
                               const std::vector<double>& weights = {}, const InnerProduct& dot = nullptr);

}  // namespace roadvib::fem
