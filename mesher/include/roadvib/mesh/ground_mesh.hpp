// The ground model of the paper (section 3, Figs. 2 and 4) as a mesh for the FEM: a soil hemisphere
// (CGAL tetrahedra inside, a shell of prisms extruded from the interior's boundary triangles carrying the
// infinite-element ring) with a layered road of hexahedra on top, tied to the soil surface.
// No CGAL here: the FEM consumes GroundMesh directly.
//
// Frame: z up, soil surface z = 0, soil z <= 0, origin = load point (obstacle at x = 0, wheel path y = 0),
// road along x on top of the soil (z from 0 to the total road thickness), receiver line along -y.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace roadvib::mesh {

using Vec3 = std::array<double, 3>;

/// A box-shaped region with a target element edge length (refined regions of the interior).
struct SizedBox {
  std::string name;
  Vec3 min_m{}, max_m{};  ///< corners [m]
  double size_m = 0.3;    ///< target edge length inside the box [m]
};

/// A point that must be a mesh node (load point, receivers), exported as a node set of that name.
struct RequestedPoint {
  std::string name;
  Vec3 position_m{};
};

/// Inputs of the mesher. Defaults: the paper's model with the representative data of the validation case
/// (Ducarne, Ainalis and Kouroussis, section 3).
struct GroundMeshSpec {
  double radius_m = 30.0;                          ///< hemisphere radius, shell included [m]
  std::vector<double> layer_depths_m{1.5, 4.0};    ///< depths of the soil layer interfaces [m], increasing
  std::vector<std::string> soil_layer_names{"soil_layer_1", "soil_layer_2", "soil_halfspace"};
  double interior_size_m = 1.0;                    ///< default tetrahedron edge length [m]
  double grading = 0.25;                           ///< growth of the size with distance from a refined region [m/m]
  std::vector<SizedBox> refined_regions;           ///< empty -> road zone and receiver line (see default_refined)
  bool default_refined_regions = true;             ///< add the road zone and receiver-line boxes
  double refined_size_m = 0.3;                     ///< size of the default refined regions [m]
  double refined_depth_m = 1.0;                    ///< depth of the default refined regions below z = 0 [m]
  double shell_thickness_m = 0.8;                  ///< radial thickness of the prism shell [m]
  int shell_layers = 1;                            ///< prisms through the shell thickness
  double facet_distance_m = 0.03;                  ///< CGAL facet_distance: chord error on the sphere [m]
  double cell_size_factor = 0.61;                  ///< CGAL cell_size / target edge (circumradius bound: sqrt(3/8) h)
  double facet_size_factor = 0.58;                 ///< CGAL facet_size / target edge (h / sqrt(3))
  double min_dihedral_target_deg = 10.0;           ///< sliver perturbation and exudation bound [deg]
  bool perturb = true;                             ///< CGAL sliver perturbation before exudation
  double optimise_time_limit_s = 0;                ///< time limit of perturbation and of exudation, 0 = none [s]
  int order = 1;                                   ///< 1: tet4 + wedge6; 2: tet10 + wedge15 (road stays hex8)
  unsigned seed = 1;                               ///< CGAL random seed
  bool parallel = false;                           ///< CGAL Parallel_tag (TBB); the mesh is then not reproducible
  // Road strip along x on top of the soil surface.
  bool road = true;
  double road_width_m = 7.0;
  double road_axis_y_m = 1.75;                     ///< the truck's axis (y = 0) is 1.75 m from the road axis
  double road_length_m = 40.0;                     ///< inside the model, centred on x = 0 [m]
  std::vector<double> road_layer_thickness_m{0.15, 0.30, 0.40};  ///< top to bottom [m]
  std::vector<std::string> road_layer_names{"road_asphalt", "road_base", "road_subbase"};
  double road_size_m = 0.3;                        ///< in-plane hexahedron size [m]
  double road_layer_max_size_m = 0.3;              ///< max hexahedron height in a road layer [m]
  // Requested nodes. Receivers at (0, -d, z_top) for d = 0..receiver_max_distance_m every receiver_spacing_m.
  bool default_points = true;                      ///< add "load" and the receivers "d0m".."d24m"
  double receiver_max_distance_m = 24.0;
  double receiver_spacing_m = 1.0;
  std::vector<RequestedPoint> points;              ///< more requested points

  double road_thickness_m() const;                 ///< sum of the road layers [m]
  double road_y_min_m() const { return road_axis_y_m - 0.5 * road_width_m; }
  double road_y_max_m() const { return road_axis_y_m + 0.5 * road_width_m; }
};

/// The element kinds of the mesh. Node orders are VTK's (VTK file-format document, "Linear/Quadratic cells").
enum class ElementType { tet4, tet10, wedge6, wedge15, hex8 };
int nodes_per_element(ElementType t);
const char* element_type_name(ElementType t);
int vtk_cell_type(ElementType t);                  ///< 10, 24, 13, 26, 12

/// Which part of the model an element belongs to.
enum class Part { interior = 0, shell = 1, road = 2 };

