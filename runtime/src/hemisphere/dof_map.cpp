// DofMap: master-slave elimination of the road-soil ties (see dof_map.hpp).
#include "roadvib/hemisphere/dof_map.hpp"

#include <stdexcept>
#include <string>

namespace roadvib::hemisphere {

DofMap::DofMap(std::size_t n_nodes, const std::vector<mesh::TieConstraint>& ties) {
  std::vector<const mesh::TieConstraint*> tie_of(n_nodes, nullptr);
  for (const auto& t : ties) {
    if (t.node >= n_nodes) throw std::logic_error("DofMap: tied node out of range");
    if (tie_of[t.node]) throw std::logic_error("DofMap: node " + std::to_string(t.node) + " tied twice");
    tie_of[t.node] = &t;
  }
  reduced_of_node_.assign(n_nodes, -1);
  for (std::size_t i = 0; i < n_nodes; ++i)
    if (!tie_of[i]) reduced_of_node_[i] = static_cast<long>(n_reduced_++);
  offset_.assign(n_nodes + 1, 0);
  for (std::size_t i = 0; i < n_nodes; ++i) {
    if (const auto* t = tie_of[i]) {
      for (int j = 0; j < t->n; ++j) {
        const std::size_t m = t->soil_node[static_cast<std::size_t>(j)];
        if (m >= n_nodes || reduced_of_node_[m] < 0)
          throw std::logic_error("DofMap: master node " + std::to_string(m) + " of tied node " + std::to_string(i) +
                                 " is not free");
        master_.push_back(static_cast<std::size_t>(reduced_of_node_[m]));
        weight_.push_back(t->weight[static_cast<std::size_t>(j)]);
      }
    } else {
      master_.push_back(static_cast<std::size_t>(reduced_of_node_[i]));
      weight_.push_back(1.0);
    }
    offset_[i + 1] = master_.size();
  }
}

Eigen::VectorXd DofMap::expand(const Eigen::VectorXd& ur) const {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<long>(3 * n_nodes()));
  for (std::size_t i = 0; i < n_nodes(); ++i)
    for (std::size_t k = offset_[i]; k < offset_[i + 1]; ++k)
      for (int d = 0; d < 3; ++d)
        u[static_cast<long>(3 * i) + d] += weight_[k] * ur[static_cast<long>(3 * master_[k]) + d];
  return u;
}

}  // namespace roadvib::hemisphere
