// Assembly checks on the mixed mesh (tet4 interior, wedge6 shell, hex8 road tied on top; and order 2):
// patch test (rigid modes give K u = 0, a linear field gives the exact strain energy
// 1/2 sum_r V_r (lambda tr(e)^2 + 2 mu e:e) and no force at interior nodes of straight-sided elements), total mass = sum rho V
// (road volumes exact boxes, soil against the hemisphere), the Lysmer-Kuhlemeyer dashpot totals
// (flat face: rho Cp A normal, rho Cs A tangential; hemisphere: int n n^T dA = (2 pi R^2 / 3) I),
// C = beta K + dashpots, consistent loads (total force of a traction = t A); the displacement patch test
// through the tie (linear field prescribed on the boundary, solved inside, uniform strain and stress in
// every tetrahedron, prism and hexahedron); lumped masses (row sums, and HRZ for tet10 against its closed form).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include <Eigen/Dense>

#include "roadvib/common/error.hpp"
#include "roadvib/fem/element_kernel.hpp"
#include "roadvib/hemisphere/assembly.hpp"
#include "small_meshes.hpp"
// White-box: the kernel node order of the mesher's wedges (internal header of roadvib_hemisphere).
#include "../../runtime/src/hemisphere/element_access.hpp"

using namespace roadvib;
using namespace roadvib::hemisphere;

namespace {

const mesh::GroundMesh& mixed_mesh(int order) {
  // Built on first use only (each test case runs in its own process under CTest).
  if (order == 1) {
    static const mesh::GroundMesh m1 = mesh::build_ground_mesh(test::small_spec(1, true));
    return m1;
  }
  static const mesh::GroundMesh m2 = mesh::build_ground_mesh(test::small_spec(2, true));
  return m2;
}

// Unit vector of direction d over every reduced node.
Eigen::VectorXd translation(const DofMap& dofs, int d) {
  return dofs.reduced_from_nodes([d](std::size_t, int k) { return k == d ? 1.0 : 0.0; });
}

constexpr double kBeta = 2.5e-3;  // s

/// The mixed mesh with a different material per region (damped, ring dashpots, lumped mass), assembled once.
const GroundSystem& varied_system(int order) {
  if (order == 1) {
    static const GroundSystem s1 = assemble_ground_system(mixed_mesh(1), test::varied_materials(mixed_mesh(1), kBeta));
    return s1;
  }
  static const GroundSystem s2 = assemble_ground_system(mixed_mesh(2), test::varied_materials(mixed_mesh(2), kBeta));
  return s2;
}

const fem::Material& soil() {
  static const auto mat = fem::Material::from_speeds("soil", 150, 300, 1900, 0, "soil");
  return mat;
}

/// One undamped material everywhere, ring dashpots.
const GroundSystem& uniform_system(int order) {
  if (order == 1) {
    static const GroundSystem s1 = assemble_ground_system(mixed_mesh(1), test::uniform_materials(mixed_mesh(1), soil()));
    return s1;
  }
  static const GroundSystem s2 = assemble_ground_system(mixed_mesh(2), test::uniform_materials(mixed_mesh(2), soil()));
  return s2;
}

double max_abs_diag(const SparseMatrix& A) { return A.diagonal().cwiseAbs().maxCoeff(); }

const double kB[3][3] = {{1.1e-3, 0.4e-3, -0.7e-3}, {-0.2e-3, 0.6e-3, 0.9e-3}, {0.5e-3, -1.3e-3, 0.8e-3}};

Eigen::VectorXd linear_field(const mesh::GroundMesh& m, const DofMap& dofs) {
  return dofs.reduced_from_nodes([&](std::size_t i, int r) {
    const auto& x = m.nodes[i];
    return 0.01 * (r + 1) + kB[r][0] * x[0] + kB[r][1] * x[1] + kB[r][2] * x[2];
  });
}

double energy_density(const fem::Material& mat) {
  double e[3][3], tr = 0, ee = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e[i][j] = 0.5 * (kB[i][j] + kB[j][i]);
  for (int i = 0; i < 3; ++i) tr += e[i][i];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) ee += e[i][j] * e[i][j];
  return 0.5 * (mat.lambda_Pa() * tr * tr + 2 * mat.mu_Pa() * ee);  // linear elasticity, W = 1/2 sigma:eps
}

}  // namespace

