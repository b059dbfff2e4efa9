// Degrees of freedom of the ground step: 3 per mesh node (x, y, z), with the road-bottom nodes tied to
// the soil surface eliminated by the master-slave transformation u = T u_r (Cook et al., Concepts and
// Applications of FEA, 4th ed., section 9.2): a tied node's displacement is the soil face's shape functions
// at that node applied to the soil nodes (mesh::TieConstraint), so a linear field passes every tie exactly.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "roadvib/fem/linear_solver.hpp"
#include "roadvib/mesh/ground_mesh.hpp"

namespace roadvib::hemisphere {

using fem::SparseMatrix;

class DofMap {
 public:
  DofMap() = default;
  /// Throws std::logic_error if a tie's master node is itself tied or a node is tied twice.
  DofMap(std::size_t n_nodes, const std::vector<mesh::TieConstraint>& ties);

  std::size_t n_nodes() const { return offset_.empty() ? 0 : offset_.size() - 1; }
  std::size_t n_reduced_nodes() const { return n_reduced_; }
  /// Unknowns of the reduced system (3 per free node).
  long n_dofs() const { return static_cast<long>(3 * n_reduced_); }

  /// The reduced nodes that mesh node i depends on, and their weights (one entry of weight 1 if free).
  std::size_t n_masters(std::size_t i) const { return offset_[i + 1] - offset_[i]; }
  std::size_t master(std::size_t i, std::size_t k) const { return master_[offset_[i] + k]; }
  double weight(std::size_t i, std::size_t k) const { return weight_[offset_[i] + k]; }
  bool is_tied(std::size_t i) const { return reduced_of_node_[i] < 0; }
  /// Reduced node of a free mesh node, -1 for a tied one.
  long reduced_node(std::size_t i) const { return reduced_of_node_[i]; }

  /// u = T u_r: nodal values (3 per mesh node) from the reduced unknowns.
  Eigen::VectorXd expand(const Eigen::VectorXd& u_reduced) const;
  /// The reduced vector of a field given at every free node by value(node, direction) (tied nodes follow).
  template <class F>
  Eigen::VectorXd reduced_from_nodes(F value) const {
    Eigen::VectorXd u(n_dofs());
    for (std::size_t i = 0; i < n_nodes(); ++i)
      if (reduced_of_node_[i] >= 0)
        for (int d = 0; d < 3; ++d) u[3 * reduced_of_node_[i] + d] = value(i, d);
    return u;
  }

 private:
  std::size_t n_reduced_ = 0;
  std::vector<std::size_t> offset_, master_;
  std::vector<double> weight_;
  std::vector<long> reduced_of_node_;
};

}  // namespace roadvib::hemisphere
