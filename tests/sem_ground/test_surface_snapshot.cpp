// The free surface of the snapshots (BoxSnapshots::Part::surface) on the ground model with a road strip:
// every node written belongs to the model (none of the void beside the road), the points lie on the road's
// top on the strip, on the soil surface beside it and on the road's two vertical sides, the quads cover
// the box's plan area plus the two sides exactly once, and face out of the model. Without void elements
// the surface is the box's top plane in the node grid's order, and the volume part is every node.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>

#include "roadvib/sem/box_snapshots.hpp"
#include "roadvib/sem/ground_model.hpp"
#include "small_ground.hpp"

using namespace roadvib;
using namespace roadvib::sem;

namespace {

GroundModel small_model(bool road) {
  GroundModelSpec s = test::small_ground_spec(road, 0.5);
  s.x_min_m = -3, s.x_max_m = 3, s.y_min_m = -4, s.y_max_m = 4, s.depth_m = 3;
  s.order = 3;
  return build_ground_model(s);
}

std::filesystem::path scratch(const char* name) {
  return std::filesystem::path(ROADVIB_BINARY_DIR) / "test_scratch" / "sem_ground_surface" / name;
}

using P = std::array<double, 3>;
P minus(const P& a, const P& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
P cross(const P& a, const P& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

}  // namespace

TEST(SurfaceSnapshot, IsTheRoadTopTheSoilSurfaceAndTheRoadSides) {
  const GroundModel m = small_model(true);
  OutputDir dir(scratch("road"));
  const BoxSnapshots s(m.box, dir, BoxSnapshots::Part::surface, 1);
  const double top = m.road_top_z_m, y0 = m.road_y_min_m, y1 = m.road_y_max_m;
  ASSERT_NEAR(top, 0.45, 1e-12);
  const auto& mass = m.box.node_mass_kg();
  std::size_t on_top = 0, on_soil = 0, on_side = 0;
  for (std::size_t k = 0; k < s.nodes().size(); ++k) {
    EXPECT_GT(mass[s.nodes()[k]], 0) << "node " << s.nodes()[k] << " is not part of the model";
    const auto& p = s.points_m()[k];
    const bool edge = std::abs(p[1] - y0) < 1e-12 || std::abs(p[1] - y1) < 1e-12;
    if (std::abs(p[2] - m.surface_z_m(p[1])) < 1e-12)
      (std::abs(p[2]) < 1e-12 ? on_soil : on_top)++;
    else if (edge && p[2] > -1e-12 && p[2] < top + 1e-12)
      ++on_side;
    else
      ADD_FAILURE() << "point (" << p[0] << ", " << p[1] << ", " << p[2] << ") is not on the free surface";
  }
  EXPECT_GT(on_top, 0u);
  EXPECT_GT(on_soil, 0u);
  EXPECT_GT(on_side, 0u);
  // Quads: area = plan area + the two sides; normals out of the model (up on top, away from the road on a side).
  double area = 0;
  const auto& c = s.cells().connectivity;
  ASSERT_EQ(c.size(), 4 * s.cells().size());
  for (std::size_t q = 0; q < s.cells().size(); ++q) {
    const P &a = s.points_m()[c[4 * q]], &b = s.points_m()[c[4 * q + 1]], &d = s.points_m()[c[4 * q + 3]];
    const P n = cross(minus(b, a), minus(d, a));
    area += std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    EXPECT_NEAR(n[0], 0, 1e-12);
    if (std::abs(n[1]) > 1e-12) {
      EXPECT_NEAR(n[2], 0, 1e-12);
      EXPECT_GT(n[1] * (a[1] - 0.5 * (y0 + y1)), 0) << "a side quad facing into the road";
      EXPECT_LT(std::abs(a[1] - y0) * std::abs(a[1] - y1), 1e-12);
    } else {
      EXPECT_GT(n[2], 0) << "a top quad facing down";
    }
  }
  EXPECT_NEAR(area, 6.0 * 8.0 + 2 * 6.0 * top, 1e-9);
}

TEST(SurfaceSnapshot, WithoutVoidIsTheTopPlaneAndTheVolumeIsEveryNode) {
  const GroundModel m = small_model(false);
  const BoxGrid& g = m.box.grid();
  OutputDir dir(scratch("flat"));
  const BoxSnapshots s(m.box, dir, BoxSnapshots::Part::surface, 1);
  ASSERT_EQ(s.nodes().size(), g.nxn() * g.nyn());
  EXPECT_EQ(s.cells().size(), (g.nxn() - 1) * (g.nyn() - 1));
  const auto xs = node_coordinates(g.x_m, m.box.gll()), ys = node_coordinates(g.y_m, m.box.gll());
  for (std::size_t k = 0; k < s.nodes().size(); ++k) {
    EXPECT_EQ(s.nodes()[k], g.node(k % g.nxn(), k / g.nxn(), g.nzn() - 1));
    EXPECT_EQ(s.points_m()[k], (P{xs[k % g.nxn()], ys[k / g.nxn()], 0.0}));
  }
  const BoxSnapshots v(m.box, dir, BoxSnapshots::Part::volume, 1, "volume");
  EXPECT_EQ(v.nodes().size(), g.n_nodes());
  EXPECT_EQ(v.cells().size(), (g.nxn() - 1) * (g.nyn() - 1) * (g.nzn() - 1));
}
