// PvdSeries through an OutputDir: snapshots in a subfolder, nothing visible before commit(), a
// collection whose entries (parsed back by expat) point at the committed files with exact times; a .pvtu that
// names its pieces and declares their arrays.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "../support/files.hpp"
#include "grids.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/output_dir.hpp"
#include "xml_tree.hpp"

namespace fs = std::filesystem;
using namespace roadvib;

TEST(PvdSeries, SnapshotsInASubfolderThroughOutputDir) {
  const fs::path root = fs::path(ROADVIB_BINARY_DIR) / "test_scratch" / "common_vtk" / "series";
  fs::remove_all(root);
  const std::vector<double> times_s{0.0, 1.0 / 3.0 * 1e-3, 2.5e-3};
  auto g = test::two_hexes();
  {
    OutputDir out(root);
    vtk::PvdSeries series;
    for (std::size_t k = 0; k < times_s.size(); ++k) {
      const std::string name = "snapshots/surface_000" + std::to_string(k + 1) + ".vtu";
      for (auto& v : g.point_data[0].values) v *= 2.0;
      vtk::write_vtu(out.file(name), g.points_m, g.cells, g.point_data);
      series.add(times_s[k], name);
    }
    series.write(out.file("surface.pvd"));
    EXPECT_FALSE(fs::exists(root / "surface.pvd"));
    EXPECT_FALSE(fs::exists(root / "snapshots"));
    out.commit();
  }
  const auto doc = test::parse_xml(test::slurp(root / "surface.pvd"));
  EXPECT_EQ(doc->attrs.at("type"), "Collection");
  std::vector<const test::XmlNode*> sets;
  doc->only("Collection").find_all("DataSet", sets);
  ASSERT_EQ(sets.size(), times_s.size());
  for (std::size_t k = 0; k < sets.size(); ++k) {
    EXPECT_EQ(std::strtod(sets[k]->attrs.at("timestep").c_str(), nullptr), times_s[k]);
    const fs::path vtu = root / sets[k]->attrs.at("file");
    ASSERT_TRUE(fs::is_regular_file(vtu)) << vtu;
    EXPECT_EQ(test::parse_xml(test::slurp(vtu))->only("Piece").attrs.at("NumberOfPoints"), "12");
  }
  // surface.pvd, snapshots/ and the manifest (OutputDir::kManifest): no staging left
  EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator{}), 3);
}

TEST(Pvtu, PiecesAndArraysOfTheParallelGrid) {
  const fs::path root = fs::path(ROADVIB_BINARY_DIR) / "test_scratch" / "common_vtk" / "pvtu";
  fs::remove_all(root);
  fs::create_directories(root);
  const auto g = test::two_hexes();
  const std::vector<std::string> pieces{"grid_p0.vtu", "grid_p1.vtu"};
  for (const auto& p : pieces) vtk::write_vtu(root / p, g.points_m, g.cells, g.point_data, g.cell_data);
  vtk::write_pvtu(root / "grid.pvtu", g.point_data, g.cell_data, pieces);
  const auto doc = test::parse_xml(test::slurp(root / "grid.pvtu"));
  EXPECT_EQ(doc->attrs.at("type"), "PUnstructuredGrid");
  EXPECT_EQ(doc->attrs.at("header_type"), "UInt64");  // as the pieces': ParaView reads them with the .pvtu's
  const auto& grid = doc->only("PUnstructuredGrid");
  std::vector<const test::XmlNode*> sources;
  grid.find_all("Piece", sources);
  ASSERT_EQ(sources.size(), pieces.size());
  for (std::size_t k = 0; k < pieces.size(); ++k) EXPECT_EQ(sources[k]->attrs.at("Source"), pieces[k]);
  // Every array of the pieces is declared with the pieces' name, type and components.
  for (const auto& [tag, arrays] : {std::pair{"PPointData", &g.point_data}, std::pair{"PCellData", &g.cell_data}}) {
    std::vector<const test::XmlNode*> declared;
    grid.only(tag).find_all("PDataArray", declared);
    ASSERT_EQ(declared.size(), arrays->size()) << tag;
    for (std::size_t k = 0; k < arrays->size(); ++k) {
      EXPECT_EQ(declared[k]->attrs.at("Name"), (*arrays)[k].name);
      EXPECT_EQ(declared[k]->attrs.at("NumberOfComponents"), std::to_string((*arrays)[k].components));
      EXPECT_EQ(declared[k]->attrs.at("type"), "Float64");
    }
  }
  const auto& points = grid.only("PPoints").only("PDataArray");
  EXPECT_EQ(points.attrs.at("NumberOfComponents"), "3");
  EXPECT_EQ(test::parse_xml(test::slurp(root / pieces[0]))->only("Points").only("DataArray").attrs.at("type"),
            points.attrs.at("type"));
  // No pieces, or a piece named by an absolute path, is refused before anything is written.
  EXPECT_THROW(vtk::write_pvtu(root / "none.pvtu", g.point_data, {}, {}), InputError);
  const std::vector<std::string> absolute{"/tmp/p0.vtu"};
  EXPECT_THROW(vtk::write_pvtu(root / "abs.pvtu", g.point_data, {}, absolute), InputError);
  EXPECT_FALSE(fs::exists(root / "none.pvtu") || fs::exists(root / "abs.pvtu"));
}
