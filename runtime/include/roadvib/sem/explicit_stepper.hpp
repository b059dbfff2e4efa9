// Explicit central difference (leapfrog) for the spectral-element box: M a + (D) v + K (u + beta v) + K_b u = f
// with the diagonal GLL mass M, diagonal dashpots D (centred, hence still explicit), stiffness-proportional
// damping lagged by half a step (beta K acts on v_{n-1/2}) and optional boundary springs K_b.
//   v_{n+1/2} = [(M - dt/2 D) v_{n-1/2} + dt (f_n - K (u_n + beta v_{n-1/2}) - K_b u_n)] / (M + dt/2 D)
//   u_{n+1}   = u_n + dt v_{n+1/2}
// Stability (Belytschko, Liu and Moran, Nonlinear Finite Elements, 2000, section 6.2):
//   dt <= 2 / omega_max (sqrt(1 + xi^2) - xi), xi = beta omega / 2,
// omega_max^2 the largest eigenvalue of M^-1 K, estimated by power iteration (fem/largest_eigenvalue.hpp: an
// estimate from below, raised 5 % for safety).
// Where only some regions are damped (soil, not the road) the damped bound uses the largest eigenvalue of
// the damped elements alone with their largest beta, and the undamped bound 2 / omega_max all elements:
// a stiff undamped asphalt does not combine with the soil's beta.
//
// Band-limited damping (optional, damping_tau_s = tau > 0: damping only the resolved band): the damping force
// acts on the velocity through a two-stage low-pass, beta K w with w = 2 w1 - w2, T w1' + w1 = v, T w2' + w2 = w1,
// T = 2 tau: w = (2 L - L^2) v with L = 1 / (1 + i omega T). Below f_c = 1 / (2 pi tau) the complex modulus
// K (1 + i omega beta H), H = (1 + 3 x^2 - 2 i x^3) / (1 + x^2)^2, x = omega T, is the paper's Kelvin-Voigt
// K (1 + i omega beta) (eqs. 1-3) with no first-order phase: the damping is x^2 too large and the stiffness
// omega beta 2 x^3 too large, where one stage 1 / (1 + i omega tau) stiffens by omega beta (omega tau), which grows
// with distance as a phase error. The modes above f_c see a stiffness K (1 + 2 beta / T) = K (1 + beta / tau),
// as with one stage of tau, instead of an overdamping: dt <= 2 / (omega_d sqrt(1 + beta / tau)) in place of the
// Kelvin-Voigt bound. The stages are updated as w1_{n+1/2} = e w1_{n-1/2} + (1 - e) v_{n+1/2},
// w2_{n+1/2} = e w2_{n-1/2} + (1 - e) w1_{n+1/2}, e = exp(-dt / T); for one stage that bound is exact, for the
// two a single mode's recurrence stays stable 1-3.4 % beyond it (at beta / tau = 1.6 and tau / dt from 1.3 to 4).
//
// A perfectly matched layer (optional, ElasticBox::add_perfectly_matched_layer) adds its memory forces at step n,
// from u_n and the damped velocity, once per step, and its real stretch scales its nodes' mass in the update
// (perfectly_matched_layer.hpp); its mass-side damping is among the dashpots D.
//
// Local time stepping (optional): the leapfrog LTS of Diaz and Grote (SIAM J. Sci. Comput. 31 (2009) 1985,
// eqs. 2.6-2.9), stabilised as in Grote, Michel and Sauter (Math. Comp. 90 (2021) 2603; see fine_substeps). The DOFs of the `fine` elements (the road's stiff layers) take p substeps of dt/p inside
// each step while the rest of the model steps at dt: with P the 0/1 projection onto the fine DOFs,
//   w = M^-1 [f_n - K ((I - P) u_n + beta v_{n-1/2}) - K_b u_n]      (once per step, all elements)
//   z(0) = u_n, z'(0) = 0, z'' = w - M^-1 K P z  over [0, dt] by leapfrog with dt/p (the elements that touch
//   a fine DOF only), and the step's acceleration a_n = 2 (z(dt) - u_n) / dt^2.
// Where no fine DOF is near, a_n = w exactly (the plain scheme). The damping, the dashpots and the springs stay
// in the coarse step (the fine elements must be undamped). Stability: dt below the coarse elements' bound,
// dt / p below the fine elements'; the constructor checks it by power iteration on the LTS operator itself.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "roadvib/sem/elastic_box.hpp"
#include "roadvib/sem/run_checkpoint.hpp"

