// VTK XML UnstructuredGrid (.vtu) and Collection (.pvd) writers ("VTK File Formats", Kitware: XML
// formats, UnstructuredGrid and PVD). Inline binary arrays follow vtkXMLWriter: base64 (RFC 4648 §4)
// of one stream [header_type=UInt64 byte count][data], byte order as declared in the VTKFile element.
#include "roadvib/common/vtk_series.hpp"

#include <bit>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "roadvib/common/error.hpp"

namespace roadvib::vtk {

namespace {

const char* byte_order() { return std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian"; }

// RFC 4648 §4 base64 with '=' padding.
std::string base64(const unsigned char* p, std::size_t n) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t v = (std::uint32_t{p[i]} << 16) | (i + 1 < n ? std::uint32_t{p[i + 1]} << 8 : 0u) |
                            (i + 2 < n ? std::uint32_t{p[i + 2]} : 0u);
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += i + 1 < n ? t[(v >> 6) & 63] : '=';
    out += i + 2 < n ? t[v & 63] : '=';
  }
  return out;
}

// Names go into XML attributes unescaped: allow only [A-Za-z0-9_.+/-] (file names and SI names).
void check_name(const std::string& s, const std::string& item) {
  if (s.empty()) throw InputError(item, "empty name");
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' || c == '+' || c == '/'))
      throw InputError(item, "'" + s + "' has character '" + std::string(1, c) +
                                 "' (allowed: letters, digits, _ . + - /)");
}

void check_finite(std::span<const double> v, const std::string& item) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) throw InputError(item, "non-finite value at index " + std::to_string(i));
}

// One <DataArray>. ASCII uses std::to_chars (shortest text that parses back to the same value).
template <class T>
void write_array(std::ofstream& f, const char* type, const std::string& name, int ncomp, std::span<const T> v,
                 Encoding enc) {
  f << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << ncomp
    << "\" format=\"" << (enc == Encoding::ascii ? "ascii" : "binary") << "\">\n";
  if (enc == Encoding::ascii) {
    const std::size_t per_line = ncomp == 3 ? 3 : 6;
    std::string text;
    char buf[64];
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto r = std::to_chars(buf, buf + sizeof buf, v[i]);
      text.append(i % per_line == 0 ? "          " : " ").append(buf, r.ptr);
      if (i % per_line == per_line - 1 || i + 1 == v.size()) text += '\n';
    }
    f << text;
  } else {
    const std::uint64_t bytes = v.size() * sizeof(T);
    std::vector<unsigned char> raw(sizeof bytes + bytes);
    std::memcpy(raw.data(), &bytes, sizeof bytes);
    if (bytes) std::memcpy(raw.data() + sizeof bytes, v.data(), bytes);
    f << "          " << base64(raw.data(), raw.size()) << "\n";
  }
  f << "        </DataArray>\n";
}

void check_arrays(const char* tag, std::span<const DataArray> arrays, std::size_t n) {
  for (const auto& a : arrays) {
    check_name(a.name, std::string(tag) + " name");
    if (a.components != 1 && a.components != 3)
      throw InputError(a.name, "has " + std::to_string(a.components) + " components (1 or 3 expected)");
    if (a.values.size() != n * static_cast<std::size_t>(a.components))
      throw InputError(a.name, "has " + std::to_string(a.values.size()) + " values, expected " +
                                   std::to_string(n * static_cast<std::size_t>(a.components)));
    check_finite(a.values, a.name);
  }
}

void write_data(std::ofstream& f, const char* tag, std::span<const DataArray> arrays, Encoding enc) {
  f << "      <" << tag << ">\n";
  for (const auto& a : arrays) write_array<double>(f, "Float64", a.name, a.components, a.values, enc);
  f << "      </" << tag << ">\n";
}

}  // namespace

int node_count(CellType t) {
  switch (t) {
    case CellType::triangle: return 3;
    case CellType::quad: return 4;
    case CellType::tetra: return 4;
    case CellType::hexahedron: return 8;
    case CellType::wedge: return 6;
    case CellType::quadratic_triangle: return 6;
    case CellType::quadratic_quad: return 8;
    case CellType::quadratic_tetra: return 10;
    case CellType::quadratic_hexahedron: return 20;
    case CellType::quadratic_wedge: return 15;
  }
  throw InputError("vtk cell type", std::to_string(static_cast<int>(t)) + " is not supported");
}

void Cells::add(CellType t, std::span<const std::size_t> nodes) {
  const int n = node_count(t);
  if (nodes.size() != static_cast<std::size_t>(n))
    throw InputError("vtk cell", "cell " + std::to_string(types.size()) + " of VTK type " +
                                     std::to_string(static_cast<int>(t)) + " has " + std::to_string(nodes.size()) +
                                     " nodes, expected " + std::to_string(n));
  types.push_back(t);
  connectivity.insert(connectivity.end(), nodes.begin(), nodes.end());
}

