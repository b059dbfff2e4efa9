// The mass-lumped P2+ system on the enriched quadratic hemisphere (hemisphere/p2plus_system.hpp), against
// the quadratic mesh's own system and closed forms: the same region volumes and total mass rho V (to the
// nodal rule's exactness on the curved shell), no
// stiffness for the rigid modes, the exact strain energy of a linear field (V eps : C : eps per region), the
// ring's dashpot total of a uniform velocity equal to the tet10 system's, and the refusal of a linear mesh.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "roadvib/common/error.hpp"
#include "roadvib/hemisphere/p2plus_system.hpp"
#include "roadvib/mesh/ground_mesh.hpp"
#include "small_meshes.hpp"

using namespace roadvib;
using namespace roadvib::hemisphere;
using namespace roadvib::hemisphere::test;

namespace {

struct Built {
  mesh::GroundMesh mesh;
  RegionMaterials mats;
  GroundSystem quadratic;
  P2PlusSystem p2plus;
};

const Built& built() {
  static const Built b = [] {
    Built x;
    x.mesh = mesh::build_ground_mesh(small_spec(2, false), false);
    x.mats = varied_materials(x.mesh);
    x.quadratic = assemble_ground_system(x.mesh, x.mats, {true, false});
    x.p2plus = assemble_p2plus_system(x.mesh, x.mats, true);
    return x;
  }();
  return b;
}

}  // namespace

TEST(P2PlusSystem, RegionVolumesAndTotalMassAreTheQuadraticMeshs) {
  const auto& b = built();
  const auto& q = b.quadratic.region_volume_m3;
  const auto& p = b.p2plus.system.region_volume_m3;
  ASSERT_EQ(q.size(), p.size());
  double mass = 0;
  for (std::size_t r = 0; r < q.size(); ++r) {
    EXPECT_NEAR(p[r], q[r], 1e-10 * q[r]) << b.mesh.region_names[r];
    mass += b.mats.at(b.mesh.region_names[r]).rho_kg_m3 * q[r];
  }
  const Eigen::VectorXd& m = b.p2plus.system.M_lumped;
  ASSERT_GT(m.minCoeff(), 0.0) << "the nodal mass is positive everywhere";
  double total = 0;
  for (Eigen::Index i = 0; i < m.size(); i += 3) total += m[i];
  // Exact on the tetrahedra (det J of a quadratic map is a cubic); the shell's curved prisms have a det J of
  // degree 4 and 5 (in the triangle, through the shell), beyond their nodal rule: 1.6e-6 here.
  EXPECT_NEAR(total, mass, 1e-5 * mass);
  EXPECT_GT(b.p2plus.n_added_nodes, b.p2plus.n_elements) << "face and element centroids";
}

TEST(P2PlusSystem, TranslationsHaveNoStiffness) {
  const auto& sys = built().p2plus.system;
  for (int d = 0; d < 3; ++d) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(sys.K.rows());
    for (Eigen::Index i = d; i < u.size(); i += 3) u[i] = 1.0;
    const Eigen::VectorXd f = sys.K * u;
    double scale = 0;
    for (int c = 0; c < sys.K.outerSize(); ++c)
      for (SparseMatrix::InnerIterator it(sys.K, c); it; ++it) scale = std::max(scale, std::abs(it.value()));
    EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-9 * scale) << "direction " << d;
  }
}

TEST(P2PlusSystem, RotationHasNoStiffnessAndALinearFieldItsExactStrainEnergy) {
  const auto& b = built();
  const auto& sys = b.p2plus.system;
  const auto& x = b.p2plus.nodes;
  ASSERT_EQ(Eigen::Index(3 * x.size()), sys.K.rows());
  const double A[3][3] = {{1e-3, 2e-4, -5e-4}, {3e-4, -8e-4, 1e-4}, {-2e-4, 6e-4, 9e-4}};
  Eigen::VectorXd u(sys.K.rows()), rot(sys.K.rows());
  const Eigen::Vector3d w(0.3, -0.2, 0.5);
  for (std::size_t n = 0; n < x.size(); ++n) {
    const Eigen::Vector3d p(x[n][0], x[n][1], x[n][2]);
    for (int i = 0; i < 3; ++i) u[Eigen::Index(3 * n) + i] = A[i][0] * p[0] + A[i][1] * p[1] + A[i][2] * p[2];
    rot.segment<3>(Eigen::Index(3 * n)) = w.cross(p);
  }
  const Eigen::VectorXd fr = sys.K * rot;
  EXPECT_LT(fr.norm(), 1e-8 * (sys.K * u).norm() * rot.norm() / u.norm()) << "the linearised rotation";
  // 1/2 u^T K u = sum over regions of V_r (lambda (tr eps)^2 / 2 + mu eps : eps), eps = sym(A).
  double tr = 0, ee = 0;
  for (int i = 0; i < 3; ++i) {
    tr += A[i][i];
    for (int j = 0; j < 3; ++j) ee += 0.25 * (A[i][j] + A[j][i]) * (A[i][j] + A[j][i]);
  }
  double exact = 0;
  for (std::size_t r = 0; r < b.mesh.region_names.size(); ++r) {
    const auto& m = b.mats.at(b.mesh.region_names[r]);
    exact += sys.region_volume_m3[r] * (0.5 * m.lambda_Pa() * tr * tr + m.mu_Pa() * ee);
  }
  EXPECT_NEAR(0.5 * u.dot(sys.K * u), exact, 1e-9 * exact);
}

TEST(P2PlusSystem, UniformVelocityMeetsTheRingDashpotsOfTheQuadraticSystem) {
  // C has no beta K here: v^T C v for a uniform v is the ring's integral of rho Cp (v.n)^2 + rho Cs |v_t|^2.
  const auto& b = built();
  for (int d = 0; d < 3; ++d) {
    Eigen::VectorXd vp = Eigen::VectorXd::Zero(b.p2plus.system.C.rows()), vq = Eigen::VectorXd::Zero(b.quadratic.C.rows());
    for (Eigen::Index i = d; i < vp.size(); i += 3) vp[i] = 1.0;
    for (Eigen::Index i = d; i < vq.size(); i += 3) vq[i] = 1.0;
    const double ep = vp.dot(b.p2plus.system.C * vp), eq = vq.dot(b.quadratic.C * vq);
    ASSERT_GT(eq, 0);
    // Both face rules integrate the curved ring faces (a varying normal) closely, not exactly: 2.3e-6 here.
    EXPECT_NEAR(ep, eq, 1e-5 * eq) << "direction " << d;
  }
  EXPECT_EQ(b.p2plus.system.n_dashpot_faces, b.mesh.ring.faces.size());
}

TEST(P2PlusSystem, LinearMeshIsRefused) {
  const auto m = mesh::build_ground_mesh(small_spec(1, false), false);
  try {
    (void)assemble_p2plus_system(m, varied_materials(m), true);
    FAIL() << "a linear mesh was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.item(), "--order");
  }
}
