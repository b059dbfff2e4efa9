// PvdSeries through an OutputDir: snapshots in a subfolder, nothing visible before commit(), a
// collection whose entries (parsed back by expat) point at the committed files with exact times.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "../support/files.hpp"
#include "grids.hpp"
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
