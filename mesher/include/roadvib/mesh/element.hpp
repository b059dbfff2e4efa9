// Element topology of the mesh: outward-oriented local faces, corner edges and corner counts of each element
// type, in the VTK node orders of ground_mesh.hpp. Reference elements, shape functions and quadrature are the
// generated kernels' (kernels.hpp).
#pragma once

#include <array>
#include <vector>

#include "roadvib/mesh/ground_mesh.hpp"

namespace roadvib::mesh {

/// A local face: node positions within the element (corners counter-clockwise seen from outside,
/// then mid-edge nodes for quadratic elements).
struct LocalFace {
  int n = 0;
  std::array<int, 8> node{};
};

/// Local faces of an element type, outward: tets 4 (VTK order: 013, 123, 203, 021), wedges 5 (vtkWedge's:
/// 012 inner, 354 outer, sides 0341, 1452, 2530), hexes 6 (bottom 0321, top 4567, sides 0154, 1265, 2376, 3047).
const std::vector<LocalFace>& local_faces(ElementType t);

/// Corner-to-corner edges of an element type (local node pairs); for tet10 and wedge15, mid-edge node
/// corner_count + k sits on edge k.
const std::vector<std::array<int, 2>>& local_edges(ElementType t);

/// Number of corner nodes (4, 4, 6, 6, 8).
int corner_count(ElementType t);

}  // namespace roadvib::mesh
