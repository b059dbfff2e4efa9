// The only CGAL translation unit of the mesher: the interior of the soil hemisphere meshed with
// tetrahedra by CGAL Mesh_3 (CGAL 5.5 manual, "3D Mesh Generation"): a labelled implicit domain
// (label = soil layer, 0 outside), protected feature polylines (layer-interface circles, surface circle,
// road outline, receiver line) and corners, a sizing field, then sliver perturbation and exudation.
#include "interior.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_domain_with_polyline_features_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Random.h>
#include <CGAL/make_mesh_3.h>

#include <cmath>
#include <unordered_map>

#include "roadvib/common/error.hpp"

namespace roadvib::mesh::detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Base_domain = CGAL::Labeled_mesh_domain_3<K>;
using Mesh_domain = CGAL::Mesh_domain_with_polyline_features_3<Base_domain>;

/// Soil layer label of a point: 1 = top layer, n+1 = the half-space, 0 outside the inner hemisphere.
struct LayerLabel {
  double r2;
  std::vector<double> depths;
  int operator()(const K::Point_3& p) const {
    const double x = p.x(), y = p.y(), z = p.z();
    if (z >= 0.0 || x * x + y * y + z * z >= r2) return 0;
    int label = 1;
    for (double d : depths)
      if (z < -d) ++label;
    return label;
  }
};

/// CGAL sizing field (point, dimension, index) -> size, a scaled copy of the request's edge field.
template <class Index>
struct ScaledField {
  const std::function<double(const Point&)>* h;
  double factor;
  double operator()(const K::Point_3& p, int, const Index&) const { return factor * (*h)({p.x(), p.y(), p.z()}); }
};

template <class Concurrency>
InteriorResult run(const InteriorRequest& rq) {
  using Tr = typename CGAL::Mesh_triangulation_3<Mesh_domain, CGAL::Default, Concurrency>::type;
  using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, typename Mesh_domain::Corner_index,
                                                       typename Mesh_domain::Curve_index>;
  using Criteria = CGAL::Mesh_criteria_3<Tr>;
  using Index = typename Mesh_domain::Index;
  namespace params = CGAL::parameters;

  CGAL::get_default_random() = CGAL::Random(rq.seed);
  CGAL::Random rng(rq.seed);
  const double rb = 1.05 * rq.radius_m;  // bounding sphere of the label function
  // error_bound is relative to the bounding sphere's diameter (CGAL Labeled_mesh_domain_3 doc):
  // 1e-7 x 2 rb keeps surface points within ~1e-5 m of the exact surfaces.
  Mesh_domain domain(LayerLabel{rq.radius_m * rq.radius_m, rq.interface_depths_m},
                     K::Sphere_3(K::Point_3(0, 0, 0), rb * rb), 1e-7, CGAL::Null_subdomain_index(), &rng);

  std::vector<std::vector<K::Point_3>> lines;
  for (const auto& pl : rq.polylines) {
    std::vector<K::Point_3> l;
    l.reserve(pl.size());
    for (const auto& p : pl) l.emplace_back(p[0], p[1], p[2]);
    lines.push_back(std::move(l));
  }
  for (const auto& c : rq.corners) domain.add_corner(K::Point_3(c[0], c[1], c[2]));
  domain.add_features(lines.begin(), lines.end());

  // Target edge h: cell_size bounds the circumradius (about 0.61 h: a regular tetrahedron's circumradius
  // is sqrt(3/8) h) and facet_size the surface Delaunay ball radius (about 0.58 h = h / sqrt(3), an
  // equilateral triangle's circumradius); edge_size is the feature edge length.
  ScaledField<Index> edge{&rq.size_m, 1.0}, facet{&rq.size_m, rq.facet_size_factor},
      cell{&rq.size_m, rq.cell_size_factor};
  Criteria criteria(params::edge_size = edge, params::facet_angle = 25.0, params::facet_size = facet,
                    params::facet_distance = rq.facet_distance_m, params::cell_radius_edge_ratio = 3.0,
                    params::cell_size = cell);

  if (rq.stage) rq.stage("protecting features and refining (CGAL Mesh_3)");
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());
  if (rq.perturb) {
    if (rq.stage) rq.stage("perturbing slivers");
    CGAL::perturb_mesh_3(c3t3, domain, params::sliver_bound = rq.sliver_bound_deg,
                         params::time_limit = rq.optimise_time_limit_s);
  }
  if (rq.stage) rq.stage("exuding slivers");
  CGAL::exude_mesh_3(c3t3, params::sliver_bound = rq.sliver_bound_deg, params::time_limit = rq.optimise_time_limit_s);
  if (rq.stage) rq.stage("extracting the tetrahedra");

  InteriorResult out;
  const Tr& tr = c3t3.triangulation();
  std::unordered_map<typename Tr::Vertex_handle, std::size_t> ids;
  // Vertices numbered in the order of the complex's cells (deterministic for the sequential mesher).
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    std::array<std::size_t, 4> t{};
    for (int i = 0; i < 4; ++i) {
      auto v = c->vertex(i);
      auto [it, fresh] = ids.try_emplace(v, out.points.size());
      if (fresh) {
        const auto p = tr.geom_traits().construct_point_3_object()(tr.point(v));
        out.points.push_back({p.x(), p.y(), p.z()});
        out.point_dimension.push_back(c3t3.in_dimension(v));
      }
      t[static_cast<std::size_t>(i)] = it->second;
    }
    out.tets.push_back(t);
    out.layer.push_back(static_cast<int>(c3t3.subdomain_index(c)) - 1);
  }
  if (out.tets.empty()) throw SolverError("CGAL Mesh_3 produced no tetrahedron (interior radius too small?)");
  return out;
}

}  // namespace

InteriorResult mesh_interior(const InteriorRequest& request) {
#ifdef CGAL_LINKED_WITH_TBB
  if (request.parallel) return run<CGAL::Parallel_tag>(request);
#endif
  return run<CGAL::Sequential_tag>(request);
}

}  // namespace roadvib::mesh::detail