namespace roadvib::sem {

/// Power iterations of the stepper's stability checks.
inline constexpr int kStabilityIterations = 60;

/// omega_max^2 of M^-1 K (power iteration with `iterations` products; a slight under-estimate); with
/// damped_only, of the damped elements' stiffness alone.
double max_eigenvalue(const ElasticBox& box, int iterations = kStabilityIterations, bool damped_only = false);
/// The same over the elements of a set.
double max_eigenvalue(const ElasticBox& box, const ElementSet& set, int iterations = kStabilityIterations);

/// Stable step of the scheme above from omega_max^2 of all elements (before any safety factor); the
/// damped part's eigenvalue is estimated here (raised 5 %) when some region is damped.
double stable_step_s(const ElasticBox& box, double lambda_max, double damping_tau_s = 0);

/// Stabilisation of the LTS substeps (Grote, Michel and Sauter 2021): nu = 0 is Diaz and Grote's scheme.
inline constexpr double kLtsNu = 0.5;
/// delta = 1 + nu / p^2, T_p(delta) and the slope P'(1) = delta T_p'(delta) / T_p(delta) (= p^2 for nu = 0).
struct LtsChebyshev {
  double delta = 1, t_p = 1, slope = 1;
};
LtsChebyshev lts_chebyshev(int p, double nu);

/// Local time stepping request: the fine elements and the number of substeps.
struct LocalTimeStepping {
  std::vector<std::uint8_t> fine_element;  ///< one flag per grid element (e.g. the road's elements)
  int substeps = 0;                        ///< p (>= 1); 0: chosen by plan_local_time_stepping
  double coarse_stable_dt_s = 0;           ///< LtsPlan::coarse_stable_dt_s when planned; 0: computed here
};

/// The steps of a local time stepping run: the coarse step's stable limit (the elements that are not fine,
/// with the damped bound) and the substeps that keep dt / p inside the fine elements' limit.
struct LtsPlan {
  double dt_s = 0;             ///< safety * the coarse stable step
  double coarse_stable_dt_s = 0;
  double fine_stable_dt_s = 0; ///< 2 / omega_max of the whole model (undamped)
  int substeps = 1;
  std::size_t n_fine_elements = 0;
};
/// The fewest substeps p for which the fine modes stay stable at dt: dt^2 omega^2 <= 2 (1 + 1 / delta) P'(1) with
/// omega = 2 / (safety fine_stable_dt) (lts_chebyshev(p, kLtsNu); P'(1) grows as p^2).
int lts_substeps(double dt_s, double fine_stable_dt_s, double safety);
/// A plan from the two stable limits (any model's): dt = safety * the coarse limit (or dt_s when > 0) and its
/// substeps; InputError("--dt-s") for a dt_s above the coarse limit.
LtsPlan lts_plan(double coarse_stable_dt_s, double fine_stable_dt_s, double safety, double dt_s);
/// Plans dt (safety times the coarse limit, or dt_s when > 0) and p = ceil(dt / (safety * fine limit)).
LtsPlan plan_local_time_stepping(const ElasticBox& box, const std::vector<std::uint8_t>& fine_element, double safety = 0.9,
                                 double dt_s = 0, double lambda_max = 0, double damping_tau_s = 0);

class ExplicitStepper {
 public:
  /// Throws InputError("--dt-s") if dt_s exceeds the stable step (computed here unless lambda_max > 0 is given).
  ExplicitStepper(const ElasticBox& box, double dt_s, double lambda_max = 0, double damping_tau_s = 0);
  /// With local time stepping (lts.substeps >= 1); throws InputError("--dt-s") if the LTS operator's largest
  /// eigenvalue (power iteration) or the coarse damped bound rules dt out.
  ExplicitStepper(const ElasticBox& box, double dt_s, const LocalTimeStepping& lts, double damping_tau_s = 0);
  /// A stepper without any stability check (no eigenvalue estimate; with local time stepping when lts is
  /// given): its steps cost what a checked one's cost, for timing a model before it runs.
  static ExplicitStepper unchecked(const ElasticBox& box, double dt_s, const LocalTimeStepping* lts,
                                   double damping_tau_s);

