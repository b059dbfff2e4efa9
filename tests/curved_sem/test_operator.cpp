// The curved spectral elements' operator: on the hemisphere's rectilinear core it equals the box's brick kernel
// (an independent implementation: diagonal Jacobian, its own sum factorisation) node for node; on the whole
// curved mesh it is symmetric and has no force for a translation or an infinitesimal rotation (free model). The
// sphere's dashpots of a uniform velocity sum to rho pi R^2 (cp / 6 + cs / 3)
// (quarter hemisphere, vertical velocity); the leapfrog's energy of the free model is conserved; a receiver's
// weights interpolate the coordinates of its point.
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

#include "roadvib/common/point_index.hpp"
#include "roadvib/curved_sem/curved_stepper.hpp"
#include "roadvib/sem/elastic_box.hpp"

using namespace roadvib;
using namespace roadvib::curved_sem;

namespace {

const auto soil = fem::Material::from_speeds("soil", 150, 300, 2000, 0, "soil");
const auto region0 = [](const std::array<double, 3>&) { return std::uint16_t(0); };

mesh::HexHemisphere small_mesh(bool quarter = true) {
  mesh::HexHemisphereSpec s;
  s.radius_m = 12, s.size_m = 2, s.quarter = quarter;
  return mesh::build_hex_hemisphere(s);
}

std::vector<double> smooth_field(const std::vector<std::array<double, 3>>& nodes) {
  std::vector<double> u(3 * nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto& p = nodes[i];
    u[3 * i] = 1e-3 * std::sin(0.3 * p[0] + 0.2 * p[2]) * std::cos(0.25 * p[1]);
    u[3 * i + 1] = 1e-3 * std::cos(0.2 * p[0] - 0.15 * p[1] + 0.1 * p[2]);
    u[3 * i + 2] = 1e-3 * std::sin(0.17 * p[0] * p[1] / 10 + 0.3 * p[2]);
  }
  return u;
}

}  // namespace

TEST(CurvedSemOperator, EqualsTheBrickKernelOnTheCore) {
  const auto m = small_mesh();
  const int order = 4;
  const CurvedElastic model(m, order, {soil}, region0);
  sem::BoxGrid g;
  g.order = order, g.x_m = m.core_x_m, g.y_m = m.core_y_m, g.z_m = m.core_z_m;
  const sem::ElasticBox box(g, {soil}, std::vector<std::uint16_t>(g.n_elements(), 0));
  const auto xs = sem::node_coordinates(g.x_m, box.gll()), zs = sem::node_coordinates(g.z_m, box.gll());
  // The box's nodes in the curved mesh's numbering (by position).
  PointIndex index(1e-9 * m.spec.radius_m);
  for (const auto& p : model.mesh().nodes) index.insert(p);
  const std::size_t n_curved = model.mesh().nodes.size();
  const auto u_c = smooth_field(model.mesh().nodes);
  std::vector<double> u_b(box.n_dofs()), f_b(box.n_dofs(), 0.0), f_c(model.n_dofs(), 0.0);
  std::vector<std::size_t> to_curved(g.n_nodes());
  for (std::size_t iz = 0; iz < g.nzn(); ++iz)
    for (std::size_t iy = 0; iy < g.nyn(); ++iy)
      for (std::size_t ix = 0; ix < g.nxn(); ++ix) {
        const auto c = index.find({xs[ix], xs[iy], zs[iz]});
        ASSERT_LT(c, n_curved) << "a core node is missing from the curved mesh";
        const std::size_t b = g.node(ix, iy, iz);
        to_curved[b] = c;
        for (int k = 0; k < 3; ++k) u_b[3 * b + std::size_t(k)] = u_c[3 * c + std::size_t(k)];
      }
  box.subtract_internal_force(u_b.data(), nullptr, f_b.data());
  model.subtract_internal_force(u_c.data(), nullptr, f_c.data());
  // Compared at the nodes strictly inside the core (elsewhere the blocks' elements add their own forces).
  double worst = 0, scale = 0;
  std::size_t compared = 0;
  for (std::size_t iz = 1; iz + 1 < g.nzn(); ++iz)
    for (std::size_t iy = 1; iy + 1 < g.nyn(); ++iy)
      for (std::size_t ix = 1; ix + 1 < g.nxn(); ++ix) {
        const std::size_t b = g.node(ix, iy, iz), c = to_curved[b];
        for (int k = 0; k < 3; ++k) {
          worst = std::max(worst, std::abs(f_b[3 * b + std::size_t(k)] - f_c[3 * c + std::size_t(k)]));
          scale = std::max(scale, std::abs(f_b[3 * b + std::size_t(k)]));
        }
        ++compared;
      }
  std::printf("%zu core nodes: largest difference %.3g of the largest force %.3g N\n", compared, worst, scale);
  ASSERT_GT(compared, 100u);
  EXPECT_LT(worst, 1e-11 * scale);
}

