// The mesher's schema: every input of GroundMeshSpec as a key of the [mesh] table of a case file and an
// option of mesh_ground; the refined boxes and requested points as arrays of tables ([[mesh.refined]],
// [[mesh.points]]).
#include <fmt/format.h>

#include <toml++/toml.h>

#include "roadvib/common/error.hpp"
#include "roadvib/mesh/mesh_io.hpp"

namespace roadvib::mesh {

namespace {

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

Vec3 vec3(const toml::node& n, const std::string& item, const std::string& file) {
  const auto* a = n.as_array();
  if (!a || a->size() != 3) throw InputError(item, "expected [x, y, z] in m", file, line_of(n));
  Vec3 v{};
  for (std::size_t i = 0; i < 3; ++i) {
    auto x = (*a)[i].value<double>();
    if (!x) throw InputError(fmt::format("{}[{}]", item, i), "expected a number", file, line_of((*a)[i]));
    v[i] = *x;
  }
  return v;
}

std::string text(const toml::node& n, const std::string& item, const std::string& file) {
  if (auto v = n.value_exact<std::string>()) return *v;
  throw InputError(item, "expected a string", file, line_of(n));
}

/// Calls f(table, item) for each table of an array of tables.
template <class F>
void each_table(const void* node, const std::string& item, const std::string& file, F f) {
  const auto& n = *static_cast<const toml::node*>(node);
  const auto* a = n.as_array();
  if (!a) throw InputError(item, "expected an array of tables ([[" + item + "]])", file, line_of(n));
  for (std::size_t i = 0; i < a->size(); ++i) {
    const auto* t = (*a)[i].as_table();
    if (!t) throw InputError(item, "expected a table", file, line_of((*a)[i]));
    f(*t, fmt::format("{}[{}]", item, i));
  }
}

std::string vec3_text(const Vec3& v) { return fmt::format("[{}, {}, {}]", exact(v[0]), exact(v[1]), exact(v[2])); }

}  // namespace

void mesh_schema(Schema& s, GroundMeshSpec& g) {
  s.add("radius_m", g.radius_m, "hemisphere radius, shell included, m");
  s.add("layer_depths_m", g.layer_depths_m, "depths of the soil layer interfaces, m (increasing)");
  s.add("soil_layer_names", g.soil_layer_names, "names of the soil layers, top down, the half-space last");
  s.add("interior_size_m", g.interior_size_m, "default tetrahedron edge, m");
  s.add("grading", g.grading, "growth of the element size away from refined regions, m per m");
  s.add("default_refined_regions", g.default_refined_regions, "refine the road zone and the receiver line");
  s.add("refined_size_m", g.refined_size_m, "edge in the road zone and along the receiver line, m");
  s.add("refined_depth_m", g.refined_depth_m, "depth of the default refined regions below z = 0, m");
  s.add("shell_thickness_m", g.shell_thickness_m, "radial thickness of the prism shell, m");
  s.add("shell_layers", g.shell_layers, "prisms through the shell thickness");
  s.add("facet_distance_m", g.facet_distance_m, "CGAL facet_distance: chord error on the sphere, m");
  s.add("cell_size_factor", g.cell_size_factor, "CGAL cell_size / target edge (circumradius bound)");
  s.add("facet_size_factor", g.facet_size_factor, "CGAL facet_size / target edge");
  s.add("min_dihedral_target_deg", g.min_dihedral_target_deg, "sliver perturbation and exudation bound, deg");
  s.add("perturb", g.perturb, "CGAL sliver perturbation before exudation");
  s.add("optimise_time_limit_s", g.optimise_time_limit_s, "time limit of perturbation and of exudation, s (0: none)");
  s.add("order", g.order, "1: tet4 + wedge6, 2: tet10 + wedge15 (the road stays hex8)");
  s.add("seed", g.seed, "CGAL random seed");
  s.add("parallel", g.parallel, "CGAL Parallel_tag with TBB (faster, not reproducible)");
  s.add("road", g.road, "the road strip of hexahedra on top of the soil");
  s.add("road_width_m", g.road_width_m, "road width, m");
  s.add("road_axis_y_m", g.road_axis_y_m, "y of the road axis (the truck's axis is y = 0), m");
  s.add("road_length_m", g.road_length_m, "road length inside the model, centred on x = 0, m");
  s.add("road_layer_thickness_m", g.road_layer_thickness_m, "road layer thicknesses, top to bottom, m");
  s.add("road_layer_names", g.road_layer_names, "road layer names, top to bottom");
  s.add("road_size_m", g.road_size_m, "in-plane hexahedron size of the road, m");
  s.add("road_layer_max_size_m", g.road_layer_max_size_m, "largest hexahedron height in a road layer, m");
  s.add("default_points", g.default_points, "request the nodes \"load\" and the receivers d0m.. at (0, -d, top)");
  s.add("receiver_max_distance_m", g.receiver_max_distance_m, "receivers every receiver_spacing_m up to this distance, m");
  s.add("receiver_spacing_m", g.receiver_spacing_m, "spacing of the default receivers, m");
  s.add_toml(
      "refined", "more refined boxes: [[mesh.refined]] name, min_m = [x, y, z], max_m, size_m",
      [&g](const void* node, const std::string& item, const std::string& file) {
        each_table(node, item, file, [&](const toml::table& t, const std::string& it) {
          SizedBox b;
          for (const auto& [k, v] : t) {
            const std::string key(k.str()), i2 = it + "." + key;
            if (key == "name") b.name = text(v, i2, file);
            else if (key == "min_m") b.min_m = vec3(v, i2, file);
            else if (key == "max_m") b.max_m = vec3(v, i2, file);
            else if (key == "size_m" && v.value<double>()) b.size_m = *v.value<double>();
            else throw InputError(i2, "unknown key or wrong type (expected name, min_m, max_m, size_m)", file, line_of(v));
          }
          g.refined_regions.push_back(b);
        });
      },
      [&g](const std::string& prefix) {
        std::string o;
        for (const auto& b : g.refined_regions)
          o += fmt::format("\n[[{}refined]]\nname = {}\nmin_m = {}\nmax_m = {}\nsize_m = {}\n", prefix, toml_value(b.name),
                           vec3_text(b.min_m), vec3_text(b.max_m), toml_value(b.size_m));
        return o;
      });
  s.add_toml(
      "points", "more requested nodes: [[mesh.points]] name, position_m = [x, y, z]",
      [&g](const void* node, const std::string& item, const std::string& file) {
        each_table(node, item, file, [&](const toml::table& t, const std::string& it) {
          RequestedPoint p;
          for (const auto& [k, v] : t) {
            const std::string key(k.str()), i2 = it + "." + key;
            if (key == "name") p.name = text(v, i2, file);
            else if (key == "position_m") p.position_m = vec3(v, i2, file);
            else throw InputError(i2, "unknown key (expected name, position_m)", file, line_of(v));
          }
          g.points.push_back(p);
        });
      },
      [&g](const std::string& prefix) {
        std::string o;
        for (const auto& p : g.points)
          o += fmt::format("\n[[{}points]]\nname = {}\nposition_m = {}\n", prefix, toml_value(p.name), vec3_text(p.position_m));
        return o;
      });
}

GroundMeshSpec read_mesh_spec(const std::filesystem::path& file, GroundMeshSpec base) {
  Schema s("mesh_ground", "mesh");
  mesh_schema(s, base);
  s.apply_toml(file.string(), "mesh");
  return base;
}

}  // namespace roadvib::mesh
