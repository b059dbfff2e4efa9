// The mass-lumped P2+ system on the enriched quadratic hemisphere (see the header). The sparsity is that of
// node pairs sharing an element, built once as sorted neighbour lists; the matrices are filled in place in
// Eigen's compressed column layout with 3 x 3 blocks (column 3c + j of block column c holds rows 3r + i of
// its neighbours r in order, as in block_pattern.hpp).
#include "roadvib/hemisphere/p2plus_system.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <vector>

#include "element_access.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/mesh/kernels.hpp"

namespace roadvib::hemisphere {

namespace {

using fem::Shape;

/// One enriched element: its kernel, nodes (kernel order) and region.
struct Enriched {
  Shape shape;
  std::vector<std::size_t> nodes;
  int region;
};

/// The enriched mesh: node coordinates (mesh nodes first) and elements.
struct EnrichedMesh {
  std::vector<mesh::Vec3> nodes;
  std::vector<Enriched> elements;
  std::map<std::array<std::size_t, 4>, std::size_t> face_node;  // sorted corners (unused slots max) -> node
};

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

/// The node at reference point xi of the quadratic element (kernel q, nodes in kernel order), shared by
/// every element that names the same corners (key).
std::size_t shared_node(EnrichedMesh& em, std::array<std::size_t, 4> key, const fem::ElementKernel& q,
                        const std::vector<std::size_t>& qnodes, const double* xi) {
  std::sort(key.begin(), key.end());
  if (auto it = em.face_node.find(key); it != em.face_node.end()) return it->second;
  std::array<double, mesh::kMaxElementNodes> N{};
  q.shape_values(xi, N.data());
  mesh::Vec3 p{0, 0, 0};
  for (int a = 0; a < q.n_nodes; ++a)
    for (int i = 0; i < 3; ++i) p[std::size_t(i)] += N[std::size_t(a)] * em.nodes[qnodes[std::size_t(a)]][std::size_t(i)];
  const std::size_t id = em.nodes.size();
  em.nodes.push_back(p);
  if (key[0] != kNone) em.face_node[key] = id;
  return id;
}

EnrichedMesh enrich(const mesh::GroundMesh& m) {
  require(m.tet4.size() == 0 && m.wedge6.size() == 0 && m.hex8.size() == 0 && m.ties.empty(), "--order",
          "the mass-lumped P2+ elements need the quadratic mesh without a road (order 2: tet10 and wedge15)");
  EnrichedMesh em;
  em.nodes = m.nodes;
  const auto& tet15 = fem::element_kernel(Shape::tet15);
  const auto& wedge21 = fem::element_kernel(Shape::wedge21);
  const auto& tet10 = fem::element_kernel(Shape::tet10);
  const auto& wedge15 = fem::element_kernel(Shape::wedge15);
  // tet15's faces 013 123 203 021, then its centroid.
  const int tet_faces[4][3] = {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {0, 2, 1}};
  for (std::size_t e = 0; e < m.tet10.size(); ++e) {
    std::vector<std::size_t> q(m.tet10.nodes(e), m.tet10.nodes(e) + 10);
    Enriched el{Shape::tet15, q, m.tet10.region[e]};
    for (int f = 0; f < 4; ++f)
      el.nodes.push_back(shared_node(em, {q[std::size_t(tet_faces[f][0])], q[std::size_t(tet_faces[f][1])], q[std::size_t(tet_faces[f][2])], kNone},
                                     tet10, q, tet15.nodes_xi + 3 * (10 + f)));
    el.nodes.push_back(shared_node(em, {kNone, kNone, kNone, kNone}, tet10, q, tet15.nodes_xi + 3 * 14));
    em.elements.push_back(std::move(el));
  }
  // wedge21 (kernel order): the bottom and top triangles' centroids, the quadrilaterals 0143 1254 2035, the
  // centroid.
  const int wedge_faces[5][4] = {{0, 1, 2, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
  for (std::size_t e = 0; e < m.wedge15.size(); ++e) {
    std::vector<std::size_t> q(15);
    mesh::kernel_nodes(mesh::ElementType::wedge15, m.wedge15.nodes(e), q.data());
    Enriched el{Shape::wedge21, q, m.wedge15.region[e]};
    for (int f = 0; f < 5; ++f) {
      std::array<std::size_t, 4> key{kNone, kNone, kNone, kNone};
      for (int c = 0; c < 4; ++c)
        if (wedge_faces[f][c] >= 0) key[std::size_t(c)] = q[std::size_t(wedge_faces[f][c])];
      el.nodes.push_back(shared_node(em, key, wedge15, q, wedge21.nodes_xi + 3 * (15 + f)));
    }
    el.nodes.push_back(shared_node(em, {kNone, kNone, kNone, kNone}, wedge15, q, wedge21.nodes_xi + 3 * 20));
    em.elements.push_back(std::move(el));
  }
  return em;
}

/// The block pattern: sorted neighbours of every node (itself included).
struct Pattern {
  std::vector<std::size_t> start;  // n + 1
  std::vector<int> nbr;

  explicit Pattern(const EnrichedMesh& em) {
    std::vector<std::vector<int>> lists(em.nodes.size());
    for (const auto& el : em.elements)
      for (std::size_t a : el.nodes)
        for (std::size_t b : el.nodes) lists[a].push_back(int(b));
    start.assign(em.nodes.size() + 1, 0);
    for (std::size_t c = 0; c < lists.size(); ++c) {
      auto& l = lists[c];
      std::sort(l.begin(), l.end());
      l.erase(std::unique(l.begin(), l.end()), l.end());
      start[c + 1] = start[c] + l.size();
    }
    nbr.reserve(start.back());
    for (auto& l : lists) nbr.insert(nbr.end(), l.begin(), l.end()), std::vector<int>().swap(l);
  }
  /// A matrix with every block, values zero.
  SparseMatrix matrix() const {
    const auto n = Eigen::Index(3 * (start.size() - 1));
    SparseMatrix A(n, n);
    A.resizeNonZeros(Eigen::Index(9 * nbr.size()));
    int* outer = A.outerIndexPtr();
    int* inner = A.innerIndexPtr();
    std::size_t k = 0;
    for (std::size_t c = 0; c + 1 < start.size(); ++c)
      for (int j = 0; j < 3; ++j) {
        outer[3 * c + std::size_t(j)] = int(k);
        for (std::size_t s = start[c]; s < start[c + 1]; ++s)
          for (int i = 0; i < 3; ++i) inner[k++] = 3 * nbr[s] + i;
      }
    outer[n] = int(k);
    std::fill(A.valuePtr(), A.valuePtr() + k, 0.0);
    return A;
  }
  /// values += s Ae (3n x 3n row-major) at the element's nodes.
  void add(double* values, const std::vector<std::size_t>& nodes, const double* Ae, double s) const {
    const std::size_t n = nodes.size();
    for (std::size_t b = 0; b < n; ++b) {
      const std::size_t c = nodes[b], deg = start[c + 1] - start[c];
      for (std::size_t a = 0; a < n; ++a) {
        const auto it = std::lower_bound(nbr.begin() + long(start[c]), nbr.begin() + long(start[c + 1]), int(nodes[a]));
        const std::size_t k = std::size_t(it - (nbr.begin() + long(start[c])));
        for (int j = 0; j < 3; ++j) {
          double* col = values + 9 * start[c] + 3 * deg * std::size_t(j) + 3 * k;
          for (int i = 0; i < 3; ++i) col[i] += s * Ae[(3 * a + std::size_t(i)) * 3 * n + 3 * b + std::size_t(j)];
        }
      }
    }
  }
};

}  // namespace

P2PlusSystem assemble_p2plus_system(const mesh::GroundMesh& mesh, const RegionMaterials& mats, bool ring_dashpots) {
  const auto mat = region_material_list(mesh, mats);
  const EnrichedMesh em = enrich(mesh);
  P2PlusSystem out;
  out.n_mesh_nodes = mesh.nodes.size();
  out.n_added_nodes = em.nodes.size() - mesh.nodes.size();
  out.n_elements = em.elements.size();
  GroundSystem& sys = out.system;
  sys.dofs = DofMap(em.nodes.size(), {});
  const Pattern pattern(em);
  sys.K = pattern.matrix();
  sys.C = pattern.matrix();
  sys.M_lumped = Eigen::VectorXd::Zero(Eigen::Index(3 * em.nodes.size()));
  sys.region_volume_m3.assign(mesh.region_names.size(), 0.0);
  std::vector<double> X, Ke, ml;
  for (const auto& el : em.elements) {
    const auto& k = fem::element_kernel(el.shape);
    const auto n = std::size_t(k.n_nodes);
    X.resize(3 * n), Ke.resize(9 * n * n), ml.resize(n);
    for (std::size_t a = 0; a < n; ++a)
      for (int i = 0; i < 3; ++i) X[3 * a + std::size_t(i)] = em.nodes[el.nodes[a]][std::size_t(i)];
    const double V = k.volume(X.data());
    if (!(V > 0)) throw SolverError(fmt::format("{} element with non-positive volume {:g} m^3", k.name, V));
    sys.region_volume_m3[std::size_t(el.region)] += V;
    const fem::Material& m = *mat[std::size_t(el.region)];
    k.stiffness(X.data(), m.lambda_Pa(), m.mu_Pa(), Ke.data());
    pattern.add(sys.K.valuePtr(), el.nodes, Ke.data(), 1.0);
    if (m.beta_s > 0) pattern.add(sys.C.valuePtr(), el.nodes, Ke.data(), m.beta_s);
    k.mass_nodal(X.data(), m.rho_kg_m3, ml.data());
    for (std::size_t a = 0; a < n; ++a)
      for (int i = 0; i < 3; ++i) sys.M_lumped[Eigen::Index(3 * el.nodes[a]) + i] += ml[a];
  }
  if (ring_dashpots) {
    // The ring's outer faces (tri6 of the shell's wedge15) with their centroids: tri7, Lysmer-Kuhlemeyer.
    const auto& tri7 = fem::element_kernel(Shape::tri7);
    for (const auto& f : mesh.ring.faces) {
      require(f.n_nodes == 6, "--order", "the ring's faces must be quadratic triangles");
      std::array<std::size_t, 4> key{f.nodes[0], f.nodes[1], f.nodes[2], kNone};
      std::sort(key.begin(), key.end());
      const auto it = em.face_node.find(key);
      if (it == em.face_node.end()) throw std::logic_error("assemble_p2plus_system: a ring face without its centroid");
      std::vector<std::size_t> nodes(f.nodes.begin(), f.nodes.begin() + 6);
      nodes.push_back(it->second);
      X.resize(21), Ke.resize(21 * 21);
      for (std::size_t a = 0; a < 7; ++a)
        for (int i = 0; i < 3; ++i) X[3 * a + std::size_t(i)] = em.nodes[nodes[a]][std::size_t(i)];
      const fem::Material& m = *mat[std::size_t(detail::block_of(mesh, f.type).region[f.element])];
      tri7.dashpot(X.data(), m.rho_kg_m3 * m.cp_m_s(), m.rho_kg_m3 * m.cs_m_s(), Ke.data());
      pattern.add(sys.C.valuePtr(), nodes, Ke.data(), 1.0);
      ++sys.n_dashpot_faces;
    }
  }
  sys.C.prune([](const Eigen::Index&, const Eigen::Index&, const double& v) { return v != 0.0; });
  out.nodes = em.nodes;
  return out;
}

}  // namespace roadvib::hemisphere
