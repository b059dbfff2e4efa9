// mesh_ground --elements hexahedral and ground_response --mesh DIR on the truck's contact forces: the outputs of
// the box's run (receivers.csv's layout, run.json with the route), the road's local time stepping against the
// same run without it (the peak velocities within 1 %), and bad input (no mesh, a mesh of other layers or
// without the case's road, the Green's-function route) refused naming --mesh with no output folder left.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

#include "../support/files.hpp"
#include "roadvib/common/csv.hpp"

namespace fs = std::filesystem;

namespace {

int run(const std::string& cmd, std::string& output) { return roadvib::test::run_capture(cmd, output); }

fs::path temp(const std::string& name) { return fs::temp_directory_path() / (name + "_" + std::to_string(::getpid())); }

fs::path forces_file() {
  static const fs::path dir = [] {
    const fs::path d = temp("roadvib_hexcli_vehicle");
    fs::remove_all(d);
    std::string out;
    EXPECT_EQ(run(std::string(TRUCK_EXE) + " --out " + d.string(), out), 0) << out;
    return d;
  }();
  return dir / "contact_forces.csv";
}

/// A small hexahedral hemisphere (R = 24 m, 6 m elements, the validation case's layers and a 24 m road).
fs::path mesh_dir(const std::string& extra = "", const std::string& name = "roadvib_hexcli_mesh") {
  const fs::path d = temp(name);
  fs::remove_all(d);
  std::string out;
  EXPECT_EQ(run(std::string(MESH_GROUND_EXE) + " --elements hexahedral --hex-size-m 6 --hex-radius-m 24 --road-length-m 24 " +
                    extra + " --out " + d.string(),
                out),
            0)
      << out;
  return d;
}

const std::string kQuick = " --fmax-hz 8 --order 3 --receivers-m 0,8 --duration-s 0.6 ";

double peak(const roadvib::Table& t, const std::string& column) {
  for (std::size_t q = 0; q < t.columns.size(); ++q)
    if (t.columns[q] == column) {
      double m = 0;
      for (double v : t.data[q]) m = std::max(m, std::abs(v));
      return m;
    }
  ADD_FAILURE() << "no column " << column;
  return 0;
}

}  // namespace

TEST(HemisphereRouteCli, RunWritesTheBoxOutputsAndSubstepsTheRoad) {
  const fs::path mesh = mesh_dir();
  EXPECT_TRUE(fs::exists(mesh / "hex_mesh.json"));
  EXPECT_TRUE(fs::exists(mesh / "hex_mesh.vtu"));
  const fs::path out = temp("roadvib_hexcli_run"), plain = temp("roadvib_hexcli_plain");
  fs::remove_all(out), fs::remove_all(plain);
  std::string output;
  const std::string base = std::string(GROUND_RESPONSE_EXE) + kQuick + " --forces " + forces_file().string() + " --mesh " + mesh.string();
  ASSERT_EQ(run(base + " --out " + out.string(), output), 0) << output;
  EXPECT_NE(output.find("GLL intervals per shear wavelength"), std::string::npos) << output;
  std::ifstream csv(out / "receivers.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t_s,d0m_ux_m,d0m_uy_m,d0m_uz_m,d0m_vx_m_s", 0), 0u) << header;
  for (const char* f : {"resolution.txt", "case.toml", "run.json"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto j = nlohmann::json::parse(std::ifstream(out / "run.json"));
  EXPECT_EQ(j.at("route"), "hemisphere");
  EXPECT_GT(j.at("road_substeps").get<int>(), 1);
  // The same run with every element at the road's step.
  ASSERT_EQ(run(base + " --local-time-stepping=false --out " + plain.string(), output), 0) << output;
  const auto a = roadvib::read_csv(out / "receivers.csv"), b = roadvib::read_csv(plain / "receivers.csv");
  for (const char* c : {"d0m_vz_m_s", "d8m_vz_m_s", "d8m_vy_m_s"}) {
    const double pa = peak(a, c), pb = peak(b, c);
    std::printf("%s: PPV %.4g mm/s with the road's substeps, %.4g mm/s without (%+.2f %%)\n", c, 1e3 * pa, 1e3 * pb,
                100 * (pa / pb - 1));
    EXPECT_GT(pb, 0);
    EXPECT_NEAR(pa / pb, 1, 0.01) << c;
  }
  fs::remove_all(out), fs::remove_all(plain), fs::remove_all(mesh);
}

TEST(HemisphereRouteCli, BadMeshIsRefusedNamingTheOption) {
  const fs::path mesh = mesh_dir("", "roadvib_hexcli_bad_mesh");
  const fs::path no_road = mesh_dir("--no-road", "roadvib_hexcli_noroad");
  const fs::path tets = temp("roadvib_hexcli_empty");
  fs::create_directories(tets);
  const fs::path out = temp("roadvib_hexcli_bad_out");
  fs::remove_all(out);
  const std::string base = std::string(GROUND_RESPONSE_EXE) + kQuick + " --forces " + forces_file().string();
  const std::pair<std::string, std::string> cases[] = {
      {" --mesh " + tets.string(), "hex_mesh.json"},
      {" --mesh " + mesh.string() + " --method green", "--mesh"},
      {" --mesh " + no_road.string(), "has no road"},
      {" --mesh " + mesh.string() + " --soil '2,130,260,1800,0.06;2.5,180,360,1850,0.06;inf,250,500,1900,0.04'", "soil interface"},
  };
  for (const auto& [args, words] : cases) {
    std::string output;
    EXPECT_NE(run(base + args + " --out " + out.string(), output), 0) << args;
    EXPECT_NE(output.find("--mesh"), std::string::npos) << args << ": " << output;
    EXPECT_NE(output.find(words), std::string::npos) << args << ": " << output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  fs::remove_all(mesh), fs::remove_all(no_road), fs::remove_all(tets);
}
