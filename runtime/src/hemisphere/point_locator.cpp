// PointLocator: a uniform grid of cells over the mesh's bounding box, each element listed in every cell its
// bounding box overlaps (about one element per cell); a query tests the elements of its cell by the inverse
// isoparametric map x(xi) = sum_a N_a(xi) X_a = p, solved by Newton's method (Zienkiewicz & Taylor, The FEM,
// vol. 1, section 9.3 on isoparametric maps) from the reference centroid, then the kernel's inside test of
// its reference element.
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "element_access.hpp"
#include "roadvib/hemisphere/receivers.hpp"

namespace roadvib::hemisphere {

namespace {

constexpr double kInsideTol = 1e-9;

/// Newton on x(xi) = p; returns false when it does not converge (a point far outside a distorted element).
bool inverse_map(const fem::ElementKernel& k, const double* X, const mesh::Vec3& p, std::array<double, 3>& xi) {
  double N[20], dN[60];
  for (int j = 0; j < 3; ++j) xi[static_cast<std::size_t>(j)] = k.centre[j];
  for (int it = 0; it < 30; ++it) {
    k.shape_values(xi.data(), N);
    k.shape_gradients(xi.data(), dN);
    Eigen::Vector3d r;
    Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 3; ++i) r[i] = p[static_cast<std::size_t>(i)];
    for (int a = 0; a < k.n_nodes; ++a)
      for (int i = 0; i < 3; ++i) {
        r[i] -= N[a] * X[3 * a + i];
        for (int j = 0; j < 3; ++j) J(i, j) += X[3 * a + i] * dN[3 * a + j];
      }
    const Eigen::Vector3d d = J.partialPivLu().solve(r);
    if (!d.allFinite()) return false;
    for (int j = 0; j < 3; ++j) xi[static_cast<std::size_t>(j)] += d[j];
    if (std::abs(xi[0]) > 10 || std::abs(xi[1]) > 10 || std::abs(xi[2]) > 10) return false;
    if (d.norm() < 1e-12) return true;  // reference coordinates are O(1)
  }
  return false;
}

}  // namespace

PointLocator::PointLocator(const mesh::GroundMesh& mesh) : mesh_(mesh) {
  std::array<double, 3> hi{};
  lo_.fill(1e300);
  hi.fill(-1e300);
  for (const auto& p : mesh.nodes)
    for (std::size_t k = 0; k < 3; ++k) lo_[k] = std::min(lo_[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  const double n_el = static_cast<double>(std::max<std::size_t>(mesh.n_elements(), 1));
  const double vol = std::max((hi[0] - lo_[0]) * (hi[1] - lo_[1]) * (hi[2] - lo_[2]), 1e-300);
  const double h = std::cbrt(vol / n_el);
  for (std::size_t k = 0; k < 3; ++k) {
    dims_[k] = std::clamp(static_cast<long>(std::ceil((hi[k] - lo_[k]) / h)), 1L, 2000L);
    cell_[k] = std::max((hi[k] - lo_[k]) / static_cast<double>(dims_[k]), 1e-300);
  }
  auto cell_range = [&](const mesh::ElementBlock& b, std::size_t e, std::array<long, 3>& c0, std::array<long, 3>& c1) {
    std::array<double, 3> a{1e300, 1e300, 1e300}, z{-1e300, -1e300, -1e300};
    for (int i = 0; i < mesh::nodes_per_element(b.type); ++i)
      for (std::size_t k = 0; k < 3; ++k) {
        a[k] = std::min(a[k], mesh.nodes[b.nodes(e)[i]][k]);
        z[k] = std::max(z[k], mesh.nodes[b.nodes(e)[i]][k]);
      }
    for (std::size_t k = 0; k < 3; ++k) {
      c0[k] = std::clamp(static_cast<long>(std::floor((a[k] - lo_[k]) / cell_[k])), 0L, dims_[k] - 1);
      c1[k] = std::clamp(static_cast<long>(std::floor((z[k] - lo_[k]) / cell_[k])), 0L, dims_[k] - 1);
    }
  };
  const std::size_t n_cells = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
  std::vector<std::size_t> count(n_cells + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      start_.assign(n_cells + 1, 0);
      for (std::size_t c = 0; c < n_cells; ++c) start_[c + 1] = start_[c] + count[c];
      items_.resize(start_[n_cells]);
      std::fill(count.begin(), count.end(), 0);
    }
    const auto blocks = mesh.blocks();
    for (std::size_t bi = 0; bi < blocks.size(); ++bi)
      for (std::size_t e = 0; e < blocks[bi]->size(); ++e) {
        std::array<long, 3> c0{}, c1{};
        cell_range(*blocks[bi], e, c0, c1);
        for (long i = c0[0]; i <= c1[0]; ++i)
          for (long j = c0[1]; j <= c1[1]; ++j)
            for (long k = c0[2]; k <= c1[2]; ++k) {
              const std::size_t c = static_cast<std::size_t>((i * dims_[1] + j) * dims_[2] + k);
              if (pass == 1) items_[start_[c] + count[c]] = {static_cast<unsigned char>(bi), e};
              ++count[c];
            }
      }
  }
}

std::optional<PointLocation> PointLocator::locate(const mesh::Vec3& p) const {
  std::array<long, 3> c{};
  for (std::size_t k = 0; k < 3; ++k) {
    const double s = (p[k] - lo_[k]) / cell_[k];
    if (!(s >= -1e-9 * static_cast<double>(dims_[k])) || !(s <= static_cast<double>(dims_[k]) * (1 + 1e-9))) return std::nullopt;
    c[k] = std::clamp(static_cast<long>(std::floor(s)), 0L, dims_[k] - 1);
  }
  const std::size_t cell = static_cast<std::size_t>((c[0] * dims_[1] + c[1]) * dims_[2] + c[2]);
  const auto blocks = mesh_.blocks();
  double X[60];
  for (std::size_t q = start_[cell]; q < start_[cell + 1]; ++q) {
    const mesh::ElementBlock& b = *blocks[items_[q].block];
    const auto& k = mesh::kernel_of(b.type);
    detail::gather(mesh_, b.nodes(items_[q].element), k.n_nodes, X);
    PointLocation loc{b.type, items_[q].element, {}};
    if (inverse_map(k, X, p, loc.xi) && k.contains(loc.xi.data(), kInsideTol)) return loc;
  }
  return std::nullopt;
}

}  // namespace roadvib::hemisphere