class GroundAssembly : public ::testing::TestWithParam<int> {};

TEST_P(GroundAssembly, RigidModesHaveNoStiffness) {
  const auto& m = mixed_mesh(GetParam());
  ASSERT_GT(m.hex8.size(), 0u);
  ASSERT_GT(m.ties.size(), 0u);
  const GroundSystem& sys = varied_system(GetParam());
  const double kmax = max_abs_diag(sys.K);
  for (int d = 0; d < 3; ++d) {
    const Eigen::VectorXd u = translation(sys.dofs, d);
    EXPECT_LT((sys.K * u).cwiseAbs().maxCoeff(), 1e-10 * kmax) << "translation " << d;
  }
  // Rotation about z through (1, 2, 0): u = omega x (x - c), infinitesimal.
  const Eigen::VectorXd rot = sys.dofs.reduced_from_nodes([&](std::size_t i, int r) {
    const double x = m.nodes[i][0] - 1, y = m.nodes[i][1] - 2;
    return r == 0 ? -y : r == 1 ? x : 0.0;
  });
  EXPECT_LT((sys.K * rot).cwiseAbs().maxCoeff(), 1e-10 * kmax * 8);
}

TEST_P(GroundAssembly, LinearFieldHasExactStrainEnergy) {
  const auto& m = mixed_mesh(GetParam());
  const auto mats = test::varied_materials(m, kBeta);
  const GroundSystem& sys = varied_system(GetParam());
  const Eigen::VectorXd u = linear_field(m, sys.dofs);
  double exact = 0;
  for (std::size_t r = 0; r < m.region_names.size(); ++r)
    exact += sys.region_volume_m3[r] * energy_density(mats.at(m.region_names[r]));
  // Straight-sided elements (order 1) integrate it exactly. Quadratic elements with a face on the spheres are
  // curved, and their stiffness rule (exact for affine elements) then differs from the volume rule: measured
  // 8.7e-10 relative on this mesh, hence 1e-8 there (a missing element or a wrong material is > 1e-3).
  const double tol = GetParam() == 1 ? 1e-10 : 1e-8;
  EXPECT_NEAR(0.5 * u.dot(sys.K * u), exact, tol * exact);
}

/// Nodes where a linear field does not leave K u = 0 with one material: those on a boundary or tied face and,
/// for order 2, every node of an element with a face on the inner or outer sphere (curved: mid-edge nodes on
/// the sphere; their rules are exact only on straight-sided elements, element_kernel.hpp).
std::set<std::size_t> loaded_nodes(const mesh::GroundMesh& m, int order) {
  std::set<std::size_t> boundary;
  for (const char* set : {"free_surface", "road_top", "road_bottom", "soil_under_road", "infinite_ring"})
    for (const auto& f : m.face_sets.at(set))
      for (int j = 0; j < f.n_nodes; ++j) boundary.insert(f.nodes[static_cast<std::size_t>(j)]);
  if (order == 2) {
    std::set<std::size_t> on_sphere;
    for (const char* set : {"shell_interface", "infinite_ring"})
      for (const auto& f : m.face_sets.at(set))
        for (int j = 0; j < f.n_nodes; ++j) on_sphere.insert(f.nodes[static_cast<std::size_t>(j)]);
    for (const auto* b : m.blocks())
      for (std::size_t e = 0; e < b->size(); ++e) {
        const int n = mesh::nodes_per_element(b->type);
        bool touches = false;
        for (int a = 0; a < n; ++a) touches = touches || on_sphere.count(b->nodes(e)[a]);
        if (touches)
          for (int a = 0; a < n; ++a) boundary.insert(b->nodes(e)[a]);
      }
  }
  return boundary;
}

TEST_P(GroundAssembly, LinearFieldLeavesInteriorNodesUnloaded) {
  // One material: a constant stress is in equilibrium, so K u vanishes at every node that lies on no
  // boundary or tied face (this includes the tetrahedron-prism interface, shell_interface, and the soil
  // layer interfaces).
  const auto& m = mixed_mesh(GetParam());
  const GroundSystem& sys = uniform_system(GetParam());
  const std::set<std::size_t> boundary = loaded_nodes(m, GetParam());
  const Eigen::VectorXd r = sys.K * linear_field(m, sys.dofs);
  const double scale = max_abs_diag(sys.K) * 1e-3 * 10;  // |K| |B| |x|
  std::size_t checked = 0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    if (boundary.count(i) || sys.dofs.is_tied(i)) continue;
    ++checked;
    const long k = 3 * sys.dofs.reduced_node(i);
    ASSERT_LT(r.segment<3>(k).cwiseAbs().maxCoeff(), 1e-10 * scale) << "node " << i;
  }
  EXPECT_GT(checked, 100u);
}