TEST(CurvedSemOperator, SymmetricWithoutRigidModeForces) {
  const auto m = small_mesh(false);
  const CurvedElastic model(m, 4, {soil}, region0);
  const std::size_t n = model.n_dofs();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> x(n), y(n), kx(n, 0.0), ky(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) x[i] = U(rng), y[i] = U(rng);
  model.subtract_internal_force(x.data(), nullptr, kx.data());
  model.subtract_internal_force(y.data(), nullptr, ky.data());
  double ykx = 0, xky = 0, xkx = 0;
  for (std::size_t i = 0; i < n; ++i) ykx += y[i] * kx[i], xky += x[i] * ky[i], xkx += x[i] * kx[i];
  EXPECT_NEAR(ykx, xky, 1e-11 * std::abs(xkx));
  EXPECT_LT(xkx, 0);  // f = -K x: x^T K x > 0
  // Rigid modes: a translation and an infinitesimal rotation about z and x.
  const auto& nodes = model.mesh().nodes;
  for (int mode = 0; mode < 3; ++mode) {
    std::vector<double> r(n), f(n, 0.0);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const auto& p = nodes[i];
      if (mode == 0) r[3 * i] = 1e-3, r[3 * i + 1] = 2e-3, r[3 * i + 2] = -1e-3;
      if (mode == 1) r[3 * i] = -1e-4 * p[1], r[3 * i + 1] = 1e-4 * p[0];
      if (mode == 2) r[3 * i + 1] = -1e-4 * p[2], r[3 * i + 2] = 1e-4 * p[1];
    }
    model.subtract_internal_force(r.data(), nullptr, f.data());
    double worst = 0;
    for (double v : f) worst = std::max(worst, std::abs(v));
    // Scale: the force of a strain of 1e-4 on one element, E 1e-4 h^2.
    EXPECT_LT(worst, 1e-10 * soil.E_Pa * 1e-4 * 4) << "mode " << mode;
  }
}

TEST(CurvedSemOperator, DashpotsOfAUniformVelocity) {
  const auto m = small_mesh();
  const CurvedElastic model(m, 4, {soil}, region0);
  // Vertical velocity 1 m/s: the total vertical force rho integral (cp n_z^2 + cs (1 - n_z^2)) dA over the
  // quarter hemisphere's surface = rho pi R^2 (cp / 6 + cs / 3).
  double fz = 0;
  for (const auto& b : model.dashpot_blocks()) fz += b[2];
  const double R = 12, exact = soil.rho_kg_m3 * std::numbers::pi * R * R * (soil.cp_m_s() / 6 + soil.cs_m_s() / 3);
  std::printf("dashpots' vertical total %.6g N s/m, exact %.6g\n", fz, exact);
  EXPECT_NEAR(fz / exact, 1, 1e-4);
}

TEST(CurvedSemOperator, FreeModelConservesTheLeapfrogEnergy) {
  const auto m = small_mesh();
  const CurvedElastic model(m, 3, {soil}, region0, false);
  const double lambda = max_eigenvalue(model);
  CurvedStepper s(model, 0.8 * stable_step_s(model, 1.05 * lambda), lambda);
  // A vertical kick at a node near the centre, then free vibration.
  std::vector<std::pair<std::size_t, double>> kick{{3 * 0 + 2, 1e5}}, none;
  s.step(kick);
  s.step(none);
  const double e0 = s.energy_j();
  double worst = 0;
  for (int k = 0; k < 600; ++k) {
    s.step(none);
    worst = std::max(worst, std::abs(s.energy_j() / e0 - 1));
  }
  std::printf("energy %.6g J, largest relative drift over 600 steps %.2e\n", e0, worst);
  EXPECT_GT(e0, 0);
  EXPECT_LT(worst, 1e-9);
}

TEST(CurvedSemOperator, ReceiversInterpolateTheirPoint) {
  const auto m = small_mesh();
  const CurvedElastic model(m, 4, {soil}, region0);
  // In the core, in a side block and in the bottom block.
  for (const std::array<double, 3>& p : {std::array<double, 3>{1.3, 2.7, -0.4}, {0.0, 9.5, 0.0}, {3.0, 7.0, -5.5}, {1, 1, -10}}) {
    const auto r = locate_receiver(m, model, "probe", p);
    double sum = 0, x[3] = {0, 0, 0};
    for (const auto& [node, w] : r.weights) {
      sum += w;
      for (int k = 0; k < 3; ++k) x[k] += w * model.mesh().nodes[node][std::size_t(k)];
    }
    EXPECT_NEAR(sum, 1, 1e-12);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(x[k], p[std::size_t(k)], 1e-9);
  }
  EXPECT_THROW(locate_receiver(m, model, "far", {0, 13, 0}), std::exception);
}
