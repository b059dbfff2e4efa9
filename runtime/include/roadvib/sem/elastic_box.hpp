// Isotropic elastic spectral elements on a BoxGrid: diagonal (GLL) mass, matrix-free stiffness action by sum
// factorisation, Lysmer-Kuhlemeyer (1969) dashpots on the absorbing faces (diagonal: the faces are
// axis-aligned, so the normal is a coordinate axis), optional boundary springs (viscous-spring
// boundary, Liu et al. 2006), stiffness-proportional damping C = beta K per region (paper eqs. 1-3), and an
// optional absorbing layer inside the absorbing faces (mass-proportional damping that grows towards them).
//
// The element force is f_e = sum_q w_q |J| B_q^T sigma(B_q u_e) with GLL quadrature on the GLL nodes
// (Komatitsch and Tromp, GJI 139 (1999) 806, eqs. 39-45); for a brick J = diag(hx, hy, hz) / 2.
// The element loop runs in 8 colours (parity of the element indices) so threads never write the same node.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "roadvib/fem/material.hpp"
#include "roadvib/sem/box_grid.hpp"
#include "roadvib/sem/perfectly_matched_layer.hpp"
#include "roadvib/sem/slab_partition.hpp"

namespace roadvib::sem {

/// A subset of a box's elements, by colour (parity of the element indices), so that the elements of one
/// colour can be processed in parallel without two of them writing the same node.
struct ElementSet {
  std::array<std::vector<std::uint32_t>, 8> by_colour;
  std::size_t size() const {
    std::size_t n = 0;
    for (const auto& l : by_colour) n += l.size();
    return n;
  }
};

/// The perfectly matched layer's default real stretch at its outer faces: with kappa = 1 its edges and corners
/// (two or three stretched axes) grow exponentially in long runs; a real stretch kappa > 1 together with the
/// frequency shift keeps the eigenmodes decaying (Duru and Kreiss, "A well-posed and discretely stable perfectly
/// matched layer for elastic wave equations in second order formulation", Uppsala University TR 2010-004).
inline constexpr double kPmlKappaMax = 3;
/// The perfectly matched layer's automatic frequency shift: alpha = kPmlAlphaPerFmax f_max, 1/s per Hz
/// (0.4 pi f_max: pi f0 for a Ricker pulse of f_max = 2.5 f0, the choice of Komatitsch and Martin 2007).
inline constexpr double kPmlAlphaPerFmax = 0.4 * 3.14159265358979323846;

/// An absorbing layer of increasing damping along the absorbing faces (a sponge: Israeli and Orszag,
/// J. Comput. Phys. 41 (1981) 115; Semblat, Lenti and Gandomzadeh, Int. J. Numer. Meth. Eng. 85 (2011) 1543):
/// a damping force alpha(d) m v on every node, d the node's depth into the layer (0 at its inner edge,
/// thickness_m at the box face), alpha(d) = alpha_max (d / L)^power. Mass-proportional damping is diagonal,
/// so it joins the dashpots in the explicit step without touching the stable step. For alpha << omega a
/// wave of speed c decays as exp(-alpha x / (2 c)) at every frequency, so the round trip through the layer
/// (in and back out) leaves exp(-alpha_max L / ((power + 1) c)) of its amplitude: alpha_max is chosen per
/// material so that this is `round_trip_amplitude` for its shear (and so nearly its Rayleigh) wave.
/// With kind = pml the layer is a perfectly matched layer instead (perfectly_matched_layer.hpp) of the same
/// thickness, profile exponent and round-trip amplitude (there of the fastest P wave), and frequency shift alpha.
struct AbsorbingLayer {
  enum class Kind { sponge, pml };
  double thickness_m = 0;             ///< L; 0: no layer
  double round_trip_amplitude = 1e-3; ///< R: amplitude left after the shear wave's round trip, in (0, 1)
  int power = 2;                      ///< the profile's exponent (quadratic: small reflection from the ramp)
  Kind kind = Kind::sponge;
  double pml_alpha_per_s = 0;         ///< the PML's frequency shift alpha, 1/s (> 0 with kind = pml)
  double pml_kappa_max = kPmlKappaMax;  ///< the PML's real stretch at its outer faces (>= 1)
  double pml_speed_m_s = 0;           ///< the P-wave speed of the PML's d0, m/s (0: the model's largest)
  /// alpha_max, 1/s, for a material of shear speed cs.
  double alpha_max_per_s(double cs_m_s) const;
};

/// "sponge" or "pml"; InputError("--absorbing-kind") naming what was given otherwise.
AbsorbingLayer::Kind parse_absorbing_kind(const std::string& text);

class ElasticBox {
 public:
  /// A layered element: region per GLL level along z (N + 1 entries, bottom first), e.g. the road's asphalt,
  /// base and subbase inside one or two elements of the road's thickness (material per GLL point, as
  /// SPECFEM3D does for smooth models). All levels of one element must share the same damping beta.
  struct LayeredElement {
    std::size_t element;
    std::vector<std::uint16_t> level_region;
  };
  /// element_region[e] indexes `regions` for element e of the grid (BoxGrid::element numbering), or is
  /// kVoid for an element that is not part of the model (e.g. the air beside a road that stands on the
  /// soil); layered elements override it per GLL level. Nodes of void elements only are held fixed.
  ElasticBox(BoxGrid grid, std::vector<fem::Material> regions, std::vector<std::uint16_t> element_region,
             std::vector<LayeredElement> layered = {});

