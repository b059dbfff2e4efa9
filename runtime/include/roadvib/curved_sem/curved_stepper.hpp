// Explicit leapfrog on curved spectral elements (curved_elastic.hpp), the box's scheme with the dashpots' 3 x 3
// blocks taken centred in time:
//   (M / dt + C_b / 2) v_{n+1/2} = (M / dt - C_b / 2) v_{n-1/2} + f_n - K (u_n + beta v_{n-1/2})
//   u_{n+1} = u_n + dt v_{n+1/2}
// M diagonal, C_b the dashpots (a 3 x 3 block per node on the sphere, inverted once), the stiffness-proportional
// damping lagged by half a step. Stable step: 2 / omega_max with omega_max^2 from power iteration on M^-1 K
// (raised by 5 %, as the box does), reduced for the lagged damping to 2 / omega (sqrt(1 + xi^2) - xi),
// xi = beta_max omega / 2 (fem::lagged_damping_limit_s). The centred dashpots do not lower it.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "roadvib/curved_sem/curved_elastic.hpp"
#include "roadvib/ground/receivers.hpp"

namespace roadvib::curved_sem {

/// omega_max^2 of M^-1 K (power iteration, 60 products).
double max_eigenvalue(const CurvedElastic& model, int iterations = 60);
/// The stable step for omega_max^2 = lambda_max.
double stable_step_s(const CurvedElastic& model, double lambda_max);

class CurvedStepper {
 public:
  /// InputError("--dt-s") for a step above the stable limit.
  CurvedStepper(const CurvedElastic& model, double dt_s, double lambda_max);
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
  double dt_, dt_stable_, t_ = 0;
  std::vector<double> u_, u_prev_, v_, v_prev_, r_;
  std::vector<double> inv_m_dt_;                  // per DOF: dt / m
  std::vector<std::array<double, 9>> lhs_inv_, rhs_;  // per dashpot node: (M/dt + C/2)^-1, (M/dt - C/2)
};

/// The receiver at p: Lagrange weights of the element that holds it (Newton on the element's quadratic map);
/// InputError("receiver NAME") when no element holds it.
ground::Receiver locate_receiver(const mesh::HexHemisphere& m, const CurvedElastic& model, std::string name,
                                 const std::array<double, 3>& p);
/// Records the state at t() - dt (u_n, v_n as the mean of the half-step velocities, a_n from their difference).
void record_step(ground::ReceiverRecorder& recorder, const CurvedStepper& s);

}  // namespace roadvib::curved_sem
