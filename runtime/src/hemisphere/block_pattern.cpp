// BlockPattern: symbolic assembly of the ground system's sparsity (see block_pattern.hpp).
#include "block_pattern.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace roadvib::hemisphere::detail {

BlockPattern::BlockPattern(const mesh::GroundMesh& mesh, const DofMap& dofs, bool volumes,
                           const std::vector<mesh::FaceRef>* faces)
    : dofs_(dofs) {
  const std::size_t n = dofs.n_reduced_nodes();
  // 1. The reduced nodes (ties expanded, repeats removed) of every group: element or face.
  std::vector<std::size_t> g_start{0}, g_nodes;
  auto add_group = [&](const std::size_t* nodes, int nn) {
    const std::size_t first = g_nodes.size();
    for (int a = 0; a < nn; ++a)
      for (std::size_t k = 0; k < dofs.n_masters(nodes[a]); ++k) g_nodes.push_back(dofs.master(nodes[a], k));
    std::sort(g_nodes.begin() + static_cast<long>(first), g_nodes.end());
    g_nodes.erase(std::unique(g_nodes.begin() + static_cast<long>(first), g_nodes.end()), g_nodes.end());
    g_start.push_back(g_nodes.size());
  };
  if (volumes)
    for (const mesh::ElementBlock* b : mesh.blocks())
      for (std::size_t e = 0; e < b->size(); ++e) add_group(b->nodes(e), mesh::nodes_per_element(b->type));
  if (faces)
    for (const auto& f : *faces) add_group(f.nodes.data(), f.n_nodes);
  const std::size_t n_groups = g_start.size() - 1;
  // 2. The groups of every reduced node (transpose, counting sort).
  std::vector<std::size_t> n_start(n + 1, 0), n_groups_of(g_nodes.size());
  for (std::size_t r : g_nodes) ++n_start[r + 1];
  for (std::size_t r = 0; r < n; ++r) n_start[r + 1] += n_start[r];
  {
    std::vector<std::size_t> fill(n_start.begin(), n_start.end() - 1);
    for (std::size_t g = 0; g < n_groups; ++g)
      for (std::size_t q = g_start[g]; q < g_start[g + 1]; ++q) n_groups_of[fill[g_nodes[q]]++] = g;
  }
  // 3. Neighbours of every node: the union of its groups' nodes, sorted.
  std::vector<std::size_t> stamp(n, static_cast<std::size_t>(-1));
  start_.assign(n + 1, 0);
  nbr_.reserve(g_nodes.size() * 4);
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t first = nbr_.size();
    for (std::size_t q = n_start[c]; q < n_start[c + 1]; ++q) {
      const std::size_t g = n_groups_of[q];
      for (std::size_t p = g_start[g]; p < g_start[g + 1]; ++p)
        if (stamp[g_nodes[p]] != c) {
          stamp[g_nodes[p]] = c;
          nbr_.push_back(g_nodes[p]);
        }
    }
    std::sort(nbr_.begin() + static_cast<long>(first), nbr_.end());
    start_[c + 1] = nbr_.size();
  }
  nbr_.shrink_to_fit();
  if (9 * n_blocks() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::length_error("BlockPattern: more nonzeros than Eigen's int indices hold");
}

std::size_t BlockPattern::slot(std::size_t row, std::size_t col) const {
  const auto b = nbr_.begin() + static_cast<long>(start_[col]), e = nbr_.begin() + static_cast<long>(start_[col + 1]);
  const auto it = std::lower_bound(b, e, row);
  if (it == e || *it != row) throw std::logic_error("BlockPattern: block outside the pattern");
  return static_cast<std::size_t>(it - nbr_.begin());
}

void BlockPattern::couplings(const std::size_t* nodes, int n, std::vector<Coupling>& out) const {
  out.clear();
  for (int b = 0; b < n; ++b)
    for (std::size_t kb = 0; kb < dofs_.n_masters(nodes[b]); ++kb) {
      const std::size_t col = dofs_.master(nodes[b], kb);
      const double wb = dofs_.weight(nodes[b], kb);
      for (int a = 0; a < n; ++a)
        for (std::size_t ka = 0; ka < dofs_.n_masters(nodes[a]); ++ka)
          out.push_back({a, b, wb * dofs_.weight(nodes[a], ka), slot(dofs_.master(nodes[a], ka), col), col});
    }
}

void BlockPattern::add_full(double* values, const std::vector<Coupling>& cs, int n, const double* Ae, double s) const {
  const int m = 3 * n;
  for (const Coupling& c : cs) {
    const double w = s * c.w;
    const std::size_t deg3 = 3 * (start_[c.col + 1] - start_[c.col]);
    double* v = values + full_index(c.slot, c.col, 0, 0);
    const double* A = Ae + (3 * c.a) * m + 3 * c.b;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) v[static_cast<std::size_t>(j) * deg3 + static_cast<std::size_t>(i)] += w * A[i * m + j];
  }
}

void BlockPattern::add_block_diagonal(double* values, const std::vector<Coupling>& cs, int n, const double* Me) const {
  const int m = 3 * n;
  for (const Coupling& c : cs) {
    const double v = c.w * Me[(3 * c.a) * m + 3 * c.b];
    const std::size_t deg = start_[c.col + 1] - start_[c.col];
    double* p = values + diagonal_index(c.slot, c.col, 0);
    p[0] += v;
    p[deg] += v;
    p[2 * deg] += v;
  }
}

void BlockPattern::full_matrix(SparseMatrix& A) const {
  const std::size_t n = start_.size() - 1;
  const long dim = static_cast<long>(3 * n);
  A.resize(dim, dim);
  A.resizeNonZeros(static_cast<long>(9 * n_blocks()));
  int* outer = A.outerIndexPtr();
  int* inner = A.innerIndexPtr();
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t deg = start_[c + 1] - start_[c];
    for (std::size_t j = 0; j < 3; ++j) {
      const std::size_t p0 = 9 * start_[c] + 3 * deg * j;
      outer[3 * c + j] = static_cast<int>(p0);
      for (std::size_t k = 0; k < deg; ++k)
        for (std::size_t i = 0; i < 3; ++i) inner[p0 + 3 * k + i] = static_cast<int>(3 * nbr_[start_[c] + k] + i);
    }
  }
  outer[3 * n] = static_cast<int>(9 * n_blocks());
  std::fill(A.valuePtr(), A.valuePtr() + 9 * n_blocks(), 0.0);
}

void BlockPattern::block_diagonal_matrix(SparseMatrix& A) const {
  const std::size_t n = start_.size() - 1;
  const long dim = static_cast<long>(3 * n);
  A.resize(dim, dim);
  A.resizeNonZeros(static_cast<long>(3 * n_blocks()));
  int* outer = A.outerIndexPtr();
  int* inner = A.innerIndexPtr();
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t deg = start_[c + 1] - start_[c];
    for (std::size_t i = 0; i < 3; ++i) {
      const std::size_t p0 = 3 * start_[c] + deg * i;
      outer[3 * c + i] = static_cast<int>(p0);
      for (std::size_t k = 0; k < deg; ++k) inner[p0 + k] = static_cast<int>(3 * nbr_[start_[c] + k] + i);
    }
  }
  outer[3 * n] = static_cast<int>(3 * n_blocks());
  std::fill(A.valuePtr(), A.valuePtr() + 3 * n_blocks(), 0.0);
}

}  // namespace roadvib::hemisphere::detail
