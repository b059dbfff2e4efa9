// The mesher's checks on a small model (R = 8 m, coarse sizes; the full model is the benchmark):
// volumes against the closed-form spherical segments, free-surface area, positive volumes, face sharing,
// boundary classification, ring coverage, one layer per element, refined-region sizes, the linear patch
// test across the shell interface and the road tie, requested nodes, reproducibility, order 2.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "mesh_checks.hpp"
#include "roadvib/mesh/element.hpp"
#include "roadvib/mesh/mesh_io.hpp"
#include "roadvib/mesh/mesh_quality.hpp"

using namespace roadvib::mesh;

namespace {

GroundMeshSpec small_spec(int order = 1) {
  GroundMeshSpec s;
  s.radius_m = 8;
  s.road_length_m = 6;
  s.receiver_max_distance_m = 6;
  s.interior_size_m = 0.8;
  s.refined_size_m = 0.5;
  s.refined_depth_m = 0.8;
  s.facet_distance_m = 0.01;
  s.order = order;
  // Requested points off the receiver line: on the soil surface, buried, on the road top off the grid.
  s.points = {{"p_surface", {2.0, -3.0, 0.0}}, {"p_buried", {1.0, -2.0, -2.5}}, {"p_road", {1.1, 2.05, 0.85}}};
  return s;
}

const GroundMesh& small_mesh() {
  static const GroundMesh m = build_ground_mesh(small_spec());
  return m;
}
const GroundMesh& small_mesh_order2() {
  static const GroundMesh m = build_ground_mesh(small_spec(2));
  return m;
}

void expect_volumes(const GroundMesh& m, double soil_tol) {
  const MeshStats st = mesh_stats(m);
  const auto exact = exact_volumes_m3(m.spec);
  const double R = m.spec.radius_m;
  double soil = 0;
  for (const auto& n : m.spec.soil_layer_names) soil += st.volume_m3.at(n);
  EXPECT_NEAR(soil, 2.0 / 3.0 * std::numbers::pi * R * R * R, soil_tol * 2.0 / 3.0 * std::numbers::pi * R * R * R);
  for (const auto& name : m.region_names)
    EXPECT_NEAR(st.volume_m3.at(name), exact.at(name), 0.01 * exact.at(name)) << name;
  EXPECT_GT(st.min_volume_m3, 0.0);
}

}  // namespace

TEST(MesherMesh, VolumesMatchSphericalSegments) { expect_volumes(small_mesh(), 0.005); }

TEST(MesherMesh, FreeSurfaceArea) {
  const GroundMesh& m = small_mesh();
  const double R = m.spec.radius_m, road = m.spec.road_length_m * m.spec.road_width_m;
  double soil_free = 0, under = 0;
  for (const auto& f : m.face_sets.at("free_surface"))
    if (f.type != ElementType::hex8) soil_free += face_area_m2(m, f);
  for (const auto& f : m.face_sets.at("soil_under_road")) under += face_area_m2(m, f);
  const double exact = std::numbers::pi * R * R - road;
  EXPECT_NEAR(soil_free, exact, 0.005 * exact);
  EXPECT_NEAR(under, road, 1e-9 * road);  // the road outline is a protected feature
  double top = 0;
  for (const auto& f : m.face_sets.at("road_top")) top += face_area_m2(m, f);
  EXPECT_NEAR(top, road, 1e-9 * road);
}

TEST(MesherMesh, PositiveVolumesAndQuality) {
  const GroundMesh& m = small_mesh();
  for (const auto* b : m.blocks())
    for (std::size_t e = 0; e < b->size(); ++e) {
      ASSERT_GT(element_volume(m, *b, e), 0.0) << element_type_name(b->type) << " " << e;
      ASSERT_GT(element_jacobian_ratio(m, *b, e), 0.0) << element_type_name(b->type) << " " << e;
    }
  // Slivers removed by perturbation and exudation: CGAL's target is 10 degrees; a few tetrahedra
  // pinned by protected features may stay slightly below it.
  std::size_t below = 0;
  for (std::size_t e = 0; e < m.tet4.size(); ++e)
    if (element_min_dihedral_deg(m, m.tet4, e) < 10.0) ++below;
  EXPECT_LE(below, m.tet4.size() / 1000) << below << " tetrahedra below 10 degrees";
}

TEST(MesherMesh, FacesSharedOnceOrTwiceAndClassified) {
  const GroundMesh& m = small_mesh();
  for (const auto& p : check::face_topology(m)) ADD_FAILURE() << p;
  for (const auto& p : check::face_geometry(m)) ADD_FAILURE() << p;
  EXPECT_EQ(check::nonconforming_interface_faces(m), 0u);
  EXPECT_EQ(m.face_sets.at("road_bottom").size(), m.face_sets.at("road_top").size());
}

TEST(MesherMesh, RingCoversTheBuriedBorder) {
  const GroundMesh& m = small_mesh();
  EXPECT_NEAR(check::ring_solid_angle(m), 2 * std::numbers::pi, 1e-9);
  ASSERT_EQ(m.ring.faces.size(), m.ring.normal.size());
  for (std::size_t f = 0; f < m.ring.faces.size(); ++f) {
    Vec3 c{0, 0, 0};
    for (int j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k) c[k] += m.nodes[m.ring.faces[f].nodes[static_cast<std::size_t>(j)]][k] / 3;
    const double radial = (c[0] * m.ring.normal[f][0] + c[1] * m.ring.normal[f][1] + c[2] * m.ring.normal[f][2]) /
                          std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    ASSERT_GT(radial, 0.9) << "ring face " << f << " normal not outward";
    ASSERT_GT(m.ring.area_m2[f], 0.0);
  }
}

