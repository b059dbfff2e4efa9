// Domain decomposition of the spectral-element box into slabs along x (the road's direction, the longest
// axis), one per process: the grid is structured, so a geometric split by element columns is the partition
// (METIS is not needed). Each rank holds a box of its own elements plus one ghost element below them (the
// last element of the rank below), and its ghost node planes take their values from the ranks that own them
// after every step (Halo::update_ghosts): the forces on every owned node then come from elements the rank
// holds, so the step needs no sum of forces across ranks and every physical term (dashpots, absorbing layer,
// perfectly matched layer, band-limited damping, local time stepping) runs unchanged on the slab.
//
// Ownership (x node planes, N the order): rank r owns the planes [e_begin N, e_end N) of its elements
// [e_begin, e_end), the last rank also the box's last plane. Its local box spans the elements
// [e_begin - 1 (rank > 0), e_end): the ghost planes are the N planes of the ghost element below (owned by
// rank r - 1) and the last plane e_end N (owned by rank r + 1). Interior x faces of a slab are free faces:
// the ghost nodes' own forces are wrong there and are overwritten by the exchange.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "roadvib/sem/box_grid.hpp"

namespace roadvib::sem {

struct SlabLayout {
  int rank = 0, ranks = 1;
  int order = 4;
  std::size_t global_nex = 0;
  std::size_t e_begin = 0, e_end = 0;  ///< owned elements along x (global indices)
  std::size_t local_e_begin = 0;       ///< first element of the local box (e_begin - 1 above rank 0)
  std::size_t own_lo = 0, own_hi = 0;  ///< owned node planes along x, local indices [own_lo, own_hi)

  std::size_t local_nex() const { return e_end - local_e_begin; }
  std::size_t local_nxn() const { return local_nex() * std::size_t(order) + 1; }
  /// Global x node plane of a local one.
  std::size_t global_plane(std::size_t local_ix) const { return local_ix + local_e_begin * std::size_t(order); }
  bool owns_plane(std::size_t local_ix) const { return local_ix >= own_lo && local_ix < own_hi; }
  /// Whether a global x node plane lies in the local box, and its local index.
  bool local_plane(std::size_t global_ix, std::size_t& local_ix) const;
};

/// Rank `rank` of `ranks` slabs of nex element columns, split so that the columns each rank computes (its
/// own and, above rank 0, its ghost column) are as even as they can be. Throws std::invalid_argument when a
/// rank would own no column (nex < 2 ranks - 1).
SlabLayout slab_layout(std::size_t nex, int order, int rank, int ranks);

/// The grid of a rank's local box: the global grid's x edges of its elements, its interior x faces free.
BoxGrid slab_grid(const BoxGrid& global, const SlabLayout& s);

/// The entries of a per-element array (BoxGrid::element numbering) that belong to the local box, in the local
/// box's numbering.
template <class T>
std::vector<T> slab_elements(const BoxGrid& global, const SlabLayout& s, const std::vector<T>& per_element) {
  if (per_element.size() != global.n_elements()) throw std::invalid_argument("slab_elements: one entry per element");
  std::vector<T> out;
  out.reserve(s.local_nex() * global.ney() * global.nez());
  for (std::size_t ez = 0; ez < global.nez(); ++ez)
    for (std::size_t ey = 0; ey < global.ney(); ++ey)
      for (std::size_t ex = s.local_e_begin; ex < s.e_end; ++ex) out.push_back(per_element[global.element(ex, ey, ez)]);
  return out;
}

/// Local element index of a global one, or false when the element is not in the local box.
bool slab_element(const BoxGrid& global, const SlabLayout& s, std::size_t global_element, std::size_t& local_element);

/// Whether an absorbing layer of thickness L inside the global box's absorbing x faces stays within the
/// slabs that have those faces (the layer's profile is measured from a slab's own faces): the elements of
/// rank 1 and above begin at or beyond x_min + L, the owned elements below the last rank end at or before
/// x_max - L.
bool absorbing_layer_fits_slabs(const BoxGrid& global, const SlabLayout& s, double L);

/// The exchange between the slabs' processes: what the stepper and its stability estimates need of the
/// other ranks. The packing of node planes is here; the transport (MPI, or none) in the subclasses.
class Halo {
 public:
  /// The layout of this rank's slab of the box of grid `global`.
  Halo(SlabLayout layout, BoxGrid global);
  virtual ~Halo() = default;
  const SlabLayout& layout() const { return layout_; }
  /// The whole box's grid (where loads and receivers are located).
  const BoxGrid& global_grid() const { return global_; }
  /// The local node of a node of the whole box, or false when the node is not in the local box.
  bool local_node(std::size_t global_node, std::size_t& local) const;
  /// Whether this rank owns the element of the whole box with x index ex.
  bool owns_column(std::size_t ex) const { return ex >= layout_.e_begin && ex < layout_.e_end; }
  /// The rank that owns the element columns of x index ex.
  int column_owner(std::size_t ex) const;

