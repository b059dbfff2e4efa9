// mesh_report.json (the mesh's counts, volumes and quality figures) and the exact region volumes it is
// compared with.
#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "roadvib/mesh/element.hpp"
#include "roadvib/mesh/mesh_io.hpp"

namespace roadvib::mesh {

std::map<std::string, double> exact_volumes_m3(const GroundMeshSpec& s) {
  // Spherical segment of the hemisphere z in [-b, -a]: pi [R^2 (b - a) - (b^3 - a^3) / 3].
  const double R = s.radius_m, pi = std::numbers::pi;
  std::map<std::string, double> v;
  double a = 0;
  for (std::size_t k = 0; k <= s.layer_depths_m.size(); ++k) {
    const double b = k < s.layer_depths_m.size() ? s.layer_depths_m[k] : R;
    v[s.soil_layer_names[k]] = pi * (R * R * (b - a) - (b * b * b - a * a * a) / 3);
    a = b;
  }
  double total = 2.0 / 3.0 * pi * R * R * R;
  if (s.road)
    for (std::size_t k = 0; k < s.road_layer_thickness_m.size(); ++k) {
      v[s.road_layer_names[k]] = s.road_length_m * s.road_width_m * s.road_layer_thickness_m[k];
      total += v[s.road_layer_names[k]];
    }
  v["total"] = total;
  return v;
}

namespace {
std::string num(double x) { return std::isfinite(x) ? fmt::format("{:.10g}", x) : "null"; }
template <class Map>
std::string object(const Map& m, int indent) {
  std::string out = "{";
  bool first = true;
  for (const auto& [k, v] : m) {
    out += fmt::format("{}\n{:{}}\"{}\": {}", first ? "" : ",", "", indent + 2, k, num(static_cast<double>(v)));
    first = false;
  }
  return out + fmt::format("\n{:{}}}}", "", indent);
}
}  // namespace

void write_report_json(const std::filesystem::path& path, const GroundMesh& m, const MeshStats& s,
                       const MeshEstimate* estimate) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path.string());
  std::map<std::string, double> n_el;
  for (const auto* b : m.blocks())
    if (b->size()) n_el[element_type_name(b->type)] = static_cast<double>(b->size());
  n_el["total"] = static_cast<double>(m.n_elements());
  std::map<std::string, double> faces, nodesets;
  for (const auto& [k, v] : m.face_sets) faces[k] = static_cast<double>(v.size());
  for (const auto& [k, v] : m.node_sets) nodesets[k] = static_cast<double>(v.front());
  double ring_area = 0;
  for (double a : m.ring.area_m2) ring_area += a;
  f << "{\n"
    << "  \"data_status\": \"representative (validation-case.md): geometry defaults are not the measured site\",\n"
    << "  \"radius_m\": " << num(m.spec.radius_m) << ",\n"
    << "  \"inner_radius_m\": " << num(m.inner_radius_m) << ",\n"
    << "  \"order\": " << m.spec.order << ",\n"
    << "  \"seed\": " << m.spec.seed << ",\n"
    << "  \"n_nodes\": " << m.nodes.size() << ",\n"
    << "  \"n_elements\": " << object(n_el, 2) << ",\n"
    << "  \"volume_m3\": " << object(s.volume_m3, 2) << ",\n"
    << "  \"exact_volume_m3\": " << object(exact_volumes_m3(m.spec), 2) << ",\n"
    << "  \"min_dihedral_deg\": " << num(s.min_dihedral_deg) << ",\n"
    << "  \"min_dihedral_shell_deg\": " << num(s.min_dihedral_shell_deg) << ",\n"
    << "  \"min_dihedral_road_deg\": " << num(s.min_dihedral_road_deg) << ",\n"
    << "  \"min_element_volume_m3\": " << num(s.min_volume_m3) << ",\n"
    << "  \"median_edge_m\": " << object(s.median_edge_m, 2) << ",\n"
    << "  \"max_edge_m\": " << object(s.max_edge_m, 2) << ",\n"
    << "  \"refined_edge_fraction_le_1.2_target\": " << object(s.refined_edge_fraction, 2) << ",\n"
    << "  \"soil_surface_area_m2\": " << num(s.free_surface_area_m2) << ",\n"
    << "  \"infinite_ring_area_m2\": " << num(ring_area) << ",\n"
    << "  \"n_ties\": " << m.ties.size() << ",\n"
    << "  \"n_faces\": " << object(faces, 2) << ",\n"
    << "  \"requested_node_id\": " << object(nodesets, 2) << ",\n"
    << "  \"seconds\": " << num(m.seconds) << ",\n"
    << "  \"peak_memory_mb\": " << num(m.peak_memory_mb);
  if (estimate) {
    nlohmann::json j = estimate_json(estimate->resources);
    j["tetrahedra"] = estimate->tetrahedra, j["prisms"] = estimate->prisms, j["hexahedra"] = estimate->hexahedra;
    j["elements"] = estimate->elements(), j["nodes"] = estimate->nodes;
    f << ",\n  \"estimate\": " << j.dump();
  }
  f << "\n}\n";
  if (!f) throw std::runtime_error("error writing " + path.string());
}

}  // namespace roadvib::mesh
