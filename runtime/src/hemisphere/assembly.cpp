// Assembly of K, M, C over a GroundMesh on the reduced unknowns (see assembly.hpp). Each element matrix
// A_e (3n x 3n, generated kernel) is added through the tie transformation: for local nodes a, b with
// masters (r_a, w_a), (r_b, w_b), A_r(3 r_a + i, 3 r_b + j) += w_a w_b A_e(3a + i, 3b + j), which is T^T A T,
// in place into the pattern computed once from the connectivity (block_pattern.hpp).
#include "roadvib/hemisphere/assembly.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "block_pattern.hpp"
#include "element_access.hpp"
#include "roadvib/common/error.hpp"

namespace roadvib::hemisphere {

namespace {

/// Drops the entries that stayed exactly zero (C where beta = 0; a dashpot's zero couplings).
void drop_zeros(SparseMatrix& A) {
  A.prune([](const Eigen::Index&, const Eigen::Index&, const double& v) { return v != 0.0; });
}

void add_dashpots(double* values, const detail::BlockPattern& pattern, const mesh::GroundMesh& mesh,
                  const std::vector<mesh::FaceRef>& faces, const std::vector<const fem::Material*>& mat) {
  std::vector<double> X, Ce;
  std::vector<detail::BlockPattern::Coupling> cs;
  for (const auto& f : faces) {
    const auto& k = mesh::face_kernel_of(f.n_nodes);
    const auto& owner = detail::block_of(mesh, f.type);
    const fem::Material& m = *mat[static_cast<std::size_t>(owner.region[f.element])];
    X.resize(static_cast<std::size_t>(3 * f.n_nodes));
    Ce.resize(static_cast<std::size_t>(9 * f.n_nodes * f.n_nodes));
    detail::gather(mesh, f.nodes.data(), f.n_nodes, X.data());
    // Lysmer & Kuhlemeyer (1969): normal impedance rho Cp, tangential rho Cs per unit area.
    k.dashpot(X.data(), m.rho_kg_m3 * m.cp_m_s(), m.rho_kg_m3 * m.cs_m_s(), Ce.data());
    pattern.couplings(f.nodes.data(), f.n_nodes, cs);
    pattern.add_full(values, cs, f.n_nodes, Ce.data(), 1.0);
  }
}

/// HRZ lumping (Hinton, Rock & Zienkiewicz, Earthquake Eng. Struct. Dyn. 4 (1976) 245): the diagonal of the
/// consistent mass scaled so that the element's total mass is kept, m_a = M_aa m_e / sum_b M_bb (per
/// component; the mass is isotropic, so the x component serves). Positive wherever M_aa > 0, i.e. for the
/// tet10 and wedge15 whose row sums are not.
void hrz_lumped(const double* Me, int n, double* ml) {
  const int m = 3 * n;
  double diag = 0, total = 0;
  for (int a = 0; a < n; ++a) {
    diag += Me[(3 * a) * m + 3 * a];
    for (int b = 0; b < n; ++b) total += Me[(3 * a) * m + 3 * b];
  }
  for (int a = 0; a < n; ++a) ml[a] = Me[(3 * a) * m + 3 * a] * total / diag;
}

}  // namespace

std::vector<const fem::Material*> region_material_list(const mesh::GroundMesh& mesh, const RegionMaterials& mats) {
  std::vector<const fem::Material*> out;
  for (const auto& name : mesh.region_names) {
    auto it = mats.find(name);
    if (it == mats.end()) throw InputError("material " + name, "no material given for this region of the mesh");
    out.push_back(&it->second);
  }
  return out;
}

GroundSystem assemble_ground_system(const mesh::GroundMesh& mesh, const RegionMaterials& mats,
                                    const AssemblyOptions& options) {
  const auto mat = region_material_list(mesh, mats);
  GroundSystem sys;
  sys.dofs = DofMap(mesh.nodes.size(), mesh.ties);
  // The ring faces are faces of shell elements: the volume pattern holds them. C gets the full pattern only
  // when some region has beta > 0; otherwise it is the dashpots alone, on the ring faces' pattern.
  bool damped = false;
  for (const auto* m : mat) damped = damped || m->beta_s > 0;
  const detail::BlockPattern pattern(mesh, sys.dofs, true, nullptr);
  pattern.full_matrix(sys.K);
  pattern.block_diagonal_matrix(sys.M);
  if (damped) pattern.full_matrix(sys.C);
  double *K = sys.K.valuePtr(), *M = sys.M.valuePtr(), *C = damped ? sys.C.valuePtr() : nullptr;
  std::vector<double> m_nodes(mesh.nodes.size(), 0.0);
  sys.region_volume_m3.assign(mesh.region_names.size(), 0.0);
  std::vector<double> X, Ke, Me, ml;
  std::vector<std::size_t> nodes;
  std::vector<detail::BlockPattern::Coupling> cs;
  for (const mesh::ElementBlock* b : mesh.blocks()) {
    if (b->size() == 0) continue;
    const auto& k = mesh::kernel_of(b->type);
    const int nn = k.n_nodes;
    X.resize(static_cast<std::size_t>(3 * nn));
    Ke.resize(static_cast<std::size_t>(9 * nn * nn));
    Me.resize(Ke.size());
    ml.resize(static_cast<std::size_t>(nn));
    nodes.resize(static_cast<std::size_t>(nn));
    for (std::size_t e = 0; e < b->size(); ++e) {
      mesh::kernel_nodes(b->type, b->nodes(e), nodes.data());
      const fem::Material& m = *mat[static_cast<std::size_t>(b->region[e])];
      detail::gather(mesh, nodes.data(), nn, X.data());
      // Signed volume in the kernel's node order: only a tangled or flat element has V <= 0.
      const double V = k.volume(X.data());
      if (!(V > 0))
        throw SolverError(fmt::format("{} element {} of region {} is inverted or flat (signed volume {:g} m^3)", k.name,
                                      e, mesh.region_names[static_cast<std::size_t>(b->region[e])], V));
      sys.region_volume_m3[static_cast<std::size_t>(b->region[e])] += V;
      k.stiffness(X.data(), m.lambda_Pa(), m.mu_Pa(), Ke.data());
      k.mass(X.data(), m.rho_kg_m3, Me.data());
      pattern.couplings(nodes.data(), nn, cs);
      pattern.add_full(K, cs, nn, Ke.data(), 1.0);
      pattern.add_block_diagonal(M, cs, nn, Me.data());
      if (m.beta_s > 0) pattern.add_full(C, cs, nn, Ke.data(), m.beta_s);  // C = beta K (paper eq. 2)
      if (options.lumped_mass) {
        if (k.mass_lumped)
          k.mass_lumped(X.data(), m.rho_kg_m3, ml.data());  // row sums (tet4, wedge6, hex8)
        else
          hrz_lumped(Me.data(), nn, ml.data());  // tet10, wedge15
        for (int a = 0; a < nn; ++a) m_nodes[nodes[static_cast<std::size_t>(a)]] += ml[static_cast<std::size_t>(a)];
      }
    }
  }
  if (options.ring_dashpots) {
    if (damped)
      add_dashpots(C, pattern, mesh, mesh.ring.faces, mat);
    else {
      SparseMatrix D = assemble_face_dashpots(mesh, sys.dofs, mesh.ring.faces, mat);
      sys.C.swap(D);
    }
    sys.n_dashpot_faces = mesh.ring.faces.size();
  } else if (!damped) {
    sys.C = SparseMatrix(sys.dofs.n_dofs(), sys.dofs.n_dofs());
  }
  if (damped) drop_zeros(sys.C);
  if (options.lumped_mass) {
    // The mass of a tied node goes to its masters. Row sums of T^T diag(m) T give w_k m (the weights sum to
    // one), positive for tri3 ties; the tri6 weights can be negative inside the face, so there the diagonal
    // w_k^2 m is scaled to keep m (HRZ again): w_k^2 m / sum_j w_j^2.
    Eigen::VectorXd ml_r = Eigen::VectorXd::Zero(sys.dofs.n_dofs());
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
      const std::size_t nm = sys.dofs.n_masters(i);
      double w_min = 1, w2 = 0;
      for (std::size_t k = 0; k < nm; ++k) {
        w_min = std::min(w_min, sys.dofs.weight(i, k));
        w2 += sys.dofs.weight(i, k) * sys.dofs.weight(i, k);
      }
      for (std::size_t k = 0; k < nm; ++k) {
        const double w = sys.dofs.weight(i, k), share = w_min >= 0 ? w : w * w / w2;
        ml_r.segment<3>(static_cast<long>(3 * sys.dofs.master(i, k))).array() += share * m_nodes[i];
      }
    }
    sys.M_lumped = std::move(ml_r);
  }
  return sys;
}