/// Elements of one type. Node order (VTK):
///  tet4   0-3 corners, (p1-p0)x(p2-p0).(p3-p0) > 0;
///  tet10  corners then mid-edge nodes of edges 01, 12, 02, 03, 13, 23;
///  wedge6 triangle 0,1,2 (inner, on the interior side) and 3,4,5 above them (outer); as in vtkWedge.h the
///         right-hand normal (p1-p0)x(p2-p0) points away from 3,4,5 (ParaView then shows positive volumes);
///  wedge15 corners then mid-edges 01, 12, 20, 34, 45, 53, 03, 14, 25;
///  hex8   0-3 bottom counter-clockwise seen from above, 4-7 above 0-3.
struct ElementBlock {
  ElementType type = ElementType::tet4;
  std::vector<std::size_t> connectivity;  ///< nodes_per_element(type) node ids per element
  std::vector<int> region;                ///< region id per element: index into GroundMesh::region_names
  std::vector<Part> part;                 ///< part per element
  std::size_t size() const { return region.size(); }
  const std::size_t* nodes(std::size_t e) const { return connectivity.data() + e * static_cast<std::size_t>(nodes_per_element(type)); }
};

/// One face of one element: the element (block type and index in the block), the local face number
/// (element.hpp local_faces) and its nodes (3, 4, 6 or 8: corners counter-clockwise seen from outside the
/// element, then mid-edge nodes).
struct FaceRef {
  ElementType type = ElementType::tet4;
  std::size_t element = 0;
  int local_face = 0;
  int n_nodes = 0;
  std::array<std::size_t, 8> nodes{};
};

/// The outer faces of the shell, where the FEM attaches the infinite elements (Abaqus CIN3D8
/// counterparts): per face the nodes, the outward unit normal and the area; the pole from which the
/// infinite elements extend radially (the direction at a ring node P is (P - pole) / |P - pole|;
/// every ring node lies on the sphere |P - pole| = spec.radius_m).
struct InfiniteRing {
  std::vector<FaceRef> faces;
  std::vector<Vec3> normal;                ///< outward unit normal of the (flat corner) face
  std::vector<double> area_m2;             ///< area of the face [m^2]
  Vec3 pole_m{0.0, 0.0, 0.0};              ///< the pole (centre of the hemisphere)
};

/// A road-bottom node tied to the soil surface: u(node) = sum_j weight[j] u(soil_node[j]) (the soil
/// face's shape functions at the node, so a linear field passes exactly).
struct TieConstraint {
  std::size_t node = 0;                    ///< the constrained (road-bottom) node
  FaceRef soil_face;                       ///< the soil surface face containing the node
  int n = 0;                               ///< number of soil nodes (3 or 6)
  std::array<std::size_t, 6> soil_node{};
  std::array<double, 6> weight{};
};

struct GroundMesh {
  GroundMeshSpec spec;                     ///< the inputs it was built from, resolved (defaults filled in)
  std::vector<Vec3> nodes;                 ///< node coordinates [m]
  ElementBlock tet4{ElementType::tet4, {}, {}, {}}, tet10{ElementType::tet10, {}, {}, {}},
      wedge6{ElementType::wedge6, {}, {}, {}}, wedge15{ElementType::wedge15, {}, {}, {}},
      hex8{ElementType::hex8, {}, {}, {}};
  /// Region names by id: the soil layers (top first), then the road layers (top first).
  std::vector<std::string> region_names;
  int n_soil_regions = 0;                  ///< region ids 0..n_soil_regions-1 are soil, the rest road
  InfiniteRing ring;
  std::vector<TieConstraint> ties;         ///< road bottom -> soil surface
  /// Named face sets: free_surface (soil z = 0 outside the road, shell top, road sides and ends),
  /// road_top, road_bottom, soil_under_road (the tied pair), infinite_ring (= ring.faces),
  /// shell_interface (interior boundary faces on the inner sphere; conforming, listed for reference).
  std::map<std::string, std::vector<FaceRef>> face_sets;
  /// Named node sets: every requested point by name ("load", "d0m".."d24m", ...) with its one node.
  std::map<std::string, std::vector<std::size_t>> node_sets;
  double inner_radius_m = 0;               ///< radius of the interior / shell interface sphere [m]
  double seconds = 0;                      ///< wall time of the meshing [s]
  double peak_memory_mb = 0;               ///< peak resident memory of the process after meshing [MB]

  /// Blocks in a fixed order (tet4, tet10, wedge6, wedge15, hex8).
  std::array<const ElementBlock*, 5> blocks() const { return {&tet4, &tet10, &wedge6, &wedge15, &hex8}; }
  std::size_t n_elements() const;
};

/// Fills in derived defaults (refined regions, requested points) and validates; throws InputError
/// naming the item. build_ground_mesh calls it; exposed for the CLI and tests.
GroundMeshSpec resolved(const GroundMeshSpec& spec);

/// Builds the mesh. Throws InputError on bad input (before any work), SolverError if CGAL fails.
/// verbose: stage lines with elapsed time on stderr.
GroundMesh build_ground_mesh(const GroundMeshSpec& spec, bool verbose = false);

}  // namespace roadvib::mesh
