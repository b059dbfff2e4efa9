// Isotropic elastic spectral elements on curved hexahedra (the hexahedral hemisphere's route): GLL points of
// order N at the images of the reference GLL points under each element's 27-node quadratic map, so that
// elements share their face, edge and corner points; diagonal (GLL) mass; matrix-free stiffness action by sum
// factorisation with the Jacobian at every GLL point (Komatitsch and Tromp, GJI 139 (1999) 806, eqs. 29-45;
// SPECFEM3D's compute_forces), stiffness-proportional damping C = beta K per element, Lysmer-Kuhlemeyer (1969)
// dashpots rho (cp n n^T + cs (I - n n^T)) on the faces that lie on the sphere (n the face's normal at each
// point: a 3 x 3 block per node), symmetry planes x = 0 and y = 0 for a quarter model.
//
// The element force is f_a = sum_q w_q |J_q| sigma_ij(q) dN_a/dx_j(q), dN_a/dx_j = sum_alpha dN_a/dxi_alpha
// dxi_alpha/dx_j. Elements are processed in colours (a greedy colouring: no two elements of a colour share a
// node), so threads never write the same node.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "roadvib/fem/material.hpp"
#include "roadvib/mesh/hex_hemisphere.hpp"
#include "roadvib/sem/elastic_box.hpp"
#include "roadvib/sem/gll.hpp"

namespace roadvib::curved_sem {

/// The GLL points of a hexahedral mesh: shared points merged by position.
struct GllMesh {
  int order = 4;
  sem::Gll gll;
  std::vector<std::array<double, 3>> nodes;
  /// (N + 1)^3 node indices per element, point (a, b, c) at a + (N + 1) (b + (N + 1) c).
  std::vector<std::uint32_t> element_nodes;
  std::size_t n_elements = 0;
  std::size_t points_per_element() const { return std::size_t((order + 1) * (order + 1) * (order + 1)); }
  const std::uint32_t* element(std::size_t e) const { return element_nodes.data() + e * points_per_element(); }
};

/// Position and Jacobian d x / d xi (row i: d x_i / d xi_j) of a 27-node element's quadratic map at xi.
void quadratic_map(const mesh::HexHemisphere& m, std::size_t element, const std::array<double, 3>& xi,
                   std::array<double, 3>& x, std::array<std::array<double, 3>, 3>& J);

/// The GLL points of order N (1..8) of every element.
GllMesh gll_mesh(const mesh::HexHemisphere& m, int order);

class CurvedElastic {
 public:
  /// region_at(point) indexes `regions` for a GLL point of an element (material per GLL point, as SPECFEM3D
  /// takes smooth models), asked at the point moved by 1e-6 of its distance towards the element's centre (so that
  /// a point on an interface gets the material of the element's side); an element's damping beta is that of the
  /// region at its centre.
  /// dashpots = false leaves the sphere free (closed-domain checks).
  CurvedElastic(const mesh::HexHemisphere& mesh, int order, std::vector<fem::Material> regions,
                const std::function<std::uint16_t(const std::array<double, 3>&)>& region_at, bool dashpots = true);

  const GllMesh& mesh() const { return mesh_; }
  std::size_t n_dofs() const { return 3 * mesh_.nodes.size(); }
  std::size_t n_elements() const { return mesh_.n_elements; }
  const std::vector<double>& node_mass_kg() const { return mass_; }
  /// true for a DOF held at zero (the normal component on a symmetry plane).
  const std::vector<std::uint8_t>& constrained() const { return fixed_; }
  /// The dashpots: per node on the sphere, its index and the symmetric 3 x 3 block (xx, yy, zz, xy, yz, xz), N s/m.
  const std::vector<std::uint32_t>& dashpot_nodes() const { return dashpot_node_; }
  const std::vector<std::array<double, 6>>& dashpot_blocks() const { return dashpot_; }
  /// The viscous-spring boundary's springs on the sphere (Liu et al., Earthquake Eng. Eng. Vib. 5 (2006) 93):
  /// per dashpot node the block (G A / R) (alpha_T I + (alpha_N - alpha_T) n n^T), R the sphere's radius (the
  /// distance from the model's centre, where the loads are), N/m; empty until set_boundary_springs. The defaults
  /// alpha_N = 2, alpha_T = 1 hold a sustained point load at Boussinesq's static deflection within 2 % at 4-8 m on
  /// spheres of 24 and 36 m (test_curved_sem_static_load; Liu's 1.33 and 0.67 leave it 11-23 % too soft there).
  void set_boundary_springs(double alpha_n = 2.0, double alpha_t = 1.0);
  const std::vector<std::array<double, 6>>& spring_blocks() const { return spring_; }
  /// An absorbing layer inside the sphere (the box's sponge, sem::AbsorbingLayer): a damping force alpha(d) m v on
  /// every node within layer.thickness_m of the sphere, d its depth into the layer, alpha(d) = alpha_max (d / L)^p,
  /// alpha_max per node for its shear speed so that a shear wave's round trip leaves layer.round_trip_amplitude.
  /// Diagonal, so it joins the dashpots (centred) without touching the stable step.
  void add_absorbing_layer(const sem::AbsorbingLayer& layer);
  /// The layer's damping per node, N s/m (empty without a layer).
  const std::vector<double>& layer_damping_n_s_m() const { return layer_damping_; }
  bool has_damping() const { return beta_max_ > 0; }
  double beta_max_s() const { return beta_max_; }
  /// The smallest and largest element edge (between corner points), m.
  double min_edge_m() const { return min_edge_; }
  double max_edge_m() const { return max_edge_; }
  /// Colours of the element loop (element indices per colour).
  const std::vector<std::vector<std::uint32_t>>& colours() const { return colours_; }

  /// f -= K (u + beta v) over all elements (v may be null: f -= K u). Threads: OpenMP.
  void subtract_internal_force(const double* u, const double* v, double* f) const;
  /// The same over a subset of the elements, as colour_subset gives it.
  void subtract_internal_force(const std::vector<std::vector<std::uint32_t>>& subset, const double* u, const double* v,
                               double* f) const;
  /// The elements flagged in `member` (one flag per element), by colour.
  std::vector<std::vector<std::uint32_t>> colour_subset(const std::vector<std::uint8_t>& member) const;
  /// beta of element e, s.
  double beta_s(std::size_t e) const { return beta_[e]; }

 private:
  template <int N>
  void element_force(std::size_t e, const double* u, const double* v, double* f) const;

  GllMesh mesh_;
  std::vector<double> geom_;  // per element and point: dxi_alpha/dx_j (9), lambda w |J|, mu w |J|
  std::vector<double> beta_;  // per element
  std::vector<double> mass_;
  std::vector<std::uint8_t> fixed_;
  std::vector<std::uint32_t> dashpot_node_;
  std::vector<std::array<double, 6>> dashpot_, spring_;
  std::vector<std::array<double, 7>> sphere_ga_;  // per dashpot node: sum G A, sum G A n n^T (6)
  std::vector<double> node_cs_, layer_damping_;    // per node: a shear speed there, the layer's damping
  double radius_m_ = 0;
  std::vector<std::vector<std::uint32_t>> colours_;
  double beta_max_ = 0, min_edge_ = 0, max_edge_ = 0;
};

}  // namespace roadvib::curved_sem
