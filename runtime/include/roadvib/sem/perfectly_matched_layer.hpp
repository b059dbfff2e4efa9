// A convolutional perfectly matched layer (C-PML) inside the absorbing faces of the spectral-element box, for
// the displacement (second-order) form of elastodynamics stepped by leapfrog.
//
// Complex coordinate stretching (Chew and Weedon 1994; the complex-frequency-shifted stretch of Kuzuoglu and
// Mittra 1996, Komatitsch and Martin, Geophysics 72 (2007) SM155; its finite-element weak form as in Xie,
// Komatitsch, Martin and Matzen, GJI 198 (2014) 1714): along each axis i with an absorbing face,
//   s_i(omega) = 1 + d_i(x_i) / p,  p = alpha + i omega,  d_i = d0 (xi / L)^n,  d0 = (n + 1) c ln(1 / R) / (2 L),
// xi the depth into the layer of thickness L, c a P-wave speed (PmlSettings::speed_m_s) and R the theoretical
// round-trip amplitude of a wave at normal incidence (Collino and Tsogka, Geophysics 66 (2001) 294, eq. 19).
// With S = s_x s_y s_z the stretched equation of motion, multiplied by S, is
//   -omega^2 rho S u_i = d_j [ C_ijkl (S / (s_j s_l)) d_l u_k ],
// so the weak form keeps the box's mass and stiffness and adds, per GLL point, the operators
//   S (mass side) and c_jl = S / (s_j s_l) (c_jj = s_a s_b / s_j, c_jl = s_m for j != l; a, b, m the others)
// acting on the displacement gradient G_kl = d_l u_k.
// One frequency shift alpha on all axes makes every s_i a polynomial in 1 / p, so no partial fractions are
// needed (their residues grow as d^3 / (alpha_i - alpha_j)^2 in the corners and the time discretisation does
// not cancel them): with the filter F = 1 / p, i.e. F[g] = exp(-alpha t) * g,
//   s_m = 1 + d_m F,  s_a s_b = 1 + (d_a + d_b) F + d_a d_b F^2,  1 / s_j = 1 - d_j / (p + d_j),
// the last a filter of rate alpha + d_j applied to y = s_a s_b [G]; F^2 is F applied twice. The identity part
// of each operator is the box's own stiffness, so the stable step does not change. On the mass side
//   (i omega)^2 S = (i omega)^2 + e1 (i omega - alpha + alpha^2 F) + e2 (1 - 2 alpha F + alpha^2 F^2)
//                   + e3 (F - 2 alpha F^2 + alpha^2 F^3),   e1 = sum d_i, e2 = sum_{i<j} d_i d_j, e3 = d_x d_y d_z
// (i omega = p - alpha): a damping e1 M (diagonal, joined to the dashpots) and memory forces.
// Each filter follows the trapezoidal rule of its convolution integral with one stored value per variable:
// chi_n = e chi_{n-1} + dt g_n, F[g]_n = chi_n - dt g_n / 2, e = exp(-rate dt). The alpha of e1's term -alpha u is
// written alpha^2 q with q the filter's steady gain (q = 1 / alpha + O(alpha dt^2)), so that a static displacement
// meets no net force from the memory terms, as in the continuous equations.
// alpha > 0 bounds the stretch at low frequency, so a static load sees a finite stretch 1 + d / alpha.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace roadvib::sem {

class ElasticBox;
class CheckpointWriter;
class CheckpointReader;

struct PmlSettings {
  double thickness_m = 0;              ///< L
  double round_trip_amplitude = 1e-3;  ///< R, in (0, 1)
  int power = 2;                       ///< n
  double alpha_per_s = 0;              ///< the frequency shift alpha, 1/s (> 0)
  /// The real stretch kappa_i = 1 + (kappa_max - 1) (xi / L)^n (1: none).
  double kappa_max = 1;
  /// c of d0, m/s; 0: the largest P-wave speed of the model. A ground with a road gives its soil's: the
  /// road's far faster P wave would make d0 several times the soil's, a layer far steeper than the soil's
  /// waves are resolved for, whose energy then grows in long runs.
  double speed_m_s = 0;
};

