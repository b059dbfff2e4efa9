// VTK XML UnstructuredGrid writer (VTK file-format document, "XML File Formats"): inline binary
// DataArrays, base64 of [UInt64 byte count][raw little-endian data].
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

#include "roadvib/mesh/element.hpp"
#include "roadvib/mesh/hex_hemisphere.hpp"
#include "roadvib/mesh/mesh_io.hpp"

namespace roadvib::mesh {

namespace {

std::string base64(const unsigned char* p, std::size_t n) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t b0 = p[i], b1 = i + 1 < n ? p[i + 1] : 0, b2 = i + 2 < n ? p[i + 2] : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += i + 1 < n ? t[(v >> 6) & 63] : '=';
    out += i + 2 < n ? t[v & 63] : '=';
  }
  return out;
}

template <class T>
void array(std::ofstream& f, const char* type, const char* name, int ncomp, const std::vector<T>& v) {
  f << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << ncomp
    << "\" format=\"binary\">\n";
  const std::uint64_t bytes = v.size() * sizeof(T);
  std::vector<unsigned char> buf(sizeof bytes + bytes);
  std::memcpy(buf.data(), &bytes, sizeof bytes);
  if (bytes) std::memcpy(buf.data() + sizeof bytes, v.data(), bytes);
  f << base64(buf.data(), buf.size()) << "\n        </DataArray>\n";
}

/// The grid's preamble, points and cells, up to the opening of its CellData (scalars `cell_scalars`).
void grid_head(std::ofstream& f, std::size_t n_points, const std::vector<double>& xyz, const std::vector<std::int64_t>& conn,
               const std::vector<std::int64_t>& offsets, const std::vector<std::uint8_t>& types, const char* cell_scalars) {
  f << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
    << "  <UnstructuredGrid>\n"
    << "    <Piece NumberOfPoints=\"" << n_points << "\" NumberOfCells=\"" << types.size() << "\">\n"
    << "      <Points>\n";
  array(f, "Float64", "coordinates_m", 3, xyz);
  f << "      </Points>\n      <Cells>\n";
  array(f, "Int64", "connectivity", 1, conn);
  array(f, "Int64", "offsets", 1, offsets);
  array(f, "UInt8", "types", 1, types);
  f << "      </Cells>\n      <CellData Scalars=\"" << cell_scalars << "\">\n";
}

}  // namespace

void write_vtu(const std::filesystem::path& path, const GroundMesh& m) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write " + path.string());
  std::vector<double> xyz;
  xyz.reserve(3 * m.nodes.size());
  for (const auto& p : m.nodes) xyz.insert(xyz.end(), p.begin(), p.end());
  std::vector<std::int64_t> conn, offsets;
  std::vector<std::uint8_t> types;
  std::vector<std::int32_t> region, part;
  std::vector<double> dihedral, jac;
  for (const auto* b : m.blocks()) {
    const int n = nodes_per_element(b->type);
    for (std::size_t e = 0; e < b->size(); ++e) {
      for (int i = 0; i < n; ++i) conn.push_back(static_cast<std::int64_t>(b->nodes(e)[i]));
      offsets.push_back(static_cast<std::int64_t>(conn.size()));
      types.push_back(static_cast<std::uint8_t>(vtk_cell_type(b->type)));
      region.push_back(b->region[e]);
      part.push_back(static_cast<std::int32_t>(b->part[e]));
      dihedral.push_back(element_min_dihedral_deg(m, *b, e));
      jac.push_back(element_jacobian_ratio(m, *b, e));
    }
  }
  std::vector<std::int32_t> requested(m.nodes.size(), 0), tied(m.nodes.size(), 0);
  for (const auto& [name, ids] : m.node_sets)
    for (auto i : ids) requested[i] = 1;
  for (const auto& t : m.ties) tied[t.node] = 1;
  std::vector<std::int32_t> vtk_type(types.begin(), types.end());

  grid_head(f, m.nodes.size(), xyz, conn, offsets, types, "region_id");
  array(f, "Int32", "vtk_cell_type", 1, vtk_type);
  array(f, "Int32", "region_id", 1, region);
  array(f, "Int32", "part_id", 1, part);
  array(f, "Float64", "min_dihedral_deg", 1, dihedral);
  array(f, "Float64", "jacobian_ratio", 1, jac);
  f << "      </CellData>\n      <PointData>\n";
  array(f, "Int32", "requested_point", 1, requested);
  array(f, "Int32", "tied", 1, tied);
  f << "      </PointData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  if (!f) throw std::runtime_error("error writing " + path.string());
}

void write_hex_vtu(const std::filesystem::path& path, const HexHemisphere& m) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write " + path.string());
  std::vector<double> xyz;
  xyz.reserve(3 * m.nodes.size());
  for (const auto& p : m.nodes) xyz.insert(xyz.end(), p.begin(), p.end());
  // VTK_TRIQUADRATIC_HEXAHEDRON order: corners, the 12 mid-edges (bottom, top, vertical), the face centres
  // (x-, x+, y-, y+, z-, z+), the centre; as lexicographic indices i + 3 j + 9 k of Hex27.
  static constexpr int vtk[27] = {0, 2, 8, 6, 18, 20, 26, 24, 1, 5, 7, 3, 19, 23, 25, 21, 9, 11, 17, 15, 12, 14, 10, 16, 4, 22, 13};
  std::vector<std::int64_t> conn, offsets;
  std::vector<std::uint8_t> types(m.elements.size(), 29);
  std::vector<std::int32_t> block(m.block.begin(), m.block.end()), sphere(m.on_sphere.begin(), m.on_sphere.end());
  for (const auto& h : m.elements) {
    for (int i : vtk) conn.push_back(static_cast<std::int64_t>(h[std::size_t(i)]));
    offsets.push_back(static_cast<std::int64_t>(conn.size()));
  }
  grid_head(f, m.nodes.size(), xyz, conn, offsets, types, "block");
  array(f, "Int32", "block", 1, block);
  array(f, "Int32", "on_sphere", 1, sphere);
  f << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  if (!f) throw std::runtime_error("error writing " + path.string());
}

}  // namespace roadvib::mesh
