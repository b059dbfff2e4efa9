// Layer option text: soil, road and speed lists parse into layers with their region names and the
// half-space's infinite thickness; every error names the option as passed and the layer; rows format back
// to text that parses to the same numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "roadvib/common/error.hpp"
#include "roadvib/ground/layer_text.hpp"

using namespace roadvib;
using namespace roadvib::ground;

namespace {

/// The item of the InputError that parsing `f` throws ("" when it throws none).
template <class F>
std::string error_item(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.item();
  }
  return "";
}

}  // namespace

TEST(LayerText, SoilLayersGetNamesDampingAndTheHalfSpace) {
  const auto soil = parse_soil_layers("1.5,130,260,1800,0.06;inf,250,500,1900,0.04", 15, "--soil");
  ASSERT_EQ(soil.size(), 2u);
  EXPECT_EQ(soil[0].thickness_m, 1.5);
  EXPECT_TRUE(std::isinf(soil[1].thickness_m));
  EXPECT_EQ(soil[0].material.name, "soil_layer_1");
  EXPECT_EQ(soil[1].material.name, "soil_halfspace");
  EXPECT_NEAR(soil[0].material.cs_m_s(), 130, 1e-9);
  EXPECT_NEAR(soil[1].material.cp_m_s(), 500, 1e-9);
  EXPECT_DOUBLE_EQ(soil[0].material.beta_s, fem::Material::beta_from_loss_factor(0.06, 15));
}

TEST(LayerText, RoadLayersAreUndampedAndNamedTopDown) {
  const auto road =
      parse_road_layers("0.15,5e9,0.35,2300;0.30,3e8,0.35,2100;0.40,1.5e8,0.35,2000;0.5,1e8,0.3,1900", "--road");
  ASSERT_EQ(road.size(), 4u);
  EXPECT_EQ(road[0].material.name, "road_asphalt");
  EXPECT_EQ(road[2].material.name, "road_subbase");
  EXPECT_EQ(road[3].material.name, "road_layer_4");
  EXPECT_EQ(road[1].material.E_Pa, 3e8);
  EXPECT_EQ(road[1].material.beta_s, 0);
  EXPECT_TRUE(parse_road_layers("", "--road").empty());
}

TEST(LayerText, SpeedLayersTakeOneDampingCoefficientEach) {
  const auto l = parse_speed_layers("2,150,300,1900;inf,200,400,2000", "0.001,0.002", "--layers", "--beta-s");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].material.name, "layer_1");
  EXPECT_EQ(l[1].material.name, "layer_2");
  EXPECT_EQ(l[1].material.beta_s, 0.002);
  EXPECT_EQ(parse_speed_layers("inf,150,300,1900", "", "--layers", "--beta-s")[0].material.beta_s, 0);
}

TEST(LayerText, ErrorsNameTheOptionAndTheLayer) {
  const std::string ok = "inf,250,500,1900,0.04";
  EXPECT_EQ(error_item([&] { parse_soil_layers("", 15, "--soil"); }), "--soil");
  EXPECT_EQ(error_item([&] { parse_soil_layers("1,130,260,1800;" + ok, 15, "--soil"); }), "--soil layer 1");
  EXPECT_EQ(error_item([&] { parse_soil_layers("0,130,260,1800,0.06;" + ok, 15, "--soil"); }), "--soil layer 1");
  EXPECT_EQ(error_item([&] { parse_soil_layers("1,130,100,1800,0.06;" + ok, 15, "--soil"); }), "--soil layer 1");
  EXPECT_EQ(error_item([&] { parse_soil_layers("1,130,260,1800,-1;" + ok, 15, "--soil"); }), "--soil layer 1");
  EXPECT_EQ(error_item([&] { parse_soil_layers("1,130,260,1800,x;" + ok, 15, "soil"); }), "soil layer 1 loss factor");
  EXPECT_EQ(error_item([&] { parse_soil_layers(ok + ";" + ok, 15, "--soil"); }), "--soil layer 1");  // only the last is inf
  EXPECT_EQ(error_item([&] { parse_soil_layers("h,130,260,1800,0.06;" + ok, 15, "--soil"); }), "--soil layer 1 thickness");
  EXPECT_EQ(error_item([&] { parse_soil_layers("1,130,260,1800,0.06", 15, "--soil"); }), "--soil layer 1");
  EXPECT_EQ(error_item([&] { parse_road_layers("0.15,5e9,0.35,2300;0.3,3e8,0.6,2100", "--road"); }), "--road layer 2");
  EXPECT_EQ(error_item([&] { parse_road_layers("0.15,5e9x,0.35,2300", "--road"); }), "--road layer 1 E");
  EXPECT_EQ(error_item([&] { parse_speed_layers("2,150,,1900;inf,150,300,1900", "", "--layers", "--beta-s"); }),
            "--layers layer 1 cp");
  EXPECT_EQ(error_item([&] { parse_speed_layers("2,150,300,1900;inf,150,300,1900", "0.1", "--layers", "--beta-s"); }),
            "--beta-s");
  EXPECT_EQ(error_item([&] { parse_speed_layers("inf,150,300,1900", "-0.1", "--layers", "--beta-s"); }), "--beta-s");
  try {
    parse_speed_layers("2,150,300,1900;2,150,300,1900", "", "--layers", "--beta-s");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.item(), "--layers layer 2");
    EXPECT_NE(std::string(e.what()).find("its thickness must read 'inf'"), std::string::npos) << e.what();
  }
}

TEST(LayerText, NumbersAndPieces) {
  EXPECT_EQ(number("2.5 ", "x"), 2.5);
  EXPECT_EQ(error_item([] { number("2.5m", "--receivers-m"); }), "--receivers-m");
  EXPECT_EQ(split("a,,b,", ','), (std::vector<std::string>{"a", "", "b"}));
  EXPECT_EQ(split("a,,b,", ',', true), (std::vector<std::string>{"a", "b"}));
}

TEST(LayerText, RowsFormatBackToTheSameNumbers) {
  const LayerColumns cols{
      {"thickness_m", "cs_m_s", "cp_m_s", "rho_kg_m3", "loss_factor"}, {"thickness", "cs", "cp", "rho", "eta"}, true};
  const std::string text = "1.5,130,260,1800,0.06;2.25,180.5,360,1850,0.1;inf,250,500,1900,0.04";
  const auto rows = parse_layer_rows(text, "--soil", cols);
  EXPECT_EQ(format_layer_rows(rows), text);
  const auto again = parse_layer_rows(format_layer_rows(rows), "--soil", cols);
  ASSERT_EQ(again.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(again[i].thickness_m, rows[i].thickness_m);
    EXPECT_EQ(again[i].fields, rows[i].fields);
  }
}