  /// One step with the external nodal forces of time t_n given as (dof, N) pairs (summed when repeated).
  /// The step's loads and new velocities are checked: std::runtime_error at the step where one stops being
  /// finite, naming the time, the step, the node's position and direction and the likely cause (a load that
  /// is not finite, else an unstable step), so that a run stops instead of writing NaN.
  void step(const std::vector<std::pair<std::size_t, double>>& f_ext);

  /// The state carried from step to step (u, u_prev, v, v_prev, the damping's two stages, t, the step count),
  /// for checkpoints: read_state continues exactly where write_state was called.
  void write_state(CheckpointWriter& w) const;
  void read_state(CheckpointReader& r);

  double t() const { return t_; }                   ///< time of u()
  double dt() const { return dt_; }
  double stable_dt() const { return dt_stable_; }
  const std::vector<double>& u() const { return u_; }            ///< u_{n+1} after a step (time t())
  const std::vector<double>& u_prev() const { return u_prev_; }  ///< u_n (time t() - dt)
  const std::vector<double>& v_half() const { return v_; }       ///< v_{n+1/2}
  const std::vector<double>& v_half_prev() const { return v_prev_; }  ///< v_{n-1/2}
  /// Energy of the state at the last step: 1/2 v_n' M v_n + 1/2 u_n' K u_n with v_n the centred velocity
  /// (costs one stiffness product; for tests and checks).
  double energy_j() const;
  int substeps() const { return p_; }  ///< 1 without local time stepping
  /// dt^2 lambda_max / 4 of the LTS operator (stable below 1); 0 without local time stepping.
  double lts_stability_ratio() const { return lts_ratio_; }

 private:
  struct Unchecked {};
  ExplicitStepper(const ElasticBox& box, double dt_s, const LocalTimeStepping* lts, double damping_tau_s, Unchecked);
  void init_factors(double damping_tau_s);
  /// The fine and substep DOF sets and the Chebyshev factors; returns the coarse elements' flags.
  std::vector<std::uint8_t> init_local_time_stepping(const LocalTimeStepping& lts);
  [[noreturn]] void report_non_finite(const std::vector<std::pair<std::size_t, double>>& f_ext) const;
  std::string dof_position(std::size_t dof) const;  // "(x, y, z) m, direction"
  void update(std::size_t n);  // v, u (and the damping's stages) from r_
  /// r (forces of the coarse step, dashpots aside) -> M a_n of the LTS scheme on the substep DOFs.
  void fine_substeps(const double* u, std::vector<double>& r);
  double lts_operator_eigenvalue(int iterations);

  const ElasticBox& box_;
  double dt_, dt_stable_, t_ = 0, lts_ratio_ = 0, lts_delta_ = 1, lts_alpha_ = 0, tau_ = 0, relax_ = 0;
  int p_ = 1;
  std::size_t steps_ = 0;
  std::vector<double> u_, u_prev_, v_, v_prev_, r_, a_, b_;  // a_, b_: per-DOF update factors
  std::vector<double> mass_;  // per node: the box's mass, scaled in a perfectly matched layer
  std::vector<double> vf_;  // band-limited damping: the velocity beta K acts on, w_{n+1/2} = 2 w1 - w2
  std::vector<double> w2_;  // its second low-pass stage (the first is (vf_ + w2_) / 2)
  // Local time stepping: fine DOFs (P), the DOFs the substeps touch (S), the elements touching a fine DOF.
  ElementSet touch_fine_;
  std::vector<std::size_t> fine_dofs_, sub_dofs_;
  std::vector<double> uc_, zf_, y_, d_, d_prev_, w_;
  Halo::Pattern sub_halo_;  // on a slab: the ghost-plane substep DOFs the substeps exchange
  Halo::Pattern v_halo_;    // on a slab with band-limited damping: the velocity's upper ghost plane
  PerfectlyMatchedLayer::State pml_;  // the layer's memory variables (empty without a layer)
  bool non_finite_ = false;  // a velocity of the last step is not finite
};

}  // namespace roadvib::sem
