// write_vtu: the XML structure (parsed back by expat), exact round trip of the values in ASCII and in
// base64 inline binary (decoded by vtu_arrays.hpp's decoder, checked here on the RFC 4648 §10 test vectors).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "../support/files.hpp"
#include "grids.hpp"
#include "roadvib/common/output_dir.hpp"
#include "vtu_arrays.hpp"
#include "xml_tree.hpp"

namespace fs = std::filesystem;
using namespace roadvib;
using test::base64_decode;
using test::values;

namespace {

fs::path scratch(const std::string& name) {
  fs::path p = fs::path(ROADVIB_BINARY_DIR) / "test_scratch" / "common_vtk" / name;
  fs::remove_all(p);
  return p;
}

void expect_close(const std::vector<double>& got, const std::vector<double>& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_LE(std::abs(got[i] - want[i]), 1e-15 * std::abs(want[i])) << what << "[" << i << "]";
}

void check_two_hexes(vtk::Encoding enc) {
  const test::Grid g = test::two_hexes();
  const fs::path root = scratch(enc == vtk::Encoding::ascii ? "ascii" : "base64");
  {
    OutputDir out(root);
    const fs::path file = out.file("snapshots/surface_0001.vtu");
    ASSERT_TRUE(fs::is_directory(file.parent_path()));
    vtk::write_vtu(file, g.points_m, g.cells, g.point_data, g.cell_data, enc);
    out.commit();
  }
  const auto doc = test::parse_xml(test::slurp(root / "snapshots/surface_0001.vtu"));
  EXPECT_EQ(doc->name, "VTKFile");
  EXPECT_EQ(doc->attrs.at("type"), "UnstructuredGrid");
  EXPECT_EQ(doc->attrs.at("header_type"), "UInt64");
  const auto& piece = doc->only("Piece");
  EXPECT_EQ(piece.attrs.at("NumberOfPoints"), "12");
  EXPECT_EQ(piece.attrs.at("NumberOfCells"), "2");

  std::vector<double> xyz;
  for (const auto& p : g.points_m) xyz.insert(xyz.end(), p.begin(), p.end());
  const auto& pts = doc->only("Points").only("DataArray");
  EXPECT_EQ(pts.attrs.at("NumberOfComponents"), "3");
  expect_close(values<double>(pts), xyz, "points");

  const auto& cells = doc->only("Cells");
  const auto conn = values<std::int64_t>(cells.only("DataArray", "connectivity"));
  EXPECT_EQ(std::vector<std::size_t>(conn.begin(), conn.end()), g.cells.connectivity);
  EXPECT_EQ(values<std::int64_t>(cells.only("DataArray", "offsets")), (std::vector<std::int64_t>{8, 16}));
  EXPECT_EQ(values<std::uint8_t>(cells.only("DataArray", "types")), (std::vector<std::uint8_t>{12, 12}));

  for (const auto* group : {&g.point_data, &g.cell_data})
    for (const auto& a : *group) {
      const auto& node = doc->only(group == &g.point_data ? "PointData" : "CellData").only("DataArray", a.name);
      EXPECT_EQ(node.attrs.at("NumberOfComponents"), std::to_string(a.components));
      EXPECT_EQ(node.attrs.at("type"), "Float64");
      expect_close(values<double>(node), a.values, a.name);
    }
}

}  // namespace

TEST(VtuFormat, Base64DecoderPassesRfc4648Vectors) {
  const char* enc[] = {"", "Zg==", "Zm8=", "Zm9v", "Zm9vYg==", "Zm9vYmE=", "Zm9vYmFy"};
  const std::string plain = "foobar";
  for (std::size_t n = 0; n <= plain.size(); ++n) EXPECT_EQ(base64_decode(enc[n]), plain.substr(0, n));
}

TEST(VtuFormat, AsciiTwoHexesRoundTrip) { check_two_hexes(vtk::Encoding::ascii); }

TEST(VtuFormat, Base64TwoHexesRoundTrip) { check_two_hexes(vtk::Encoding::base64); }
