// The `ground_response` executable: bad input (a force file that does not cover the run, a force file with a
// missing column, a contact patch larger than the road, a missing force file, an unknown load part, a track
// width with a per-wheel file, a wheel off the road strip) exits
// non-zero naming the item and leaves no output directory; a short run on the truck's forces writes
// receivers.csv (t_s, then NAME_ux_m ... NAME_az_m_s2; names d0m, d8m), the resolution report, snapshots
// and run.json.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "../support/files.hpp"

namespace fs = std::filesystem;

namespace {

int run(const std::string& cmd, std::string& output) { return roadvib::test::run_capture(cmd, output); }

// The truck's contact forces, made once per test process by the truck_over_bump of this build.
fs::path forces_file() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("roadvib_grcli_vehicle_" + std::to_string(::getpid()));
    fs::remove_all(d);
    std::string out;
    EXPECT_EQ(run(std::string(TRUCK_EXE) + " --out " + d.string(), out), 0) << out;
    return d;
  }();
  return dir / "contact_forces.csv";
}

const std::string kQuick = " --fmax-hz 8 --depth-m 12 --receivers-m 0,8 --y-margin-m 4 --margin-m 4 --absorbing-layer-m none --order 4 ";

}  // namespace

TEST(GroundResponseCli, BadInputNamesTheItemAndWritesNothing) {
  const fs::path f = forces_file();
  const fs::path bad = fs::temp_directory_path() / ("roadvib_grcli_missing_" + std::to_string(::getpid()) + ".csv");
  {
    std::ifstream in(f);
    std::ofstream out(bad);
    std::string header, line;
    std::getline(in, header);
    out << "t_s,x_axle1_m,F_static_axle1_N,F_dynamic_axle1_N,F_axle1_N,x_axle2_m,F_static_axle2_N,F_axle2_N\n";
    out << "0,-15,1,0,1,-19,1,1\n0.1,-14,1,0,1,-18,1,1\n";
  }
  // Two wheels, the second 9 m to the left of the vehicle's centre line.
  const fs::path off_road = fs::temp_directory_path() / ("roadvib_grcli_off_road_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream o(off_road);
    o << "t_s,x_wheel1_m,y_wheel1_m,F_static_wheel1_N,F_dynamic_wheel1_N,F_wheel1_N,"
         "x_wheel2_m,y_wheel2_m,F_static_wheel2_N,F_dynamic_wheel2_N,F_wheel2_N\n";
    for (int i = 0; i <= 20; ++i)
      o << 0.05 * i << ',' << -3 + 0.4 * i << ",1,20000,0,20000," << -3 + 0.4 * i << ",9,20000,0,20000\n";
  }
  const fs::path out = fs::temp_directory_path() / ("roadvib_grcli_bad_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string exe = std::string(GROUND_RESPONSE_EXE) + kQuick + " --out " + out.string();
  const std::pair<std::string, std::string> cases[] = {
      {" --forces " + f.string() + " --duration-s 100", "--forces"},
      {" --forces " + bad.string(), "F_dynamic_axle2_N"},
      {" --forces " + f.string() + " --patch-width-m 1.9 --road-width-m 1.5 --road-axis-y-m 0", "contact patch"},
      {" --forces /nonexistent/contact_forces.csv", "contact_forces.csv"},
      {" --forces " + f.string() + " --load static", "--load"},
      {" --forces " + f.string() + " --soil '1,130,100,1800,0.06;inf,250,500,1900,0.04'", "--soil layer 1"},
      // The vehicle step's file gives each wheel's y: a track width is refused.
      {" --forces " + f.string() + " --track-width-m 2.0", "--track-width-m"},
      // A wheel off the road strip (y = -1.75 .. 5.25 m) is named.
      {" --forces " + off_road.string(), "y_wheel2_m"},
  };
  for (const auto& [args, item] : cases) {
    std::string output;
    EXPECT_NE(run(exe + args, output), 0) << args;
    EXPECT_NE(output.find(item), std::string::npos) << args << ": " << output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  fs::remove(bad), fs::remove(off_road);
}

TEST(GroundResponseCli, ShortRunWritesItsFiles) {
  const fs::path out = fs::temp_directory_path() / ("roadvib_grcli_ok_" + std::to_string(::getpid()));
  fs::remove_all(out);
  std::string output;
  ASSERT_EQ(run(std::string(GROUND_RESPONSE_EXE) + kQuick + " --forces " + forces_file().string() +
                    " --duration-s 0.05 --out " + out.string(),
                output),
            0)
      << output;
  EXPECT_NE(output.find("REPRESENTATIVE"), std::string::npos) << output;
  EXPECT_NE(output.find("resolution check"), std::string::npos) << output;
  std::ifstream csv(out / "receivers.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t_s,d0m_ux_m,d0m_uy_m,d0m_uz_m,d0m_vx_m_s,d0m_vy_m_s,d0m_vz_m_s,d0m_ax_m_s2,d0m_ay_m_s2,d0m_az_m_s2,d8m_ux_m", 0), 0u)
      << header;
  for (const char* name : {"resolution.txt", "case.toml", "run.json", "surface.pvd"}) EXPECT_TRUE(fs::exists(out / name)) << name;
  fs::remove_all(out);
}
