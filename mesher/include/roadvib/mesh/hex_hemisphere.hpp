// A hemisphere of curved hexahedra for the spectral-element route: a rectilinear core [-a, a]^2 x [-a, 0] (or
// its quarter, x, y >= 0) whose outer faces are carried along rays from the centre onto the sphere of radius R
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

namespace roadvib::mesh {

struct HexHemisphereSpec {
  double radius_m = 36;      ///< R: the sphere, where the absorbing faces lie
  double core_m = 0;         ///< a: the core's half-width and depth; 0 -> R / 2.5 (a sqrt 3 < R is required)
  double size_m = 2;         ///< element edge in the core
  double radial_size_m = 0;  ///< element length along the rays at the core's face centres; 0 -> size_m
  bool quarter = true;       ///< x, y >= 0 only (the planes x = 0 and y = 0 are symmetry planes)
  /// Depths z < 0 inside the core where element faces must lie (layer interfaces).
  std::vector<double> z_breaks_m;
};

/// Node (i, j, k), each 0..2 along the element's reference axes xi, eta, zeta, is at i + 3 j + 9 k.
using Hex27 = std::array<std::uint32_t, 27>;

struct HexHemisphere {
  HexHemisphereSpec spec;  ///< resolved
  std::vector<std::array<double, 3>> nodes;
  std::vector<Hex27> elements;
  /// Per element: 0 the core, 1 + f the block over the core's face f (x+, y+, z-, then x-, y- for a whole
  /// hemisphere). In the blocks zeta runs along the rays, so the face zeta = +1 of an element with
  /// on_sphere set lies on the sphere.
  std::vector<std::uint8_t> block, on_sphere;
  /// The core's element edges along x (y the same) and z.
  std::vector<double> core_x_m, core_z_m;
  std::size_t n_radial = 0;  ///< elements along each ray of a block
};

/// The resolved spec (defaults filled in) or std::invalid_argument naming what is wrong.
HexHemisphereSpec resolved(const HexHemisphereSpec& spec);
HexHemisphere build_hex_hemisphere(const HexHemisphereSpec& spec);

/// The mesh as a VTK XML unstructured grid of triquadratic hexahedra (VTK cell 29), cell data block and
/// on_sphere, for ParaView.
void write_hex_vtu(const std::filesystem::path& path, const HexHemisphere& m);

}  // namespace roadvib::mesh
