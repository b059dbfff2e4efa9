// Explicit leapfrog on curved spectral elements (curved_elastic.hpp), the box's scheme with the dashpots' 3 x 3
// blocks taken centred in time:
//   (M / dt + C_b / 2) v_{n+1/2} = (M / dt - C_b / 2) v_{n-1/2} + f_n - K (u_n + beta v_{n-1/2})
//   u_{n+1} = u_n + dt v_{n+1/2}
// M diagonal, C_b the dashpots (a 3 x 3 block per node on the sphere, inverted once) and an absorbing layer's
// diagonal damping (CurvedElastic::add_absorbing_layer), the stiffness-proportional
// damping lagged by half a step. Stable step: 2 / omega_max with omega_max^2 from power iteration on M^-1 K
// (raised by 5 %, as the box does), reduced for the lagged damping to 2 / omega (sqrt(1 + xi^2) - xi),
// xi = beta_max omega / 2 (fem::lagged_damping_limit_s). The centred dashpots do not lower it.
// The sphere's springs (CurvedElastic::set_boundary_springs) act on u_n: f_n - K_b u_n.
// Band-limited damping (tau > 0), as the box's stepper (sem/explicit_stepper.hpp): beta K acts on w = 2 w1 - w2,
// two low-pass stages of the velocity of time constant T = 2 tau, w1 <- e w1 + (1 - e) v_{n+1/2},
// w2 <- e w2 + (1 - e) w1, e = exp(-dt / T); its stable step is 2 / (omega sqrt(1 + beta / tau)).
// Local time stepping (optional: `fine` elements, the road's stiff layers), the box's stabilised leapfrog LTS
// (Diaz and Grote, SIAM J. Sci. Comput. 31 (2009) 1985; Grote, Michel and Sauter, Math. Comp. 90 (2021) 2603;
// sem/explicit_stepper.hpp): the coarse step's forces from u with the fine DOFs zeroed, then p substeps of the
// fine DOFs over the elements that touch them, the damping and the boundary in the coarse step (the fine
// elements must be undamped). Its stability is checked on the LTS operator itself by power iteration.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "roadvib/curved_sem/curved_elastic.hpp"
#include "roadvib/ground/receivers.hpp"
#include "roadvib/sem/explicit_stepper.hpp"

namespace roadvib::curved_sem {

/// omega_max^2 of M^-1 K (power iteration, 60 products).
double max_eigenvalue(const CurvedElastic& model, int iterations = 60);
/// The stable step for omega_max^2 = lambda_max (tau > 0: band-limited damping).
double stable_step_s(const CurvedElastic& model, double lambda_max, double tau_s = 0);

/// The local time stepping of a model (the box's sem::lts_plan on this model's stable limits): the step (safety
/// times the coarse elements' stable step, or dt_s > 0) and the substeps of the fine elements; InputError("--dt-s")
/// for a dt_s above the coarse elements' stable step.
sem::LtsPlan plan_local_time_stepping(const CurvedElastic& model, const std::vector<std::uint8_t>& fine, double safety,
                                       double dt_s, double lambda_max, double tau_s);

class CurvedStepper {
 public:
  /// InputError("--dt-s") for a step above the stable limit.
  CurvedStepper(const CurvedElastic& model, double dt_s, double lambda_max, double tau_s = 0);
  /// With local time stepping of the `fine` elements in `substeps` substeps (plan_local_time_stepping);
  /// InputError("--dt-s") when the LTS operator is unstable at dt_s, InputError("local time stepping") for a
  /// damped fine element.
  CurvedStepper(const CurvedElastic& model, double dt_s, double tau_s, const std::vector<std::uint8_t>& fine, int substeps);
  int substeps() const { return p_; }
  /// One step with the external nodal forces (dof, N) at time t().
  void step(const std::vector<std::pair<std::size_t, double>>& f_ext);
  double t() const { return t_; }
  double dt() const { return dt_; }
  double stable_dt() const { return dt_stable_; }
  const std::vector<double>& u() const { return u_; }
  const std::vector<double>& u_prev() const { return u_prev_; }
  const std::vector<double>& v_half() const { return v_; }
  const std::vector<double>& v_half_prev() const { return v_prev_; }
  /// The leapfrog's conserved energy at the last step's u_n (= u_prev()), J: 1/2 v_{n+1/2}^T M v_{n-1/2} +
  /// 1/2 u_n^T K u_n, constant to rounding without damping, dashpots and loads (for the conservation checks).
  double energy_j() const;

 private:
  const CurvedElastic& model_;
  double dt_, dt_stable_, t_ = 0, decay_ = 0;  // decay_: e of the band-limited damping (0: Kelvin-Voigt)
  std::vector<double> u_, u_prev_, v_, v_prev_, r_, w1_, w2_, w_;
  std::vector<double> a_, b_;                     // per DOF: v = a v_prev + b r (the layer's damping centred)
  // Local time stepping: substeps, the fine and substep DOFs, the elements touching a fine DOF, the work arrays.
  int p_ = 1;
  double lts_delta_ = 1, lts_alpha_ = 0;
  std::vector<std::size_t> fine_dofs_, sub_dofs_;
  std::vector<std::vector<std::uint32_t>> touch_fine_;
  std::vector<double> uc_, zf_, y_, d_, d_prev_, wl_;
  void init(double tau_s);
  void fine_substeps(const double* u, std::vector<double>& r);
  double lts_operator_eigenvalue(int iterations);
  std::vector<std::array<double, 9>> lhs_inv_, rhs_;  // per dashpot node: (M/dt + C/2)^-1, (M/dt - C/2)
};

/// The receiver at p: Lagrange weights of the element that holds it (Newton on the element's quadratic map);
/// InputError("receiver NAME") when no element holds it.
ground::Receiver locate_receiver(const mesh::HexHemisphere& m, const CurvedElastic& model, std::string name,
                                 const std::array<double, 3>& p);
/// Records the state at t() - dt (u_n, v_n as the mean of the half-step velocities, a_n from their difference).
void record_step(ground::ReceiverRecorder& recorder, const CurvedStepper& s);

}  // namespace roadvib::curved_sem
