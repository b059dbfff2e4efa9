// The hexahedral hemisphere's file (hex_hemisphere.hpp): JSON with the spec, the 27-node elements and the core's
// grid, so that the ground step reads the mesher's output rather than rebuilding it.
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "roadvib/mesh/hex_hemisphere.hpp"

namespace roadvib::mesh {

namespace {

constexpr const char* kFormat = "roadvib hexahedral hemisphere 1";

nlohmann::json spec_json(const HexHemisphereSpec& s) {
  return {{"radius_m", s.radius_m},         {"core_m", s.core_m},         {"core_x_m", s.core_x_m}, {"core_depth_m", s.core_depth_m},
          {"size_m", s.size_m},             {"radial_size_m", s.radial_size_m}, {"quarter", s.quarter},
          {"z_breaks_m", s.z_breaks_m},     {"x_breaks_m", s.x_breaks_m}, {"y_breaks_m", s.y_breaks_m},
          {"road_z_m", s.road_z_m},         {"road_width_m", s.road_width_m}, {"road_axis_y_m", s.road_axis_y_m},
          {"road_length_m", s.road_length_m}};
}

}  // namespace

void write_hex_json(const std::filesystem::path& path, const HexHemisphere& m) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["spec"] = spec_json(m.spec);
  std::vector<double> xyz;
  xyz.reserve(3 * m.nodes.size());
  for (const auto& p : m.nodes) xyz.insert(xyz.end(), p.begin(), p.end());
  j["nodes_m"] = xyz;
  std::vector<std::uint32_t> ids;
  ids.reserve(27 * m.elements.size());
  for (const auto& h : m.elements) ids.insert(ids.end(), h.begin(), h.end());
  j["elements"] = ids;
  j["block"] = m.block, j["on_sphere"] = m.on_sphere;
  j["core_x_m"] = m.core_x_m, j["core_y_m"] = m.core_y_m, j["core_z_m"] = m.core_z_m;
  j["n_radial"] = m.n_radial, j["top_element"] = m.top_element, j["top_z_m"] = m.top_z_m;
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path.string());
  f << j.dump() << "\n";
  if (!f) throw std::runtime_error("error writing " + path.string());
}

HexHemisphere read_hex_json(const std::filesystem::path& path) {
  const auto fail = [&](const std::string& what) { throw std::invalid_argument(path.string() + ": " + what); };
  std::ifstream f(path);
  if (!f) fail("cannot be read (a folder written by mesh_ground --elements hexahedral holds it)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != kFormat) fail(std::string("not a hexahedral hemisphere (\"format\": \"") + kFormat + "\")");
  HexHemisphere m;
  try {
    const auto& s = j.at("spec");
    auto& p = m.spec;
    p.radius_m = s.at("radius_m"), p.core_m = s.at("core_m"), p.core_x_m = s.at("core_x_m"), p.size_m = s.at("size_m");
    p.core_depth_m = s.value("core_depth_m", p.core_m);
    p.radial_size_m = s.at("radial_size_m"), p.quarter = s.at("quarter");
    p.z_breaks_m = s.at("z_breaks_m").get<std::vector<double>>(), p.x_breaks_m = s.at("x_breaks_m").get<std::vector<double>>();
    p.y_breaks_m = s.at("y_breaks_m").get<std::vector<double>>(), p.road_z_m = s.at("road_z_m").get<std::vector<double>>();
    p.road_width_m = s.at("road_width_m"), p.road_axis_y_m = s.at("road_axis_y_m"), p.road_length_m = s.at("road_length_m");
    const auto xyz = j.at("nodes_m").get<std::vector<double>>();
    const auto ids = j.at("elements").get<std::vector<std::uint32_t>>();
    m.block = j.at("block").get<std::vector<std::uint8_t>>(), m.on_sphere = j.at("on_sphere").get<std::vector<std::uint8_t>>();
    m.core_x_m = j.at("core_x_m").get<std::vector<double>>(), m.core_y_m = j.at("core_y_m").get<std::vector<double>>();
    m.core_z_m = j.at("core_z_m").get<std::vector<double>>(), m.n_radial = j.at("n_radial");
    m.top_element = j.at("top_element").get<std::vector<std::uint32_t>>(), m.top_z_m = j.at("top_z_m").get<std::vector<double>>();
    if (xyz.size() % 3 || ids.size() % 27) fail("the node coordinates or element ids are not whole nodes or elements");
    for (std::size_t i = 0; i < xyz.size(); i += 3) m.nodes.push_back({xyz[i], xyz[i + 1], xyz[i + 2]});
    for (std::size_t e = 0; e < ids.size(); e += 27) {
      Hex27 h;
      for (std::size_t k = 0; k < 27; ++k) {
        if (ids[e + k] >= m.nodes.size()) fail("element " + std::to_string(e / 27) + " names node " + std::to_string(ids[e + k]) + ", beyond the nodes");
        h[k] = ids[e + k];
      }
      m.elements.push_back(h);
    }
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("a key is missing or has the wrong type: ") + e.what());
  }
  const std::size_t cells = (m.core_x_m.size() - 1) * (m.core_y_m.size() - 1);
  if (m.block.size() != m.elements.size() || m.on_sphere.size() != m.elements.size() || m.core_x_m.size() < 2 ||
      m.core_y_m.size() < 2 || m.top_element.size() != cells || m.top_z_m.size() != cells)
    fail("the per-element or per-cell arrays do not match the elements and the core's grid");
  for (auto e : m.top_element)
    if (e >= m.elements.size()) fail("a top element is beyond the elements");
  return m;
}

}  // namespace roadvib::mesh
