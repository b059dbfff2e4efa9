// Receivers: a linear field interpolated at arbitrary points (tetrahedra, curved shell prisms, road
// hexahedra behind the ties; order 1 and 2) is exact, unlike a nearest-node value; a point outside the
// model is rejected naming the receiver; receivers.csv has the header t_s, NAME_ux_m, ..., NAME_az_m_s2.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "roadvib/common/error.hpp"
#include "roadvib/hemisphere/receivers.hpp"
#include "small_meshes.hpp"

using namespace roadvib;
using namespace roadvib::hemisphere;

namespace {

const mesh::GroundMesh& mesh_of(int order) {
  // Built on first use only (each test case runs in its own process under CTest).
  if (order == 1) {
    static const mesh::GroundMesh m1 = mesh::build_ground_mesh(test::small_spec(1, true));
    return m1;
  }
  static const mesh::GroundMesh m2 = mesh::build_ground_mesh(test::small_spec(2, true));
  return m2;
}

double field(const mesh::Vec3& x, int r) { return 0.3 * r - 1.2 + (r + 1) * 0.7 * x[0] - 0.4 * x[1] + (2.0 - r) * x[2]; }

}  // namespace

class GroundReceivers : public ::testing::TestWithParam<int> {};

TEST_P(GroundReceivers, LinearFieldIsInterpolatedExactly) {
  const auto& m = mesh_of(GetParam());
  const DofMap dofs(m.nodes.size(), m.ties);
  const Eigen::VectorXd u = dofs.reduced_from_nodes([&](std::size_t i, int r) { return field(m.nodes[i], r); });
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<ReceiverSpec> specs;
  const double R = m.spec.radius_m;
  while (specs.size() < 60) {  // inside the soil, shell included (up to 0.999 R)
    const mesh::Vec3 p{U(gen) * R, U(gen) * R, -std::abs(U(gen)) * R};
    if (std::hypot(p[0], p[1], p[2]) < 0.999 * R) specs.push_back({"s" + std::to_string(specs.size()), p});
  }
  const auto& s = m.spec;
  for (int k = 0; k < 10; ++k)  // inside the road
    specs.push_back({"road" + std::to_string(k),
                     {0.5 * s.road_length_m * U(gen), s.road_axis_y_m + 0.5 * s.road_width_m * U(gen),
                      0.5 * s.road_thickness_m() * (1 + U(gen))}});
  specs.push_back({"surface_off_node", {1.234, -3.21, 0.0}});
  const auto rec = locate_receivers(m, dofs, specs);
  ASSERT_EQ(rec.size(), specs.size());
  int shell = 0;
  const PointLocator locator(m);
  for (const auto& r : rec) {
    const auto type = locator.locate(r.position_m)->type;
    if (type == mesh::ElementType::wedge6 || type == mesh::ElementType::wedge15) ++shell;
    const auto v = r.interpolate(u.data());
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(v[static_cast<std::size_t>(d)], field(r.position_m, d), 1e-10) << r.name << " " << d;
  }
  EXPECT_GT(shell, 0);  // some points fell into the prism shell
  // The nearest node would be off by about |grad u| h / 2: the interpolation is not a nearest-node pick.
  std::size_t nearest = 0;
  double best = 1e300;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const auto& p = m.nodes[i];
    const double dd = std::hypot(p[0] - 1.234, p[1] + 3.21, p[2]);
    if (dd < best) best = dd, nearest = i;
  }
  EXPECT_GT(best, 1e-3);
  EXPECT_GT(std::abs(field(m.nodes[nearest], 0) - field(rec.back().position_m, 0)), 1e-4);
}

TEST_P(GroundReceivers, PointOutsideTheModelIsRejected) {
  const auto& m = mesh_of(GetParam());
  const DofMap dofs(m.nodes.size(), m.ties);
  for (const mesh::Vec3 p : {mesh::Vec3{0, -6, 0.3}, mesh::Vec3{0, 0, -8.5}, mesh::Vec3{9, 0, 0}, mesh::Vec3{0, 1.75, 2}}) {
    try {
      locate_receivers(m, dofs, {{"inside", {0, -1, -1}}, {"far", p}});
      FAIL() << "no error for " << p[0] << " " << p[1] << " " << p[2];
    } catch (const InputError& e) {
      EXPECT_EQ(e.item(), "receiver far");
    }
  }
  EXPECT_THROW(locate_receivers(m, dofs, {{"a", {0, -1, -1}}, {"a", {0, -2, -1}}}), InputError);
  EXPECT_THROW(locate_receivers(m, dofs, {{"a,b", {0, -1, -1}}}), InputError);
}

TEST(GroundReceiversCsv, HeaderNamesEveryComponentInSiUnits) {
  const auto& m = mesh_of(1);
  const DofMap dofs(m.nodes.size(), m.ties);
  ground::ReceiverRecorder rec(locate_receivers(m, dofs, {{"r8m", {0, -1, 0}}, {"deep", {1, -1, -2}}}));
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(dofs.n_dofs());
  rec.record(0.0, z.data(), z.data(), z.data());
  rec.record(0.1, z.data(), z.data(), z.data());
  const Table t = rec.table();
  const std::vector<std::string> expect{"t_s",         "r8m_ux_m",     "r8m_uy_m",     "r8m_uz_m",    "r8m_vx_m_s",
                                        "r8m_vy_m_s",  "r8m_vz_m_s",   "r8m_ax_m_s2",  "r8m_ay_m_s2", "r8m_az_m_s2",
                                        "deep_ux_m",   "deep_uy_m",    "deep_uz_m",    "deep_vx_m_s", "deep_vy_m_s",
                                        "deep_vz_m_s", "deep_ax_m_s2", "deep_ay_m_s2", "deep_az_m_s2"};
  EXPECT_EQ(t.columns, expect);
  EXPECT_EQ(t.rows(), 2u);
}

INSTANTIATE_TEST_SUITE_P(Orders, GroundReceivers, ::testing::Values(1, 2));
