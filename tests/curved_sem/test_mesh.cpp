// The hexahedral hemisphere: its GLL volume against the exact quarter and whole hemisphere, the sphere's nodes
// at the radius, conformity (every interior face shared by exactly two elements, so the GLL points merge), layer
// interfaces on element faces in the core and in the side blocks, bad specs refused.
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <numbers>
#include <set>

#include "roadvib/curved_sem/curved_elastic.hpp"
#include "roadvib/mesh/hex_hemisphere.hpp"

using namespace roadvib;

namespace {

const auto soil = fem::Material::from_speeds("soil", 150, 300, 2000, 0, "soil");

double gll_volume(const mesh::HexHemisphere& m, int order) {
  const curved_sem::CurvedElastic model(m, order, {soil}, [](const std::array<double, 3>&) { return std::uint16_t(0); });
  double mass = 0;
  for (double x : model.node_mass_kg()) mass += x;
  return mass / soil.rho_kg_m3;
}

}  // namespace

TEST(HexHemisphere, VolumeOfTheQuarterAndOfTheWholeHemisphere) {
  // The lumped mass over rho (the GLL volume) against the exact volume. The sphere is represented by the
  // quadratic maps of its faces, so the error falls as the faces' angular size to at least the third power.
  std::vector<double> err;
  for (double h : {4.0, 2.0})
    for (bool quarter : {true, false}) {
      mesh::HexHemisphereSpec s;
      s.radius_m = 20, s.size_m = h, s.quarter = quarter;
      const auto m = mesh::build_hex_hemisphere(s);
      const double exact = (quarter ? 0.25 : 1.0) * 2.0 / 3.0 * std::numbers::pi * 20 * 20 * 20;
      const double v = gll_volume(m, 4);
      std::printf("h %g m, quarter %d: %zu elements, GLL volume %.6g m^3, exact %.6g m^3, relative error %.2e\n", h,
                  quarter, m.elements.size(), v, exact, v / exact - 1);
      err.push_back(std::abs(v / exact - 1));
    }
  EXPECT_LT(err[2], 1e-4);
  EXPECT_LT(err[3], 1e-4);
  EXPECT_LT(err[2], err[0] / 8);  // h halved: at least h^3
  EXPECT_NEAR(err[2], err[3], 1e-6);  // the whole hemisphere is four quarters
}

TEST(HexHemisphere, SphereNodesLieOnTheSphereAndFacesAreShared) {
  mesh::HexHemisphereSpec s;
  s.radius_m = 18, s.size_m = 1.5, s.quarter = true;
  const auto m = mesh::build_hex_hemisphere(s);
  // The nodes of the faces zeta = +1 of the elements on the sphere lie at R.
  std::size_t on = 0;
  for (std::size_t e = 0; e < m.elements.size(); ++e) {
    if (!m.on_sphere[e]) continue;
    for (int k = 0; k < 9; ++k) {
      const auto& p = m.nodes[m.elements[e][std::size_t(18 + k)]];
      EXPECT_NEAR(std::hypot(p[0], p[1], p[2]), 18, 1e-9);
    }
    ++on;
  }
  EXPECT_GT(on, 0u);
  // Conformity: a face (its 9 nodes as a set) belongs to one element (boundary) or two (interior); the boundary
  // faces are the sphere, the surface z = 0 and the symmetry planes.
  std::map<std::set<std::uint32_t>, int> faces;
  const int face_nodes[6][9] = {{0, 3, 6, 9, 12, 15, 18, 21, 24},  {2, 5, 8, 11, 14, 17, 20, 23, 26},
                                {0, 1, 2, 9, 10, 11, 18, 19, 20},  {6, 7, 8, 15, 16, 17, 24, 25, 26},
                                {0, 1, 2, 3, 4, 5, 6, 7, 8},       {18, 19, 20, 21, 22, 23, 24, 25, 26}};
  for (const auto& h : m.elements)
    for (const auto& f : face_nodes) {
      std::set<std::uint32_t> key;
      for (int i : f) key.insert(h[std::size_t(i)]);
      ++faces[key];
    }
  for (const auto& [key, count] : faces) {
    ASSERT_LE(count, 2);
    if (count == 2) continue;
    bool sphere = true, surface = true, sym_x = true, sym_y = true;
    for (auto id : key) {
      const auto& p = m.nodes[id];
      sphere = sphere && std::abs(std::hypot(p[0], p[1], p[2]) - 18) < 1e-9;
      surface = surface && std::abs(p[2]) < 1e-9, sym_x = sym_x && std::abs(p[0]) < 1e-9, sym_y = sym_y && std::abs(p[1]) < 1e-9;
    }
    EXPECT_TRUE(sphere || surface || sym_x || sym_y) << "a boundary face inside the model";
  }
}

TEST(HexHemisphere, LayerInterfacesAreElementFacesInTheSideBlocks) {
  mesh::HexHemisphereSpec s;
  s.radius_m = 30, s.size_m = 2, s.z_breaks_m = {-1.5, -4};
  const auto m = mesh::build_hex_hemisphere(s);
  // Every element lies on one side of each interface (its 27 nodes' z all above or all below, to rounding).
  for (std::size_t e = 0; e < m.elements.size(); ++e)
    for (double zi : s.z_breaks_m) {
      bool above = false, below = false;
      for (auto id : m.elements[e]) above = above || m.nodes[id][2] > zi + 1e-9, below = below || m.nodes[id][2] < zi - 1e-9;
      EXPECT_FALSE(above && below) << "element " << e << " (block " << int(m.block[e]) << ") straddles z = " << zi;
    }
  const double exact = 0.25 * 2.0 / 3.0 * std::numbers::pi * 30 * 30 * 30;
  EXPECT_NEAR(gll_volume(m, 4) / exact, 1, 1e-4);
}

TEST(HexHemisphere, BadSpecsAreRefused) {
  mesh::HexHemisphereSpec s;
  s.radius_m = 20, s.core_m = 12;  // 12 sqrt 3 > 0.95 R
  EXPECT_THROW(mesh::build_hex_hemisphere(s), std::invalid_argument);
  s.core_m = 0, s.size_m = 0;
  EXPECT_THROW(mesh::build_hex_hemisphere(s), std::invalid_argument);
  s.size_m = 2, s.z_breaks_m = {1};
  EXPECT_THROW(mesh::build_hex_hemisphere(s), std::invalid_argument);
  s.z_breaks_m = {}, s.radius_m = -1;
  EXPECT_THROW(mesh::build_hex_hemisphere(s), std::invalid_argument);
}
