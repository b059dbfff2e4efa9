// The files read by VTK itself (python3 with VTK, found at configure time; skipped where there is
// none): counts, cell types and values as written, and VTK's own cell sizes (vtkCellSizeFilter) equal
// to the closed-form area/volume of every supported cell type, which checks node counts and orders.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../support/files.hpp"
#include "grids.hpp"

namespace fs = std::filesystem;
using namespace roadvib;

namespace {

const std::string kPython = ROADVIB_VTK_PYTHON;

fs::path scratch(const std::string& name) {
  fs::path p = fs::path(ROADVIB_BINARY_DIR) / "test_scratch" / "common_vtk" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// Runs read_with_vtk.py on `file`; returns its lines as key -> the numbers after it.
std::map<std::string, std::vector<double>> read_with_vtk(const fs::path& file) {
  const fs::path txt = file.string() + ".txt";
  const std::string cmd = kPython + " " + ROADVIB_SOURCE_DIR + "/tests/common_vtk/read_with_vtk.py " +
                          file.string() + " > " + txt.string() + " 2> " + txt.string() + ".err";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << test::slurp(txt.string() + ".err");
  std::map<std::string, std::vector<double>> out;
  std::istringstream in(test::slurp(txt));
  std::string line, key;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    ls >> key;
    for (double v; ls >> v;) out[key].push_back(v);
  }
  return out;
}

void expect_written(const test::Grid& g, vtk::Encoding enc, const std::string& name) {
  const fs::path file = scratch(name) / "grid.vtu";
  vtk::write_vtu(file, g.points_m, g.cells, g.point_data, g.cell_data, enc);
  auto r = read_with_vtk(file);
  EXPECT_EQ(r["points"], std::vector<double>{static_cast<double>(g.points_m.size())});
  EXPECT_EQ(r["cells"], std::vector<double>{static_cast<double>(g.cells.size())});
  std::vector<double> types, xyz;
  for (auto t : g.cells.types) types.push_back(static_cast<double>(t));
  for (const auto& p : g.points_m) xyz.insert(xyz.end(), p.begin(), p.end());
  EXPECT_EQ(r["types"], types);
  xyz.insert(xyz.begin(), 3.0);  // the component count printed first
  EXPECT_EQ(r["coordinates_m"], xyz);
  for (const auto& [prefix, arrays] : {std::pair{"point_", &g.point_data}, std::pair{"cell_", &g.cell_data}})
    for (const auto& a : *arrays) {
      auto want = a.values;
      want.insert(want.begin(), a.components);
      EXPECT_EQ(r[prefix + a.name], want) << a.name;  // both encodings are exact
    }
  const auto& area = r["size_Area"];
  const auto& volume = r["size_Volume"];
  ASSERT_EQ(area.size(), g.cells.size() + 1);
  ASSERT_EQ(volume.size(), g.cells.size() + 1);
  for (std::size_t c = 0; c < g.cells.size(); ++c) {
    const bool is_2d = g.cells.types[c] == vtk::CellType::triangle || g.cells.types[c] == vtk::CellType::quad ||
                       g.cells.types[c] == vtk::CellType::quadratic_triangle ||
                       g.cells.types[c] == vtk::CellType::quadratic_quad;
    const double got = is_2d ? area[c + 1] : volume[c + 1];
    EXPECT_NEAR(got, g.measure[c], 1e-12 * g.measure[c]) << "cell " << c << " VTK type " << int(g.cells.types[c]);
  }
}

}  // namespace

TEST(VtkReader, AsciiTwoHexes) {
  if (kPython.empty()) GTEST_SKIP() << "no python3 with VTK found at configure time";
  expect_written(test::two_hexes(), vtk::Encoding::ascii, "vtk_ascii");
}

TEST(VtkReader, Base64TwoHexes) {
  if (kPython.empty()) GTEST_SKIP() << "no python3 with VTK found at configure time";
  expect_written(test::two_hexes(), vtk::Encoding::base64, "vtk_base64");
}

TEST(VtkReader, EverySupportedCellTypeHasItsExactSize) {
  if (kPython.empty()) GTEST_SKIP() << "no python3 with VTK found at configure time";
  expect_written(test::one_of_each_type(), vtk::Encoding::base64, "vtk_types");
}

TEST(VtkReader, PvdCollection) {
  if (kPython.empty()) GTEST_SKIP() << "no python3 with VTK found at configure time";
  const fs::path dir = scratch("vtk_pvd");
  fs::create_directories(dir / "snapshots");
  const auto g = test::two_hexes();
  vtk::PvdSeries s;
  for (int k = 0; k < 3; ++k) {
    const std::string name = "snapshots/s_" + std::to_string(k) + ".vtu";
    vtk::write_vtu(dir / name, g.points_m, g.cells, g.point_data);
    s.add(0.5e-3 * k, name);
  }
  s.write(dir / "series.pvd");
  auto r = read_with_vtk(dir / "series.pvd");
  EXPECT_EQ(r["timesteps"], std::vector<double>{3});
  EXPECT_EQ(r["timestep_s"], (std::vector<double>{0.0, 12, 0.5e-3, 12, 1e-3, 12}));  // time, points per entry
}

TEST(VtkReader, PvtuOfTwoPiecesIsOneGrid) {
  if (kPython.empty()) GTEST_SKIP() << "no python3 with VTK found at configure time";
  const fs::path dir = scratch("vtk_pvtu");
  auto g = test::two_hexes();
  const std::vector<std::string> pieces{"g_p0.vtu", "g_p1.vtu"};
  vtk::write_vtu(dir / pieces[0], g.points_m, g.cells, g.point_data, g.cell_data);
  for (auto& p : g.points_m) p[0] += 10;  // the second piece beside the first
  vtk::write_vtu(dir / pieces[1], g.points_m, g.cells, g.point_data, g.cell_data);
  vtk::write_pvtu(dir / "g.pvtu", g.point_data, g.cell_data, pieces);
  auto r = read_with_vtk(dir / "g.pvtu");
  EXPECT_EQ(r["points"], std::vector<double>{2.0 * double(g.points_m.size())});
  EXPECT_EQ(r["cells"], std::vector<double>{2.0 * double(g.cells.size())});
  for (const auto& a : g.point_data) EXPECT_EQ(r["point_" + a.name].size(), 2 * a.values.size() + 1) << a.name;
}