void write_vtu(const std::filesystem::path& path, std::span<const std::array<double, 3>> points_m,
               const Cells& cells, std::span<const DataArray> point_data, std::span<const DataArray> cell_data,
               Encoding encoding) {
  std::vector<double> xyz;
  xyz.reserve(3 * points_m.size());
  for (const auto& p : points_m) xyz.insert(xyz.end(), p.begin(), p.end());
  check_finite(xyz, "vtk points_m");
  std::vector<std::int64_t> conn, offsets;
  std::vector<std::uint8_t> types;
  conn.reserve(cells.connectivity.size());
  for (std::size_t c = 0, k = 0; c < cells.size(); ++c) {
    const std::size_t n = static_cast<std::size_t>(node_count(cells.types[c]));
    if (k + n > cells.connectivity.size())
      throw InputError("vtk cell", "connectivity ends inside cell " + std::to_string(c));
    for (std::size_t i = 0; i < n; ++i, ++k) {
      if (cells.connectivity[k] >= points_m.size())
        throw InputError("vtk cell", "cell " + std::to_string(c) + " uses node " +
                                         std::to_string(cells.connectivity[k]) + " of " +
                                         std::to_string(points_m.size()));
      conn.push_back(static_cast<std::int64_t>(cells.connectivity[k]));
    }
    offsets.push_back(static_cast<std::int64_t>(k));
    types.push_back(static_cast<std::uint8_t>(cells.types[c]));
  }
  if (conn.size() != cells.connectivity.size())
    throw InputError("vtk cell", "connectivity has " + std::to_string(cells.connectivity.size() - conn.size()) +
                                     " node ids after the last cell");
  check_arrays("PointData", point_data, points_m.size());
  check_arrays("CellData", cell_data, cells.size());

  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write " + path.string());
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"" << byte_order()
    << "\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << points_m.size()
    << "\" NumberOfCells=\"" << cells.size() << "\">\n";
  write_data(f, "PointData", point_data, encoding);
  write_data(f, "CellData", cell_data, encoding);
  f << "      <Points>\n";
  write_array<double>(f, "Float64", "coordinates_m", 3, xyz, encoding);
  f << "      </Points>\n      <Cells>\n";
  write_array<std::int64_t>(f, "Int64", "connectivity", 1, conn, encoding);
  write_array<std::int64_t>(f, "Int64", "offsets", 1, offsets, encoding);
  write_array<std::uint8_t>(f, "UInt8", "types", 1, types, encoding);
  f << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  f.close();
  if (!f) throw std::runtime_error("error writing " + path.string());
}

void write_pvtu(const std::filesystem::path& path, std::span<const DataArray> point_data,
                std::span<const DataArray> cell_data, std::span<const std::string> pieces) {
  if (pieces.empty()) throw InputError("pvtu pieces", "a parallel grid needs at least one piece");
  for (const auto& piece : pieces) {
    check_name(piece, "pvtu piece");
    if (piece.front() == '/') throw InputError("pvtu piece", "'" + piece + "' must be relative to the .pvtu");
  }
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write " + path.string());
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"" << byte_order()
    << "\" header_type=\"UInt64\">\n  <PUnstructuredGrid GhostLevel=\"0\">\n";
  auto arrays = [&](const char* tag, std::span<const DataArray> data) {
    f << "    <" << tag << ">\n";
    for (const auto& a : data) {
      check_name(a.name, std::string(tag) + " name");
      if (a.components != 1 && a.components != 3)
        throw InputError(std::string(tag) + " " + a.name, "components must be 1 or 3");
      f << "      <PDataArray type=\"Float64\" Name=\"" << a.name << "\" NumberOfComponents=\"" << a.components << "\"/>\n";
    }
    f << "    </" << tag << ">\n";
  };
  arrays("PPointData", point_data);
  arrays("PCellData", cell_data);
  f << "    <PPoints>\n      <PDataArray type=\"Float64\" Name=\"coordinates_m\" NumberOfComponents=\"3\"/>\n    </PPoints>\n";
  for (const auto& piece : pieces) f << "    <Piece Source=\"" << piece << "\"/>\n";
  f << "  </PUnstructuredGrid>\n</VTKFile>\n";
  f.close();
  if (!f) throw std::runtime_error("error writing " + path.string());
}

void PvdSeries::add(double time_s, std::string relative_file) {
  if (!std::isfinite(time_s) || (!entries_.empty() && time_s <= entries_.back().first))
    throw InputError("pvd time_s", "snapshot time " + std::to_string(time_s) +
                                       " s is not finite or not after the previous one");
  check_name(relative_file, "pvd file");
  if (relative_file.front() == '/')
    throw InputError("pvd file", "'" + relative_file + "' must be relative to the .pvd");
  entries_.emplace_back(time_s, std::move(relative_file));
}

void PvdSeries::write(const std::filesystem::path& path) const {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write " + path.string());
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"" << byte_order()
    << "\">\n  <Collection>\n";
  char buf[64];
  for (const auto& [t, file] : entries_) {
    const auto r = std::to_chars(buf, buf + sizeof buf, t);
    f << "    <DataSet timestep=\"" << std::string_view(buf, static_cast<std::size_t>(r.ptr - buf))
      << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
  }
  f << "  </Collection>\n</VTKFile>\n";
  f.close();
  if (!f) throw std::runtime_error("error writing " + path.string());
}

}  // namespace roadvib::vtk
