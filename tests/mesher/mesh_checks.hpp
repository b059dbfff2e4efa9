// Independent checks of a GroundMesh used by the mesher tests: face topology and
// geometry, the ring's solid angle, layer membership, edge sizes in refined regions, conformity.
#pragma once

#include <string>
#include <vector>

#include "roadvib/mesh/ground_mesh.hpp"

namespace roadvib::mesh::check {

/// Every element face appears once or twice; the faces met once are exactly the union of the face sets
/// free_surface, road_top, infinite_ring, road_bottom and soil_under_road (each face once). Returns the
/// list of problems (empty = good).
std::vector<std::string> face_topology(const GroundMesh& m);

/// Geometry of the boundary face sets: free_surface on z = 0 (soil) or on the road's sides, road_top on
/// z = road thickness, road_bottom and soil_under_road on z = 0, ring nodes on |P| = R.
std::vector<std::string> face_geometry(const GroundMesh& m);

/// Sum of the solid angles of the ring faces seen from the pole (Van Oosterom & Strackee, IEEE Trans.
/// Biomed. Eng. 30 (1983) 125): 2 pi when the ring covers the whole buried hemisphere.
double ring_solid_angle(const GroundMesh& m);

/// Elements with a node outside their layer's z range (soil layers and road layers).
std::size_t elements_outside_their_layer(const GroundMesh& m);

/// Fraction of the interior edges with both ends in box b that are at most factor x b.size_m.
double fraction_of_edges_within(const GroundMesh& m, const SizedBox& b, double factor, std::size_t& n_edges);

/// Patch test: nodal values of u(x) = a + B x, road-bottom nodes set through the ties only; returns
/// the largest |u_h - u| / |u|_max over the points of every element's kernel mass rule and over the tie nodes.
double linear_field_error(const GroundMesh& m);

/// Interior faces on the shell interface whose nodes (corners and mid-edges) are not exactly the nodes
/// of a shell prism's inner face (conformity).
std::size_t nonconforming_interface_faces(const GroundMesh& m);

}  // namespace roadvib::mesh::check