  const BoxGrid& grid() const { return grid_; }
  const Gll& gll() const { return gll_; }
  const std::vector<fem::Material>& regions() const { return regions_; }
  static constexpr std::uint16_t kVoid = 0xffff;
  bool is_void(std::size_t element) const { return region_[element] == kVoid; }
  /// Region of a uniform element (of the top GLL level for a layered one).
  std::uint16_t region_of(std::size_t element) const { return region_[element]; }
  /// Region of GLL level k (0 = bottom) of an element.
  std::uint16_t level_region(std::size_t element, int k) const {
    return layer_index_.empty() || layer_index_[element] == kUniform ? region_[element]
                                                                     : layered_[layer_index_[element]][std::size_t(k)];
  }
  bool is_layered(std::size_t element) const { return !layer_index_.empty() && layer_index_[element] != kUniform; }
  std::size_t n_dofs() const { return 3 * grid_.n_nodes(); }

  /// Lumped (GLL) mass per node, kg.
  const std::vector<double>& node_mass_kg() const { return mass_; }
  /// Dashpot coefficient per DOF (3 per node), N s/m.
  const std::vector<double>& dashpot_n_s_m() const { return dashpot_; }
  /// Boundary spring per DOF, N/m (zero unless set_boundary_springs was called).
  const std::vector<double>& boundary_spring_n_m() const { return spring_; }
  /// true for a DOF held at zero (the normal component on a symmetry plane).
  const std::vector<std::uint8_t>& constrained() const { return fixed_; }
  bool has_damping() const { return has_beta_; }

  /// Viscous-spring boundary on the absorbing faces: K_N = alpha_N G / R normal, K_T = alpha_T G / R
  /// tangential per unit area, R the distance from `source` to the node (Liu et al., Earthquake Eng. Eng.
  /// Vib. 5 (2006) 93).
  void set_boundary_springs(const std::array<double, 3>& source_m, double alpha_n = 1.33, double alpha_t = 0.67);

  /// Adds the absorbing layer's damping (AbsorbingLayer above) to the dashpots of every node within
  /// layer.thickness_m of an absorbing face. Throws std::invalid_argument for a layer thicker than the box.
  void add_absorbing_layer(const AbsorbingLayer& layer);
  /// Replaces any absorbing layer by a perfectly matched layer of the settings (perfectly_matched_layer.hpp) inside
  /// the absorbing faces; its mass-side damping joins the dashpots. Throws std::invalid_argument as its constructor.
  void add_perfectly_matched_layer(const PmlSettings& settings);
  /// The perfectly matched layer, or null.
  const PerfectlyMatchedLayer* pml() const { return pml_.get(); }
  /// The layer's damping per DOF, N s/m (included in dashpot_n_s_m; zero without a layer).
  const std::vector<double>& layer_damping_n_s_m() const { return layer_damping_; }
  /// true for an element wholly inside the absorbing layer (its waves are being damped out: the resolution
  /// check leaves it out).
  bool in_absorbing_layer(std::size_t element) const { return !layer_element_.empty() && layer_element_[element]; }
  double absorbing_layer_m() const { return layer_thickness_; }

  /// f -= K (u + beta v) over all elements (beta of each element's region; v may be null: f -= K u).
  /// The constrained DOFs of f are left as they are (callers ignore them). Threads: OpenMP.
  void subtract_internal_force(const double* u, const double* v, double* f) const;
  /// The same over the damped elements only (beta > 0): for the damped part of the stable-step estimate.
  void subtract_damped_internal_force(const double* u, double* f) const;
  /// f -= K (u + beta v) over the elements of a set only (local time stepping, stable-step estimates).
  void subtract_internal_force(const ElementSet& set, const double* u, const double* v, double* f) const;
  /// The non-void elements flagged in `member` (one flag per grid element).
  ElementSet element_set(const std::vector<std::uint8_t>& member) const;

  /// Makes this box one slab of a box split over processes (slab_partition.hpp): its grid is the slab's local
  /// grid, and the stepper and its stability estimates exchange ghost planes and sums through `halo`.
  void set_halo(std::shared_ptr<const Halo> halo);
  /// The exchange with the other slabs, or null for a whole box.
  const Halo* halo() const { return halo_.get(); }
  /// The parity of the whole box's x index of this box's first element column (0 for a whole box): the element
  /// loops colour by the whole box's parities, so that a slab adds the forces at each node in the whole box's
  /// order (and its results equal the whole box's bit for bit).
  std::size_t colour_x_offset() const { return colour_x_offset_; }

  /// The non-void elements of the x parity p (of the local ex) in the element row (ey, ez): the work of a row in
  /// the element loops, by which they split each colour between threads.
  std::uint32_t solid_in_row(std::size_t p, std::size_t ey, std::size_t ez) const {
    return solid_in_row_[p][ey + grid_.ney() * ez];
  }

  /// DOF index of component c (0 x, 1 y, 2 z) of grid node n.
  static std::size_t dof(std::size_t node, int c) { return 3 * node + std::size_t(c); }

 private:
  BoxGrid grid_;
  Gll gll_;
  std::vector<fem::Material> regions_;
  std::vector<std::uint16_t> region_;
  static constexpr std::uint32_t kUniform = 0xffffffffu;
  std::vector<std::uint32_t> layer_index_;                 // per element: kUniform or index into layered_
  std::vector<std::vector<std::uint16_t>> layered_;
  std::vector<double> mass_, dashpot_, spring_, layer_damping_;
  std::vector<std::uint8_t> layer_element_;
  double layer_thickness_ = 0;
  std::shared_ptr<const PerfectlyMatchedLayer> pml_;
  std::shared_ptr<const Halo> halo_;
  std::size_t colour_x_offset_ = 0;
  std::vector<std::uint8_t> fixed_;
  std::array<std::vector<std::uint32_t>, 2> solid_in_row_;  // per x parity, per (ey, ez) row
  bool has_beta_ = false;
};

}  // namespace roadvib::sem
