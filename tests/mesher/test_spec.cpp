// Bad input: a refined region or requested point outside the hemisphere, layer depths not
// increasing, sizes <= 0, a road longer than the model -> InputError naming the item; the TOML reader
// names file and line of an unknown key; mesh_ground exits non-zero and writes nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "roadvib/common/error.hpp"
#include "roadvib/mesh/ground_mesh.hpp"
#include "roadvib/mesh/mesh_io.hpp"

using namespace roadvib;
using namespace roadvib::mesh;
namespace fs = std::filesystem;

namespace {
GroundMeshSpec small() {
  GroundMeshSpec s;
  s.radius_m = 8;
  s.road_length_m = 6;
  s.receiver_max_distance_m = 6;
  return s;
}
/// The item named by the InputError that resolved(s) throws ("" if none).
std::string rejected_item(const GroundMeshSpec& s) {
  try {
    resolved(s);
  } catch (const InputError& e) {
    return e.item();
  }
  return "";
}
fs::path temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("roadvib_test_mesher_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
}  // namespace

TEST(MesherSpec, DefaultsAreValid) {
  const GroundMeshSpec s = resolved(GroundMeshSpec{});
  EXPECT_EQ(s.points.size(), 26u);  // load + d0m..d24m
  EXPECT_EQ(s.points[1].name, "d0m");
  EXPECT_EQ(s.points.back().name, "d24m");
  EXPECT_DOUBLE_EQ(s.points[1].position_m[2], 0.85);   // on the road top
  EXPECT_DOUBLE_EQ(s.points[3].position_m[2], 0.0);    // d2m on the soil
  EXPECT_EQ(s.refined_regions.size(), 2u);
  EXPECT_EQ(rejected_item(small()), "");
}

TEST(MesherSpec, BadInputsNameTheItem) {
  auto s = small();
  s.receiver_max_distance_m = 8;  // d8m outside the interior (R - shell = 7.2 m)
  EXPECT_EQ(rejected_item(s), "mesh.points[9] 'd8m'");

  s = small();
  s.points.push_back({"deep", {0, 0, -7.5}});
  EXPECT_EQ(rejected_item(s), "mesh.points[8] 'deep'");

  s = small();
  s.points.push_back({"in_road", {0, 0, 0.3}});
  EXPECT_EQ(rejected_item(s), "mesh.points[8] 'in_road'");

  s = small();
  s.refined_regions.push_back({"far", {-1, -1, -1}, {1, 7.5, 0}, 0.3});
  EXPECT_EQ(rejected_item(s), "mesh.refined[2] 'far'");

  s = small();
  s.layer_depths_m = {2.0, 1.5};
  s.soil_layer_names = {"a", "b", "c"};
  EXPECT_EQ(rejected_item(s), "mesh.layer_depths_m[1]");

  s = small();
  s.interior_size_m = 0;
  EXPECT_EQ(rejected_item(s), "mesh.interior_size_m");
  s = small();
  s.refined_size_m = -0.3;
  EXPECT_EQ(rejected_item(s), "mesh.refined_size_m");
  s = small();
  s.road_size_m = 0;
  EXPECT_EQ(rejected_item(s), "mesh.road_size_m");
  s = small();
  s.shell_thickness_m = 0;
  EXPECT_EQ(rejected_item(s), "mesh.shell_thickness_m");
  s = small();
  s.road_layer_thickness_m = {0.15, 0.0, 0.4};
  EXPECT_EQ(rejected_item(s), "mesh.road_layer_thickness_m[1]");

  s = small();
  s.road_length_m = 14.0;  // corners at 7.2 m > 7.2 m interior radius
  EXPECT_EQ(rejected_item(s), "mesh.road_length_m");

  // build_ground_mesh rejects before meshing.
  s = small();
  s.grading = 0;
  EXPECT_THROW(build_ground_mesh(s), InputError);
}

TEST(MesherSpec, TomlSectionIsRead) {
  const fs::path d = temp_dir("toml");
  const fs::path f = d / "case.toml";
  std::ofstream(f) << "[mesh]\nradius_m = 12\nlayer_depths_m = [1.0, 3]\n"
                      "order = 2\nroad = false\n[[mesh.points]]\nname = \"p\"\nposition_m = [1.0, -2.0, 0.0]\n"
                      "[[mesh.refined]]\nname = \"box\"\nmin_m = [0, 0, -1]\nmax_m = [1, 1, 0]\nsize_m = 0.4\n";
  const GroundMeshSpec s = read_mesh_spec(f);
  EXPECT_DOUBLE_EQ(s.radius_m, 12.0);
  EXPECT_EQ(s.layer_depths_m, (std::vector<double>{1.0, 3.0}));
  EXPECT_EQ(s.order, 2);
  EXPECT_FALSE(s.road);
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_EQ(s.points[0].name, "p");
  EXPECT_DOUBLE_EQ(s.points[0].position_m[1], -2.0);
  ASSERT_EQ(s.refined_regions.size(), 1u);
  EXPECT_DOUBLE_EQ(s.refined_regions[0].size_m, 0.4);
  fs::remove_all(d);
}

TEST(MesherSpec, TomlErrorsNameFileAndLine) {
  const fs::path d = temp_dir("tomlbad");
  const fs::path f = d / "case.toml";
  std::ofstream(f) << "[mesh]\nradius_m = 12\nradius = 3\n";
  try {
    read_mesh_spec(f);
    ADD_FAILURE() << "unknown key accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.item(), "mesh.radius");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.file(), f.string());
  }
  std::ofstream(f) << "[mesh]\nradius_m = \"big\"\n";
  try {
    read_mesh_spec(f);
    ADD_FAILURE() << "string accepted as radius";
  } catch (const InputError& e) {
    EXPECT_EQ(e.item(), "mesh.radius_m");
    EXPECT_EQ(e.line(), 2);
  }
  fs::remove_all(d);
}

#ifdef MESH_GROUND_EXE
TEST(MesherSpec, ExecutableFailsCleanlyOnBadInput) {
  const fs::path d = temp_dir("exe");
  const fs::path out = d / "out";
  const fs::path f = d / "case.toml";
  std::ofstream(f) << "[mesh]\nradius_m = 8\nlayer_depths_m = [2.0, 1.5]\n";
  const std::string cmd = std::string(MESH_GROUND_EXE) + " --quiet --out " + out.string() + " --case " + f.string() +
                          " 2> " + (d / "err.txt").string();
  const int rc = std::system(cmd.c_str());
  EXPECT_NE(rc, 0);
  EXPECT_FALSE(fs::exists(out));
  std::ifstream e(d / "err.txt");
  const std::string msg((std::istreambuf_iterator<char>(e)), std::istreambuf_iterator<char>());
  EXPECT_NE(msg.find("mesh.layer_depths_m[1]"), std::string::npos) << msg;
  fs::remove_all(d);
}
#endif

TEST(MesherSpec, DefaultCaseFileGivesTheDefaults) {
  // Every key of the [mesh] section at its documented default: the reader maps each to its field.
  GroundMeshSpec base;
  base.radius_m = 1;  // overwritten by the file
  base.road_width_m = 1;
  base.order = 2;
  const GroundMeshSpec s = read_mesh_spec(fs::path(ROADVIB_SOURCE_DIR) / "mesher/cases/paper_default.toml", base);
  const GroundMeshSpec d;
  EXPECT_EQ(s.radius_m, d.radius_m);
  EXPECT_EQ(s.layer_depths_m, d.layer_depths_m);
  EXPECT_EQ(s.soil_layer_names, d.soil_layer_names);
  EXPECT_EQ(s.interior_size_m, d.interior_size_m);
  EXPECT_EQ(s.grading, d.grading);
  EXPECT_EQ(s.refined_size_m, d.refined_size_m);
  EXPECT_EQ(s.refined_depth_m, d.refined_depth_m);
  EXPECT_EQ(s.shell_thickness_m, d.shell_thickness_m);
  EXPECT_EQ(s.facet_distance_m, d.facet_distance_m);
  EXPECT_EQ(s.cell_size_factor, d.cell_size_factor);
  EXPECT_EQ(s.facet_size_factor, d.facet_size_factor);
  EXPECT_EQ(s.order, d.order);
  EXPECT_EQ(s.road_width_m, d.road_width_m);
  EXPECT_EQ(s.road_axis_y_m, d.road_axis_y_m);
  EXPECT_EQ(s.road_length_m, d.road_length_m);
  EXPECT_EQ(s.road_layer_thickness_m, d.road_layer_thickness_m);
  EXPECT_EQ(s.road_size_m, d.road_size_m);
  EXPECT_EQ(s.receiver_max_distance_m, d.receiver_max_distance_m);
  EXPECT_EQ(s.seed, d.seed);
  EXPECT_EQ(s.parallel, d.parallel);
  EXPECT_EQ(s.perturb, d.perturb);
  EXPECT_EQ(s.optimise_time_limit_s, d.optimise_time_limit_s);
}
