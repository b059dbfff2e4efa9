// build_ground_mesh: validate the inputs, mesh the interior with CGAL, snap, classify its boundary,
// (order 2: tet10), extrude the shell, lay the road and its ties, find the requested nodes.
#include <cstdio>

#include <fmt/format.h>

#include "parts.hpp"
#include "roadvib/common/resources.hpp"
#include "roadvib/mesh/ground_mesh.hpp"

namespace roadvib::mesh {

std::size_t GroundMesh::n_elements() const {
  std::size_t n = 0;
  for (const auto* b : blocks()) n += b->size();
  return n;
}

GroundMesh build_ground_mesh(const GroundMeshSpec& spec, bool verbose) {
  const Stopwatch clock;
  auto elapsed = [&] { return clock.seconds(); };
  auto stage = [&](const std::string& what) {
    if (verbose) std::fprintf(stderr, "mesh_ground: %7.1f s  %s\n", elapsed(), what.c_str());
  };

  GroundMesh m;
  m.spec = resolved(spec);  // throws InputError before any work
  const GroundMeshSpec& s = m.spec;
  m.inner_radius_m = s.radius_m - s.shell_thickness_m;
  m.region_names = s.soil_layer_names;
  m.n_soil_regions = static_cast<int>(s.soil_layer_names.size());
  if (s.road) m.region_names.insert(m.region_names.end(), s.road_layer_names.begin(), s.road_layer_names.end());

  detail::InteriorRequest rq;
  rq.radius_m = m.inner_radius_m;
  rq.interface_depths_m = s.layer_depths_m;
  rq.size_m = [&s](const detail::Point& p) { return detail::size_field(s, p); };
  detail::feature_lines(s, m.inner_radius_m, rq.polylines, rq.corners);
  rq.facet_distance_m = s.facet_distance_m;
  rq.cell_size_factor = s.cell_size_factor;
  rq.perturb = s.perturb;
  rq.optimise_time_limit_s = s.optimise_time_limit_s;
  rq.facet_size_factor = s.facet_size_factor;
  rq.sliver_bound_deg = s.min_dihedral_target_deg;
  rq.seed = s.seed;
  rq.parallel = s.parallel;
  rq.stage = stage;
  detail::InteriorResult interior = detail::mesh_interior(rq);
  stage(fmt::format("interior: {} vertices, {} tetrahedra; snapping and classifying the boundary", interior.points.size(),
                    interior.tets.size()));
  detail::snap_to_surfaces(interior, s, m.inner_radius_m);
  detail::add_interior(m, interior);
  interior = {};
  if (s.order == 2) {
    stage("order 2: mid-edge nodes (tet10)");
    detail::make_quadratic_interior(m);
  }
  stage("extruding the shell");
  detail::add_shell(m);
  if (s.road) {
    stage("road hexahedra and ties");
    detail::add_road(m);
  }
  detail::add_requested_nodes(m);
  m.seconds = elapsed();
  m.peak_memory_mb = roadvib::peak_rss_mb();
  stage(fmt::format("done: {} nodes, {} elements", m.nodes.size(), m.n_elements()));
  return m;
}

}  // namespace roadvib::mesh
