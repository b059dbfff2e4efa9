// Internal to roadvib_hemisphere: the sparsity of the assembled matrices, computed once from the element
// connectivity (3 x 3 blocks between reduced nodes that share an element or face, ties expanded), then
// values summed in place: one symbolic pass and direct additions instead of a sort and merge of every
// element entry (the classical FE assembly with a precomputed compressed pattern, e.g. Saad, Iterative
// Methods for Sparse Linear Systems, 2nd ed., section 2.3).
//
// Layout (Eigen column-major, int indices): block column c (reduced node c) has the sorted neighbour nodes
// nbr[start[c] .. start[c+1]), deg_c of them; in the full matrix scalar column 3c + j starts at
// 9 start[c] + 3 deg_c j and holds rows 3 r + i for each neighbour r in order, so entry (3r + i, 3c + j) is
// at 9 start[c] + 3 deg_c j + 3 k + i with r = nbr[start[c] + k]. A consistent mass is m (x) I3 per block
// (element_kernel.hpp; the ties act alike on x, y, z), so it gets the pattern of block diagonals only:
// column 3c + i holds rows 3 r + i, entry at 3 start[c] + deg_c i + k.
#pragma once

#include <cstddef>
#include <vector>

#include "roadvib/hemisphere/dof_map.hpp"

namespace roadvib::hemisphere::detail {

class BlockPattern {
 public:
  /// The pattern of the volume elements of `mesh` (if volumes) and of the given faces (may be null).
  BlockPattern(const mesh::GroundMesh& mesh, const DofMap& dofs, bool volumes, const std::vector<mesh::FaceRef>* faces);

  /// Number of 3 x 3 blocks.
  std::size_t n_blocks() const { return nbr_.size(); }
  /// Block index of (row, col), row and col reduced nodes; std::logic_error when not in the pattern.
  std::size_t slot(std::size_t row, std::size_t col) const;
  /// A becomes the matrix with every block full, all values zero (K, C). Filled in place: Eigen's sparse
  /// assignment from a returned matrix copies.
  void full_matrix(SparseMatrix& A) const;
  /// A becomes the matrix with the diagonal of every block only (a mass m (x) I3), all values zero.
  void block_diagonal_matrix(SparseMatrix& A) const;
  /// Value index in full_matrix() of entry (i, j) of block `slot` in column block col.
  std::size_t full_index(std::size_t slot, std::size_t col, int i, int j) const {
    return 9 * start_[col] + 3 * (start_[col + 1] - start_[col]) * static_cast<std::size_t>(j) + 3 * (slot - start_[col]) +
           static_cast<std::size_t>(i);
  }
  /// Value index in block_diagonal_matrix() of component i of block `slot` in column block col.
  std::size_t diagonal_index(std::size_t slot, std::size_t col, int i) const {
    return 3 * start_[col] + (start_[col + 1] - start_[col]) * static_cast<std::size_t>(i) + (slot - start_[col]);
  }

  /// The blocks of one element or face through the ties: for local nodes a, b and masters ka, kb of theirs,
  /// the weight w_a w_b, the block slot and its column. Computed once per element, used for K, C and M.
  struct Coupling {
    int a, b;
    double w;
    std::size_t slot, col;
  };
  void couplings(const std::size_t* nodes, int n, std::vector<Coupling>& out) const;
  /// values += s T^T A_e T for a row-major 3n x 3n element matrix (full pattern).
  void add_full(double* values, const std::vector<Coupling>& cs, int n, const double* Ae, double s) const;
  /// values += T^T (m_e (x) I3) T, m_e(a, b) = Me(3a, 3b) of a row-major 3n x 3n mass (block-diagonal pattern).
  void add_block_diagonal(double* values, const std::vector<Coupling>& cs, int n, const double* Me) const;

 private:
  const DofMap& dofs_;
  std::vector<std::size_t> start_, nbr_;
};

}  // namespace roadvib::hemisphere::detail