  /// Overwrites the ghost node planes of v (three values per node of the local box, ElasticBox::dof order)
  /// with the values of the ranks that own them. Collective.
  void update_ghosts(double* v) const;
  /// The DOFs of one exchange of some nodes only, in the order both sides pack them.
  struct Pattern {
    std::vector<std::size_t> send_lower, send_upper, recv_lower, recv_upper;
  };
  /// The pattern of the flagged nodes of the exchanged planes: node_flag must hold this rank's flags at its
  /// owned nodes (what it sends) and the owners' flags at its ghosts (what it receives; exchange them first).
  Pattern pattern(const std::vector<std::uint8_t>& node_flag) const;
  /// The pattern of the upper ghost plane alone (each rank's first owned plane, sent down): what an owned
  /// element reads of a field that no element's force needs (the velocity the receivers interpolate).
  Pattern upper_plane_pattern() const;
  /// update_ghosts over a pattern's DOFs only. Collective.
  void update_ghosts(double* v, const Pattern& p) const;
  /// The number of values one update_ghosts call sends, over all ranks (the halo's size).
  std::size_t values_sent_per_update() const;
  /// update_ghosts calls so far and their wall-clock seconds on this rank (packing, messages, waiting).
  std::size_t updates() const { return updates_; }
  double update_seconds() const { return update_s_; }
  /// Whether DOF i of the local box belongs to this rank.
  bool owns_dof(std::size_t i) const { return layout_.owns_plane((i / 3) % nxn_); }

  /// Returns when every rank has called it.
  void barrier() const { (void)max(0.0); }
  /// Sum and maximum over the ranks. Collective.
  virtual double sum(double x) const = 0;
  /// Every entry summed over the ranks, on every rank. Collective.
  virtual void sum_in_place(std::vector<double>& x) const = 0;
  /// x of rank `root` on every rank (x has the same size on all). Collective.
  virtual void broadcast(std::vector<double>& x, int root) const = 0;
  virtual double max(double x) const = 0;
  /// Every rank's x on rank `root`, in rank order (empty on the other ranks; sizes may differ). Collective.
  virtual std::vector<std::vector<double>> gather(const std::vector<double>& x, int root) const = 0;
  /// Per entry: the sum over the ranks below this one (exclusive prefix), and over all ranks. Collective.
  virtual void scan(const std::vector<std::uint64_t>& mine, std::vector<std::uint64_t>& below,
                    std::vector<std::uint64_t>& total) const = 0;

 protected:
  /// Sends to_lower to rank - 1 and to_upper to rank + 1 and receives from_lower and from_upper from them
  /// (sizes agreed by the layout; empty where there is no neighbour).
  virtual void exchange(const std::vector<double>& to_lower, const std::vector<double>& to_upper,
                        std::vector<double>& from_lower, std::vector<double>& from_upper) const = 0;

 private:
  void pack(const double* v, std::size_t lo, std::size_t hi, std::vector<double>& buf) const;
  void unpack(double* v, std::size_t lo, std::size_t hi, const std::vector<double>& buf) const;
  SlabLayout layout_;
  BoxGrid global_;
  std::size_t nxn_, nyn_, nzn_;
  mutable std::vector<double> to_lower_, to_upper_, from_lower_, from_upper_;
  mutable std::size_t updates_ = 0;
  mutable double update_s_ = 0;
};

}  // namespace roadvib::sem
