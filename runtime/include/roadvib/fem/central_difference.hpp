// Explicit central difference (leapfrog: velocities at half steps) for M u'' + C u' + D u' + K u = f
// with a diagonal (lumped) mass M, sparse K, sparse damping C (e.g. beta K per region) and a diagonal
// dashpot D (the lumped absorbing boundary). Two damping treatments:
//
// (a) lagged:   C acts on v_{n-1/2} (explicit), D on the centred velocity (diagonal, so still explicit).
//               Stable for dt <= 2/omega_max (sqrt(1 + xi^2) - xi), xi = lambda_max(M^-1 C)/(2 omega_max)
//               (Belytschko, Liu, Moran, Nonlinear Finite Elements, section 6.2): beta K shrinks the step.
// (b) chebyshev (default): the damping of C + D is made implicit with weight gamma ~ 1/2 (theta method),
//               and the solve with I + gamma dt M^-1 (C + D) is replaced by a fixed Chebyshev polynomial
//               of degree s ~ sqrt(gamma dt lambda_max) (Saad, Iterative Methods, algorithm 12.1), i.e.
//               the lagged acceleration is filtered: v_{n+1/2} = v_{n-1/2} + dt H a_n, H = h(dt M^-1 (C+D)).
//               It equals a central scheme M' (v_{n+1/2} - v_{n-1/2})/dt + (C + D) v_n + K u_n = f with
//               modified mass M' = M^1/2 q(dt S) M^1/2, q(x) = 1/h(x) - x/2 >= q_min = (1 - eps)/(1 + eps)
//               (eps: the Chebyshev residual bound). The energy 1/2 v' M' v + 1/2 u_{n+1}' K u_n then never
//               grows, for any symmetric positive semi-definite C and D, as long as dt <= 2 sqrt(q_min)/omega_max:
//               the undamped limit up to sqrt(q_min) ~ 0.9, whatever beta. Cost: s - 1 extra products with C.
// Consistent mass (options.consistent_mass): M a = r is solved each step by conjugate gradients with the
// lumped mass as preconditioner (mass_solve.hpp), the damping is lagged (a) and the stable step comes from
// Lanczos on the pencil (K, M). For the quadratic elements (tet10, wedge15), whose diagonal (HRZ) masses
// integrate only linear fields exactly and lose the accuracy of the element at a few nodes per wavelength
// (Geevers, Mulder & van der Vegt, SIAM J. Sci. Comput. 40 (2018) A2830: a
// mass-lumped degree-2 tetrahedron needs extra nodes), this keeps explicit stepping as accurate as Newmark.
#pragma once

#include <Eigen/Core>

#include <optional>

#include "roadvib/fem/linear_solver.hpp"
#include "roadvib/fem/mass_solve.hpp"
#include "roadvib/fem/stable_step.hpp"

namespace roadvib::fem {

enum class ExplicitDamping { lagged, chebyshev };

struct CentralDifferenceOptions {
  ExplicitDamping damping = ExplicitDamping::chebyshev;
  double chebyshev_eps = 0.1;  // residual bound of the damping polynomial; the step limit is 2/omega sqrt((1-eps)/(1+eps))
  SpectrumMethod spectrum = SpectrumMethod::lanczos;  // for omega_max (the filter's range always uses Gershgorin)
  SpectralOptions spectral{};
  bool enforce_stable_step = true;  // false only to demonstrate instability in tests
  /// Consistent mass matrix (referenced, must outlive the integrator), or null for the diagonal mass_kg.
  /// When set, mass_kg is the preconditioner of the mass solve, the damping is lagged whatever `damping`
  /// says, and the diagonal dashpot must be empty (put dashpots into C).
  const SparseMatrix* consistent_mass = nullptr;
  double mass_solve_tol = 1e-8;  // relative residual (D^-1 norm) of the consistent mass solve
  /// The stable step of these K, C and mass when the caller has it already (skips the estimate).
  std::optional<StableStep> stable_step;
};

class CentralDifference {
 public:
  /// mass_kg: lumped mass per DOF (> 0); dashpot_n_s_m: lumped dashpot per DOF (>= 0) or empty; C may be
  /// empty (0 x 0 or no nonzeros). Throws InputError("--dt-s", ...) when dt_s is above the stable limit.
  /// K and C are referenced, not copied: they must outlive the integrator.
  CentralDifference(const SparseMatrix& K, const SparseMatrix& C, Eigen::VectorXd mass_kg,
                    Eigen::VectorXd dashpot_n_s_m, double dt_s, const CentralDifferenceOptions& opt = {});

  /// Initial state at t = 0; v_{-1/2} = v0 - dt/2 a0 with M a0 = f0 - K u0 - (C + D) v0.
  void initialise(const Eigen::VectorXd& u0, const Eigen::VectorXd& v0, const Eigen::VectorXd& f0);
  /// Advances from t to t + dt with the load f(t) at the start of the step (explicit).
  void step(const Eigen::VectorXd& f_now);

  double t() const { return t_; }  // time of u()
  double dt() const { return dt_; }
  const Eigen::VectorXd& u() const { return u_; }            // u(t)
  const Eigen::VectorXd& v_half() const { return v_half_; }  // v(t - dt/2)
  /// The full-step state at t - dt (after a step): u, centred velocity, acceleration.
  const Eigen::VectorXd& u_prev() const { return u_prev_; }
  const Eigen::VectorXd& v_prev() const { return v_prev_; }
  const Eigen::VectorXd& a_prev() const { return a_prev_; }

  const StableStep& stable_step() const { return stable_; }
  double dt_limit_s() const { return dt_limit_; }        // the limit of the chosen scheme at this dt
  int chebyshev_degree() const { return degree_; }       // residual degree s (1 = plain lagged)
  double chebyshev_residual() const { return eps_s_; }   // actual residual bound at this dt
  int damping_products_per_step() const;                 // products with C per step (K: one more)
  bool consistent_mass() const { return mass_solver_.has_value(); }
  /// Conjugate-gradient iterations of the consistent mass solves so far (0 with the diagonal mass).
  long mass_solve_iterations() const { return mass_solver_ ? mass_solver_->total_iterations() : 0; }
  /// Modified energy 1/2 v_{n-1/2}' M v_{n-1/2} + 1/2 u_n' K u_{n-1}, exactly conserved by the
  /// undamped scheme (available after the first step).
  double leapfrog_energy_j() const;

 private:
  void apply_damping(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;  // y = (C + D) x
  void filter(Eigen::VectorXd& a);                                        // a <- H a
  void solve_mass(const Eigen::VectorXd& r, Eigen::VectorXd& a);         // a <- M^-1 r (a: warm start)

  const SparseMatrix &K_, &C_;
  Eigen::VectorXd m_, d_;
  double dt_, t_ = 0;
  CentralDifferenceOptions opt_;
  StableStep stable_;
  bool has_c_ = false, has_d_ = false;
  double dt_limit_ = 0, gamma_ = 0.5, cheb_theta_ = 1, cheb_delta_ = 0, norm_ = 1, eps_s_ = 0;
  int degree_ = 1;
  std::optional<ConsistentMassSolver> mass_solver_;
  Eigen::VectorXd u_, v_half_, u_prev_, v_prev_, a_prev_, a_old_, r_, w_, x_, cr_, cd_;
};

}  // namespace roadvib::fem