TEST(MesherMesh, EveryElementInOneLayer) {
  EXPECT_EQ(check::elements_outside_their_layer(small_mesh()), 0u);
  EXPECT_EQ(check::elements_outside_their_layer(small_mesh_order2()), 0u);
}

TEST(MesherMesh, RefinedRegionsMeetTheirSize) {
  const GroundMesh& m = small_mesh();
  ASSERT_FALSE(m.spec.refined_regions.empty());
  for (const auto& b : m.spec.refined_regions) {
    std::size_t n = 0;
    const double f = check::fraction_of_edges_within(m, b, 1.2, n);
    EXPECT_GT(n, 100u) << b.name;
    EXPECT_GE(f, 0.95) << b.name << ": " << n << " edges";
  }
}

TEST(MesherMesh, LinearFieldPassesShellInterfaceAndRoadTie) {
  const GroundMesh& m = small_mesh();
  // Every road-bottom node is tied, once.
  std::set<std::size_t> bottom, tied;
  for (const auto& f : m.face_sets.at("road_bottom"))
    for (int j = 0; j < 4; ++j) bottom.insert(f.nodes[static_cast<std::size_t>(j)]);
  for (const auto& t : m.ties) EXPECT_TRUE(tied.insert(t.node).second);
  EXPECT_EQ(bottom, tied);
  EXPECT_LT(check::linear_field_error(m), 1e-12);
  EXPECT_LT(check::linear_field_error(small_mesh_order2()), 1e-12);
}

TEST(MesherMesh, RequestedPointsAreNodes) {
  const GroundMesh& m = small_mesh();
  ASSERT_EQ(m.node_sets.size(), m.spec.points.size());
  for (const auto& p : m.spec.points) {
    const auto& ids = m.node_sets.at(p.name);
    ASSERT_EQ(ids.size(), 1u);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(m.nodes[ids[0]][k], p.position_m[k], 1e-9) << p.name;
  }
  EXPECT_EQ(m.node_sets.at("d0m"), m.node_sets.at("load"));
  EXPECT_DOUBLE_EQ(m.nodes[m.node_sets.at("d1m")[0]][2], m.spec.road_thickness_m());
  EXPECT_DOUBLE_EQ(m.nodes[m.node_sets.at("d2m")[0]][2], 0.0);
}

TEST(MesherMesh, SameInputsSameMesh) {
  const GroundMesh again = build_ground_mesh(small_spec());
  const GroundMesh& m = small_mesh();
  ASSERT_EQ(again.nodes.size(), m.nodes.size());
  EXPECT_TRUE(again.nodes == m.nodes);
  EXPECT_TRUE(again.tet4.connectivity == m.tet4.connectivity);
  EXPECT_TRUE(again.wedge6.connectivity == m.wedge6.connectivity);
}

TEST(MesherMesh, QuadraticInteriorAndShell) {
  const GroundMesh& m = small_mesh_order2();
  EXPECT_EQ(m.tet4.size(), 0u);
  EXPECT_GT(m.tet10.size(), 0u);
  EXPECT_EQ(m.wedge15.size(), m.face_sets.at("shell_interface").size());
  for (const auto& p : check::face_topology(m)) ADD_FAILURE() << p;
  for (const auto& p : check::face_geometry(m)) ADD_FAILURE() << p;
  EXPECT_EQ(check::nonconforming_interface_faces(m), 0u);
  // Mid-edge nodes of the curved border lie on the spheres.
  for (const auto& f : m.face_sets.at("shell_interface"))
    for (int j = 3; j < 6; ++j) {
      const Vec3& p = m.nodes[f.nodes[static_cast<std::size_t>(j)]];
      ASSERT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), m.inner_radius_m, 1e-9);
    }
  for (const auto& f : m.ring.faces)
    for (int j = 3; j < 6; ++j) {
      const Vec3& p = m.nodes[f.nodes[static_cast<std::size_t>(j)]];
      ASSERT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), m.spec.radius_m, 1e-9);
    }
  expect_volumes(m, 0.005);
}

TEST(MesherMesh, SoilOnlyModel) {
  GroundMeshSpec s = small_spec();
  s.road = false;
  s.points.clear();
  const GroundMesh m = build_ground_mesh(s);
  EXPECT_EQ(m.hex8.size(), 0u);
  EXPECT_TRUE(m.ties.empty());
  for (const auto& p : check::face_topology(m)) ADD_FAILURE() << p;
  for (const auto& p : check::face_geometry(m)) ADD_FAILURE() << p;
  EXPECT_NEAR(check::ring_solid_angle(m), 2 * std::numbers::pi, 1e-9);
  EXPECT_DOUBLE_EQ(m.nodes[m.node_sets.at("load")[0]][2], 0.0);  // the load point is on the soil
  expect_volumes(m, 0.005);
}

// The load point at the origin as the only requested point on the line x = 0, y <= 0 (receivers along +y
// only, none mirrored to -y): a single line point makes no polyline and was once dropped, so that the build
// stopped with "requested point 'load' ... is not a mesh node". Soil only, as in the lamb case.
TEST(MesherMesh, LoneOriginPointIsANode) {
  GroundMeshSpec s = small_spec();
  s.road = false;
  s.default_points = false;
  s.points = {{"load", {0.0, 0.0, 0.0}}, {"r3m", {0.0, 3.0, 0.0}}};
  const GroundMesh m = build_ground_mesh(s);
  for (const auto& p : s.points) {
    ASSERT_EQ(m.node_sets.count(p.name), 1u) << p.name;
    const Vec3& x = m.nodes[m.node_sets.at(p.name).at(0)];
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(x[k], p.position_m[k], 1e-9) << p.name;
  }
}