fem::Shape shape_of(mesh::ElementType t) {
  switch (t) {
    case mesh::ElementType::tet4: return fem::Shape::tet4;
    case mesh::ElementType::tet10: return fem::Shape::tet10;
    case mesh::ElementType::wedge6: return fem::Shape::wedge6;
    case mesh::ElementType::wedge15: return fem::Shape::wedge15;
    case mesh::ElementType::hex8: return fem::Shape::hex8;
  }
  return fem::Shape::tet4;
}

TEST_P(GroundAssembly, PatchTestThroughTheTieReproducesTheLinearFieldAndItsStress) {
  // Displacement patch test (Zienkiewicz & Taylor, The FEM, vol. 1, section 10.3, test A/B) on the mixed mesh:
  // the linear field is prescribed at the nodes of loaded_nodes (outer boundary, the tied pair; order 2 also
  // the curved elements) and K_ii u_i = -K_ib u_b is solved for every other node, tetrahedra, prisms and road
  // hexahedra together, with the road's bottom tied to the soil (u = T u_r). Every node must get the linear
  // field and every element its uniform strain and stress sigma = lambda tr(e) I + 2 mu e.
  const int order = GetParam();
  const auto& m = mixed_mesh(order);
  const GroundSystem& sys = uniform_system(order);
  const std::set<std::size_t> fixed_nodes = loaded_nodes(m, order);
  const long n = sys.dofs.n_dofs();
  std::vector<int> free_index(static_cast<std::size_t>(n), -1);
  int n_free = 0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (!sys.dofs.is_tied(i) && !fixed_nodes.count(i))
      for (int d = 0; d < 3; ++d) free_index[static_cast<std::size_t>(3 * sys.dofs.reduced_node(i) + d)] = n_free++;
  ASSERT_GT(n_free, 300);
  const Eigen::VectorXd u_lin = linear_field(m, sys.dofs);
  Eigen::VectorXd u_b = u_lin;
  for (long k = 0; k < n; ++k)
    if (free_index[static_cast<std::size_t>(k)] >= 0) u_b[k] = 0;
  const Eigen::VectorXd r = -(sys.K * u_b);
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd rhs(n_free);
  for (long c = 0; c < n; ++c) {
    const int jc = free_index[static_cast<std::size_t>(c)];
    if (jc < 0) continue;
    rhs[jc] = r[c];
    for (SparseMatrix::InnerIterator it(sys.K, c); it; ++it)
      if (const int ir = free_index[static_cast<std::size_t>(it.row())]; ir >= 0) t.emplace_back(ir, jc, it.value());
  }
  SparseMatrix Kii(n_free, n_free);
  Kii.setFromTriplets(t.begin(), t.end());
  auto solver = fem::make_cholmod_solver();
  solver->factorize(Kii);
  Eigen::VectorXd ui;
  solver->solve(rhs, ui);
  Eigen::VectorXd u = u_b;
  for (long k = 0; k < n; ++k)
    if (const int j = free_index[static_cast<std::size_t>(k)]; j >= 0) u[k] = ui[j];
  const double u_scale = u_lin.cwiseAbs().maxCoeff();
  const double tol = order == 1 ? 1e-10 : 1e-8;  // order 2: as in LinearFieldHasExactStrainEnergy
  EXPECT_LT((u - u_lin).cwiseAbs().maxCoeff(), tol * u_scale);

  // Strain and stress at the centre of every element, from the solved nodal values (tied nodes expanded).
  const Eigen::VectorXd un = sys.dofs.expand(u);
  Eigen::Matrix3d e_exact;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e_exact(i, j) = 0.5 * (kB[i][j] + kB[j][i]);
  const auto& mat = soil();
  auto stress = [&](const Eigen::Matrix3d& e) {
    return Eigen::Matrix3d(mat.lambda_Pa() * e.trace() * Eigen::Matrix3d::Identity() + 2 * mat.mu_Pa() * e);
  };
  const Eigen::Matrix3d s_exact = stress(e_exact);
  std::size_t n_checked[5] = {0, 0, 0, 0, 0};
  double worst = 0;
  for (const auto* b : m.blocks()) {
    const auto& k = fem::element_kernel(shape_of(b->type));
    std::vector<double> dN(static_cast<std::size_t>(3 * k.n_nodes));
    double centre[3] = {0, 0, 0};
    for (int a = 0; a < k.n_nodes; ++a)
      for (int q = 0; q < 3; ++q) centre[q] += k.nodes_xi[3 * a + q] / k.n_nodes;
    k.shape_gradients(centre, dN.data());
    for (std::size_t e = 0; e < b->size(); ++e) {
      Eigen::Matrix3d J = Eigen::Matrix3d::Zero(), G = Eigen::Matrix3d::Zero();  // dx/dxi, du/dxi
      for (int a = 0; a < k.n_nodes; ++a) {
        const std::size_t node = b->nodes(e)[a];
        for (int i = 0; i < 3; ++i)
          for (int q = 0; q < 3; ++q) {
            J(i, q) += m.nodes[node][static_cast<std::size_t>(i)] * dN[static_cast<std::size_t>(3 * a + q)];
            G(i, q) += un[static_cast<long>(3 * node) + i] * dN[static_cast<std::size_t>(3 * a + q)];
          }
      }
      const Eigen::Matrix3d grad = G * J.inverse();  // du_i/dx_j
      const Eigen::Matrix3d eps = 0.5 * (grad + grad.transpose());
      worst = std::max(worst, (stress(eps) - s_exact).cwiseAbs().maxCoeff() / s_exact.cwiseAbs().maxCoeff());
      ++n_checked[static_cast<std::size_t>(b->type)];
    }
  }
  EXPECT_LT(worst, order == 1 ? 1e-8 : 1e-6) << "worst relative stress error over the elements";
  EXPECT_GT(n_checked[static_cast<std::size_t>(order == 1 ? mesh::ElementType::tet4 : mesh::ElementType::tet10)], 100u);
  EXPECT_GT(n_checked[static_cast<std::size_t>(order == 1 ? mesh::ElementType::wedge6 : mesh::ElementType::wedge15)], 100u);
  EXPECT_GT(n_checked[static_cast<std::size_t>(mesh::ElementType::hex8)], 100u);

  // The force side of the tie, for the record: the road's bottom (bilinear faces) and the soil surface
  // (triangles) do not match, so the tied one-pass elimination does not balance a constant traction at the
  // soil nodes under the road (a mortar projection would); printed, not asserted.
  const Eigen::VectorXd res = sys.K * u_lin;
  double tie_residual = 0, scale = max_abs_diag(sys.K) * 1e-3 * 10;
  for (const auto& f : m.face_sets.at("soil_under_road"))
    for (int j = 0; j < f.n_nodes; ++j) {
      const std::size_t node = f.nodes[static_cast<std::size_t>(j)];
      bool outer = false;
      for (const auto& g : m.face_sets.at("free_surface"))
        for (int q = 0; q < g.n_nodes && !outer; ++q) outer = g.nodes[static_cast<std::size_t>(q)] == node;
      if (outer) continue;
      tie_residual = std::max(tie_residual, res.segment<3>(3 * sys.dofs.reduced_node(node)).cwiseAbs().maxCoeff());
    }
  std::printf("order %d: patch test through the tie: max |u - u_lin| / |u_lin| = %.2e, stress %.2e; constant-stress "
              "residual at the soil nodes under the road %.2e of |K| |B| |x| (not balanced by the one-pass tie)\n",
              order, (u - u_lin).cwiseAbs().maxCoeff() / u_scale, worst, tie_residual / scale);
}