/// The layer's profile (built once) and its forces.
class PerfectlyMatchedLayer {
 public:
  /// Throws std::invalid_argument for settings out of range or a layer as thick as the box.
  PerfectlyMatchedLayer(const ElasticBox& box, const PmlSettings& settings);

  /// The memory variables of a run (one set per stepper) and the step's filter factors.
  struct State {
    std::vector<double> chi_gradient;  ///< per layer element and point: F, F^2 (two or more axes) of G, 1 / s_j per axis
    std::vector<double> chi_node;      ///< per layer node: F, F^2, F^3 of u (as many as stretched axes), 3 components
    std::array<std::vector<double>, 3> decay_beta;  ///< exp(-(alpha + d_j) dt) per node coordinate along axis j
    double decay_alpha = 0, gain_alpha = 0, dt_s = 0;  ///< exp(-alpha dt), the filter's steady gain q
  };
  State initial_state(double dt_s) const;

  /// f += the layer's forces at step n (memory terms of the stiffness and mass sides), from u_n and the damped
  /// velocity v (beta of each element's region, as the box's own stiffness; null: none); advances the memory
  /// variables to step n. Call once per step.
  void add_forces(const ElasticBox& box, const double* u, const double* v, State& state, double* f) const;

  /// kappa_x kappa_y kappa_z per node: the factor of the node's mass in the stepper (1 outside the layer).
  const std::vector<double>& mass_scale() const { return mass_scale_; }
  /// The mass side's damping e1 M per DOF, N s/m (joined to the box's dashpots).
  const std::vector<double>& damping_n_s_m() const { return damping_; }
  /// true for a grid element inside the layer (some of its points stretched).
  const std::vector<std::uint8_t>& element_in_layer() const { return element_in_layer_; }
  const PmlSettings& settings() const { return settings_; }
  double d0_per_s() const { return d0_; }
  /// d_i per node coordinate along axis i, 1/s.
  const std::vector<double>& damping_profile(int axis) const { return d_axis_[std::size_t(axis)]; }
  /// Doubles a run stores: memory variables and the decays per point.
  std::size_t n_memory_values() const {
    std::size_t n = n_gradient_values_ + n_node_values_;
    for (const auto& d : d_axis_) n += d.size();  // State::decay_beta
    return n;
  }

  /// A layer element: grid index, how many axes are stretched in it, the slot of each axis' 1 / s_j filter
  /// (-1: not stretched), the offset of its memory variables.
  struct Element {
    std::uint32_t e;
    std::uint8_t axes;
    std::array<std::int8_t, 3> slot;
    std::size_t offset;
  };
  /// Memory variables per point of an element with `axes` stretched axes: F and (two or more) F^2 of the 9
  /// gradient components, and the 1 / s_j filter of the 3 components of column j per stretched axis j.
  static std::size_t point_values(int axes) { return 9 + (axes >= 2 ? 9 : 0) + 3 * std::size_t(axes); }

  static void write_state(const State& s, CheckpointWriter& w);
  static void read_state(State& s, CheckpointReader& r);

 private:
  PmlSettings settings_;
  double d0_ = 0;
  std::array<std::vector<double>, 3> d_axis_, k_axis_;  // d_i / kappa_i and kappa_i per node coordinate
  std::vector<double> mass_scale_;                         // kappa_x kappa_y kappa_z per node
  std::vector<double> damping_;
  std::vector<std::uint8_t> element_in_layer_;
  std::vector<Element> elements_;
  std::array<std::vector<std::uint32_t>, 8> by_colour_;  // indices into elements_ by colour (index parity)
  // Layer nodes: node index, number of stretched axes (filters F^k, k = 1..axes), offset; e1, e2, e3 times M.
  struct Node {
    std::uint32_t node;
    std::uint8_t axes;
    std::size_t offset;
    double e1m, e2m, e3m;
  };
  std::vector<Node> nodes_;
  std::size_t n_gradient_values_ = 0, n_node_values_ = 0;
};

}  // namespace roadvib::sem