SparseMatrix assemble_face_dashpots(const mesh::GroundMesh& mesh, const DofMap& dofs,
                                    const std::vector<mesh::FaceRef>& faces,
                                    const std::vector<const fem::Material*>& region_material) {
  const detail::BlockPattern pattern(mesh, dofs, false, &faces);
  SparseMatrix A;
  pattern.full_matrix(A);
  add_dashpots(A.valuePtr(), pattern, mesh, faces, region_material);
  drop_zeros(A);
  return A;
}

Eigen::VectorXd point_force(const DofMap& dofs, std::size_t node, const std::array<double, 3>& F_N) {
  if (node >= dofs.n_nodes()) throw std::out_of_range("point_force: node out of range");
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs.n_dofs());
  for (std::size_t k = 0; k < dofs.n_masters(node); ++k)
    for (int d = 0; d < 3; ++d)
      f[static_cast<long>(3 * dofs.master(node, k)) + d] += dofs.weight(node, k) * F_N[static_cast<std::size_t>(d)];
  return f;
}

Eigen::VectorXd traction_load(const mesh::GroundMesh& mesh, const DofMap& dofs,
                              const std::vector<mesh::FaceRef>& faces, const std::array<double, 3>& t_Pa) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs.n_dofs());
  std::vector<double> X, fe;
  for (const auto& face : faces) {
    const auto& k = mesh::face_kernel_of(face.n_nodes);
    X.resize(static_cast<std::size_t>(3 * face.n_nodes));
    fe.resize(X.size());
    detail::gather(mesh, face.nodes.data(), face.n_nodes, X.data());
    k.traction_load(X.data(), t_Pa.data(), fe.data());
    for (int a = 0; a < face.n_nodes; ++a) {
      const std::size_t node = face.nodes[static_cast<std::size_t>(a)];
      for (std::size_t kk = 0; kk < dofs.n_masters(node); ++kk)
        for (int d = 0; d < 3; ++d)
          f[static_cast<long>(3 * dofs.master(node, kk)) + d] += dofs.weight(node, kk) * fe[static_cast<std::size_t>(3 * a + d)];
    }
  }
  return f;
}

}  // namespace roadvib::hemisphere