TEST(GroundAssemblyWedges, KernelNodeOrderHasPositiveJacobianAndMatchingMidEdges) {
  // The mesher's VTK wedges are the mirror image of the kernels' reference wedge; kernel_nodes reorders them.
  // In kernel order the generated volume (sum w det J) is positive for every prism, and each wedge15 mid-edge
  // node lies at the middle of the kernel's edge (within 20 % of the edge: the nodes on the sphere are moved
  // radially onto it; a wrong pairing is an edge length off).
  const int kernel_edges[9][2] = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}, {0, 3}, {1, 4}, {2, 5}};
  for (int order : {1, 2}) {
    const auto& m = mixed_mesh(order);
    const auto& b = order == 1 ? m.wedge6 : m.wedge15;
    ASSERT_GT(b.size(), 100u);
    const auto& k = fem::element_kernel(order == 1 ? fem::Shape::wedge6 : fem::Shape::wedge15);
    std::size_t nodes[15];
    double X[45];
    for (std::size_t e = 0; e < b.size(); ++e) {
      mesh::kernel_nodes(b.type, b.nodes(e), nodes);
      detail::gather(m, nodes, k.n_nodes, X);
      ASSERT_GT(k.volume(X), 0) << "order " << order << " element " << e;
      if (order == 1) continue;
      for (int q = 0; q < 9; ++q) {
        double off = 0, len = 0;
        for (int i = 0; i < 3; ++i) {
          const double a = X[3 * kernel_edges[q][0] + i], c = X[3 * kernel_edges[q][1] + i];
          off += std::pow(X[3 * (6 + q) + i] - 0.5 * (a + c), 2);
          len += std::pow(c - a, 2);
        }
        ASSERT_LT(std::sqrt(off), 0.2 * std::sqrt(len)) << "element " << e << " mid-edge " << q;
      }
    }
  }
}

