// VTK XML UnstructuredGrid snapshots (.vtu) and their time-series collection (.pvd) for ParaView.
// Format: VTK User's Guide / "VTK File Formats" (kitware.github.io/vtk-examples/site/VTKFileFormats),
// sections "Unstructured Grid", "Parallel File Formats" (.pvtu) and "Parallel/Collection (.pvd)". Write through roadvib::OutputDir:
//   PvdSeries s;  write_vtu(dir.file("snapshots/surface_0001.vtu"), ...);  s.add(t_s, "snapshots/surface_0001.vtu");
//   s.write(dir.file("surface.pvd"));  dir.commit();
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace roadvib::vtk {

/// VTK cell type ids (vtkCellType.h) with their node counts; node order is VTK's.
enum class CellType : std::uint8_t {
  triangle = 5,            ///< 3 nodes
  quad = 9,                ///< 4 nodes
  tetra = 10,              ///< 4 nodes
  hexahedron = 12,         ///< 8 nodes
  wedge = 13,              ///< 6 nodes
  quadratic_triangle = 22, ///< 6 nodes
  quadratic_quad = 23,     ///< 8 nodes
  quadratic_tetra = 24,    ///< 10 nodes
  quadratic_hexahedron = 25, ///< 20 nodes
  quadratic_wedge = 26,    ///< 15 nodes
};

/// Node count of a cell type; throws InputError("vtk cell type", ...) for an unsupported id.
int node_count(CellType t);

/// Cells of a grid: one type per cell and all node lists concatenated.
struct Cells {
  std::vector<CellType> types;
  std::vector<std::size_t> connectivity;
  /// Appends one cell; throws InputError("vtk cell", ...) if nodes.size() != node_count(t).
  void add(CellType t, std::span<const std::size_t> nodes);
  void add(CellType t, std::initializer_list<std::size_t> nodes) { add(t, std::span(nodes.begin(), nodes.size())); }
  std::size_t size() const { return types.size(); }
};

/// A data array on points or cells: name with its SI unit ("displacement_m", "velocity_m_per_s"),
/// 1 (scalar) or 3 (vector) components, values interleaved (x0 y0 z0 x1 ...).
struct DataArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

/// ascii: decimal text, shortest form that reads back to the same double (std::to_chars).
/// base64: inline binary, base64 of [UInt64 byte count][native-endian data] (exact, ~4x smaller).
enum class Encoding { ascii, base64 };

/// Writes a .vtu file. points_m: node coordinates [m]. Throws InputError naming the item for a
/// node index out of range, an array of the wrong length or component count, a bad name or a
/// non-finite value; std::runtime_error if the file cannot be written.
void write_vtu(const std::filesystem::path& path, std::span<const std::array<double, 3>> points_m,
               const Cells& cells, std::span<const DataArray> point_data,
               std::span<const DataArray> cell_data = {}, Encoding encoding = Encoding::base64);

/// Writes a .pvtu file (VTK's "Parallel" unstructured grid): one grid split into pieces, each a .vtu written
/// by write_vtu, named relative to the .pvtu's folder; the arrays' names and components (their values are
/// not read) as every piece has them. ParaView shows the pieces as one grid.
void write_pvtu(const std::filesystem::path& path, std::span<const DataArray> point_data,
                std::span<const DataArray> cell_data, std::span<const std::string> pieces);

/// A .pvd collection: one (time, file) entry per snapshot, file names relative to the .pvd.
class PvdSeries {
 public:
  /// Throws InputError("pvd time_s", ...) unless time_s is finite and not below the last one.
  void add(double time_s, std::string relative_file);
  /// Writes the collection (times printed so that they read back exactly).
  void write(const std::filesystem::path& path) const;
  std::size_t size() const { return entries_.size(); }
  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }

 private:
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace roadvib::vtk
