// A hemisphere of curved hexahedra for the spectral-element route: a rectilinear core [-b, b] x [-a, a] x [-a, 0]
// (or its quarter, x, y >= 0), with an optional road strip of bricks on its top, whose outer faces are carried along rays from the centre onto the sphere of radius R
// (the "inflated cube" of cubed-sphere meshes: Ronchi, Iacono and Paolucci, J. Comput. Phys. 124 (1996) 93,
// here with the core kept flat and the blend linear along each ray). z up, free surface z = 0, the centre at
// the origin. Elements are 27-node hexahedra, their geometry only (the control nodes of SPECFEM3D's meshes); a
// spectral-element solver puts its GLL points at the images of the reference GLL points under each element's
// quadratic map.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "roadvib/mesh/ground_mesh.hpp"

namespace roadvib::mesh {

struct HexHemisphereSpec {
  double radius_m = 36;      ///< R: the sphere, where the absorbing faces lie
  double core_m = 0;         ///< a: the core's half-width along y and its depth; 0 -> R / 2.5
  double core_x_m = 0;       ///< the core's half-length along x (the road's direction); 0 -> a
  /// The core's depth c; 0 -> a. A shallower core (the layers' interfaces must lie inside it) lengthens the rays
  /// from its bottom corners, the shortest of the blocks, whose elements set the explicit step.
  double core_depth_m = 0;
  double size_m = 2;         ///< element edge in the core
  double radial_size_m = 0;  ///< element length along the rays at the core's face centres; 0 -> size_m
  bool quarter = true;       ///< x, y >= 0 only (the planes x = 0 and y = 0 are symmetry planes)
  /// Depths z < 0 inside the core where element faces must lie (layer interfaces).
  std::vector<double> z_breaks_m;
  /// Grid lines inside the core along x and y (e.g. the road's ends and edges, the wheel tracks).
  std::vector<double> x_breaks_m, y_breaks_m;
  /// A road strip on top of the core (z from 0 to road_z_m.back()), along x over |x| <= road_length_m / 2, y
  /// within road_axis_y_m -+ road_width_m / 2 (grid lines of the core), its elements' edges through its
  /// thickness road_z_m (from 0 up; empty: no road). The strip must lie inside the core.
  std::vector<double> road_z_m;
  double road_width_m = 7, road_axis_y_m = 1.75, road_length_m = 40;
};

/// Node (i, j, k), each 0..2 along the element's reference axes xi, eta, zeta, is at i + 3 j + 9 k.
using Hex27 = std::array<std::uint32_t, 27>;

struct HexHemisphere {
  HexHemisphereSpec spec;  ///< resolved
  std::vector<std::array<double, 3>> nodes;
  std::vector<Hex27> elements;
  /// Per element: 0 the core, 1 + f the block over the core's face f (x+, y+, z-, then x-, y- for a whole
  /// hemisphere), 6 the road. In the blocks zeta runs along the rays, so the face zeta = +1 of an element with
  /// on_sphere set lies on the sphere.
  std::vector<std::uint8_t> block, on_sphere;
  /// The core's element edges along x, y and z.
  std::vector<double> core_x_m, core_y_m, core_z_m;
  std::size_t n_radial = 0;  ///< elements along each ray of a block
  /// The top surface over the core's cells (ix, iy) at ix + nx iy, nx = core_x_m.size() - 1: the element whose
  /// face zeta = +1 is the top there (the road's top on the strip, the soil's z = 0 beside it) and its z.
  std::vector<std::uint32_t> top_element;
  std::vector<double> top_z_m;
  bool has_road() const { return !spec.road_z_m.empty(); }
  double road_top_z_m() const { return has_road() ? spec.road_z_m.back() : 0.0; }
  double road_y_min_m() const { return spec.road_axis_y_m - 0.5 * spec.road_width_m; }
  double road_y_max_m() const { return spec.road_axis_y_m + 0.5 * spec.road_width_m; }
};

/// The resolved spec (defaults filled in) or std::invalid_argument naming what is wrong.
HexHemisphereSpec resolved(const HexHemisphereSpec& spec);
HexHemisphere build_hex_hemisphere(const HexHemisphereSpec& spec);

/// The mesh as a VTK XML unstructured grid of triquadratic hexahedra (VTK cell 29), cell data block and
/// on_sphere, for ParaView.
void write_hex_vtu(const std::filesystem::path& path, const HexHemisphere& m);

}  // namespace roadvib::mesh

namespace roadvib::mesh {

/// DIR/hex_mesh.json, what `ground_response --mesh DIR` reads: {"format": "roadvib hexahedral hemisphere 1", "spec":
/// {...}, "nodes_m": [x, y, z, ...], "elements": [27 ids per element, ...], "block": [...], "on_sphere": [...],
/// "core_x_m", "core_y_m", "core_z_m", "n_radial", "top_element", "top_z_m"}.
void write_hex_json(const std::filesystem::path& path, const HexHemisphere& m);
/// Reads it back; std::invalid_argument naming the file and what is wrong (not this format, sizes that do not
/// agree, node ids out of range).
HexHemisphere read_hex_json(const std::filesystem::path& path);

}  // namespace roadvib::mesh

namespace roadvib::mesh {

/// The hexahedral hemisphere of the paper's model from the mesher's inputs: radius (0: twice the farthest
/// receiver), the soil interfaces, the road strip (its layers grouped top-down into elements at least
/// road_min_element_m thick, as the spectral-element box groups them), the core's half-width
/// max(R / 2.5, the road strip, the receivers' start) and half-length max(that, half the road), element edge size_m.
HexHemisphereSpec hex_spec_from(const GroundMeshSpec& g, double radius_m, double size_m, double road_min_element_m = 0.3);

}  // namespace roadvib::mesh