TEST(GroundAssemblyLumping, Tet10HrzMatchesItsClosedForm) {
  // One straight-sided tet10: consistent diagonal rho V / 70 at the corners and 8 rho V / 105 at the mid-edges
  // (sum 18/35 rho V), so HRZ gives m_e / 36 and 4 m_e / 27 (Hinton, Rock & Zienkiewicz 1976).
  mesh::GroundMesh g;
  const mesh::Vec3 c[4] = {{0, 0, 0}, {1.2, 0.1, 0}, {0.3, 0.9, 0.1}, {0.2, 0.3, 1.1}};
  for (const auto& p : c) g.nodes.push_back(p);
  const int edges[6][2] = {{0, 1}, {1, 2}, {0, 2}, {0, 3}, {1, 3}, {2, 3}};
  for (const auto& e : edges) {
    mesh::Vec3 p{};
    for (std::size_t q = 0; q < 3; ++q) p[q] = 0.5 * (c[e[0]][q] + c[e[1]][q]);
    g.nodes.push_back(p);
  }
  g.tet10.connectivity = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  g.tet10.region = {0};
  g.tet10.part = {mesh::Part::interior};
  g.region_names = {"soil"};
  g.n_soil_regions = 1;
  RegionMaterials mats{{"soil", soil()}};
  const GroundSystem sys = assemble_ground_system(g, mats, {false, true});
  const double me = soil().rho_kg_m3 * sys.region_volume_m3[0];
  for (int a = 0; a < 10; ++a)
    EXPECT_NEAR(sys.M_lumped[3 * a], a < 4 ? me / 36 : 4 * me / 27, 1e-12 * me) << "node " << a;
}

TEST_P(GroundAssembly, TotalMassIsSumOfRhoV) {
  const auto& m = mixed_mesh(GetParam());
  const auto mats = test::varied_materials(m, kBeta);
  const GroundSystem& sys = varied_system(GetParam());
  double total = 0, soil_volume = 0;
  for (std::size_t r = 0; r < m.region_names.size(); ++r) {
    total += mats.at(m.region_names[r]).rho_kg_m3 * sys.region_volume_m3[r];
    if (static_cast<int>(r) < m.n_soil_regions) soil_volume += sys.region_volume_m3[r];
  }
  for (int d = 0; d < 3; ++d) {
    const Eigen::VectorXd u = translation(sys.dofs, d);
    EXPECT_NEAR(u.dot(sys.M * u), total, 1e-11 * total);
  }
  // Volumes, independently: the road layers are exact boxes, the soil a faceted hemisphere.
  const auto& s = m.spec;
  for (std::size_t k = 0; k < s.road_layer_thickness_m.size(); ++k) {
    const double box = s.road_length_m * s.road_width_m * s.road_layer_thickness_m[k];
    EXPECT_NEAR(sys.region_volume_m3[static_cast<std::size_t>(m.n_soil_regions) + k], box, 1e-10 * box);
  }
  const double hemisphere = 2.0 / 3.0 * std::numbers::pi * std::pow(s.radius_m, 3);
  EXPECT_NEAR(soil_volume, hemisphere, 0.01 * hemisphere);
  // Lumped: row sums (order 1) or HRZ (tet10, wedge15), both keep the total mass and are positive.
  ASSERT_EQ(sys.M_lumped.size(), sys.dofs.n_dofs());
  EXPECT_NEAR(sys.M_lumped.dot(translation(sys.dofs, 2)), total, 1e-11 * total);
  EXPECT_GT(sys.M_lumped.minCoeff(), 0);
}

TEST_P(GroundAssembly, DashpotTotalsOnAFlatFaceAndOnTheRing) {
  const auto& m = mixed_mesh(GetParam());
  const auto& mat = soil();
  const auto mats = test::uniform_materials(m, mat);
  const GroundSystem& sys = uniform_system(GetParam());
  const double rcp = mat.rho_kg_m3 * mat.cp_m_s(), rcs = mat.rho_kg_m3 * mat.cs_m_s();
  Eigen::VectorXd e[3];
  for (int d = 0; d < 3; ++d) e[d] = translation(sys.dofs, d);
  // Flat face z = 0 under the road, exactly road_length x road_width (normal +-z).
  const auto flat = assemble_face_dashpots(m, sys.dofs, m.face_sets.at("soil_under_road"), region_material_list(m, mats));
  const double A = m.spec.road_length_m * m.spec.road_width_m;
  EXPECT_NEAR(e[2].dot(flat * e[2]), rcp * A, 1e-10 * rcp * A);
  EXPECT_NEAR(e[0].dot(flat * e[0]), rcs * A, 1e-10 * rcs * A);
  EXPECT_NEAR(e[1].dot(flat * e[1]), rcs * A, 1e-10 * rcs * A);
  EXPECT_NEAR(e[0].dot(flat * e[2]), 0.0, 1e-10 * rcp * A);
  // The ring on the buried hemisphere: int n_i n_j dA = delta_ij 2 pi R^2 / 3, so each diagonal total is
  // (rho Cp + 2 rho Cs) 2 pi R^2 / 3 (faceting of the sphere: well below 1 %).
  const double R = m.spec.radius_m, ring = (rcp + 2 * rcs) * 2 * std::numbers::pi * R * R / 3;
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(e[d].dot(sys.C * e[d]), ring, 0.01 * ring) << d;
  EXPECT_NEAR(e[0].dot(sys.C * e[1]), 0.0, 0.01 * ring);
  EXPECT_LT(std::abs(e[0].dot(sys.C * e[2])), 0.01 * ring);
}

TEST_P(GroundAssembly, DampingIsBetaKPlusDashpots) {
  const auto& m = mixed_mesh(GetParam());
  const double beta = kBeta;
  const auto mats = test::varied_materials(m, beta);
  const GroundSystem& a = varied_system(GetParam());
  const auto D = assemble_face_dashpots(m, a.dofs, m.ring.faces, region_material_list(m, mats));
  const SparseMatrix diff = a.C - beta * a.K - D;
  EXPECT_LT(diff.coeffs().cwiseAbs().maxCoeff(), 1e-12 * beta * max_abs_diag(a.K));
}

TEST_P(GroundAssembly, TractionLoadTotalsTractionTimesArea) {
  const auto& m = mixed_mesh(GetParam());
  const GroundSystem& sys = varied_system(GetParam());
  const std::array<double, 3> t{10.0, -20.0, -3000.0};
  const Eigen::VectorXd f = traction_load(m, sys.dofs, m.face_sets.at("road_top"), t);
  const double A = m.spec.road_length_m * m.spec.road_width_m;
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(translation(sys.dofs, d).dot(f), t[static_cast<std::size_t>(d)] * A, 1e-10 * 3000 * A);
  // A point force at a tied node is carried whole by the soil nodes of its tie.
  const std::size_t tied = m.ties.front().node;
  const Eigen::VectorXd p = point_force(sys.dofs, tied, {0, 0, -5.0});
  EXPECT_NEAR(translation(sys.dofs, 2).dot(p), -5.0, 1e-12);
}

TEST(GroundAssemblyInput, MissingMaterialNamesTheRegion) {
  const auto& m = mixed_mesh(1);
  auto mats = test::varied_materials(m);
  mats.erase("road_base");
  try {
    assemble_ground_system(m, mats);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.item(), "material road_base");
  }
}

INSTANTIATE_TEST_SUITE_P(Orders, GroundAssembly, ::testing::Values(1, 2));
