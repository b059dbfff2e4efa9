// The `lamb` executable: bad input (a non-positive layer thickness, speeds giving a Poisson ratio outside
// [0, 0.5), a receiver outside the model, an explicit step above the stable limit, a bad order or mesh, a
// misspelt case-file key) exits non-zero naming the item and leaves no output directory; small valid runs on
// the spectral-element box (with snapshots) and on the hemisphere write receivers.csv with its
// header (t_s, then NAME_ux_m ... NAME_az_m_s2), the resolved case and the closed-form check.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/files.hpp"

namespace fs = std::filesystem;

namespace {

int run(const std::string& args, const fs::path& out, std::string& output) {
  return roadvib::test::run_capture(std::string(LAMB_EXE) + " " + args + " --out " + out.string(), output);
}

const char* kHeader =
    "t_s,r2m_ux_m,r2m_uy_m,r2m_uz_m,r2m_vx_m_s,r2m_vy_m_s,r2m_vz_m_s,r2m_ax_m_s2,r2m_ay_m_s2,r2m_az_m_s2,r3m_ux_m";

/// A run's output: the resolution check (`resolution_words`), the closed-form check of r3m, receivers.csv's
/// header and lamb_error.csv.
void expect_run_outputs(const std::string& output, const fs::path& out, const char* resolution_words) {
  EXPECT_NE(output.find(resolution_words), std::string::npos) << output;
  EXPECT_NE(output.find("r3m: window"), std::string::npos) << output;
  std::ifstream csv(out / "receivers.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind(kHeader, 0), 0u) << header;
  EXPECT_TRUE(fs::exists(out / "lamb_error.csv"));
}

}  // namespace

TEST(LambCli, BadInputNamesTheItemAndWritesNothing) {
  const fs::path out = fs::temp_directory_path() / "roadvib_lamb_cli_bad";
  fs::remove_all(out);
  const fs::path toml = fs::temp_directory_path() / "roadvib_lamb_cli_bad.toml";
  {
    std::ofstream f(toml);
    f << "ricker_f0_hz = 20.0\nreceviers_m = \"2,3\"\n";
  }
  const std::pair<std::string, std::string> cases[] = {
      {"--layers '0,150,300,1900;inf,150,300,1900'", "--layers layer 1"},
      {"--layers '2,150,300,1900;inf,150,200,1900'", "--layers layer 2"},
      {"--cs-m-s 150 --cp-m-s 150", "--cs-m-s"},
      {"--extent-m 30 --receivers-m 4,50", "--receivers-m"},
      {"--receivers-m 4,50 --mesh hemisphere", "--receivers-m"},
      {"--receivers-m 2 --extent-m 6 --dt-s 0.01", "--dt-s"},
      {"--order 9", "--order"},
      {"--mesh hemisphere --order 3", "--order"},
      {"--mesh cube", "--mesh"},
      {"--mesh hemisphere --elements prisms", "--elements"},
      {"--mesh hemisphere --elements hexahedral --receivers-m 4 --radius-m 20 --core-m 12", "--core-m"},
      {"--mesh hemisphere --elements hexahedral --receivers-m 4,50 --radius-m 30", "--receivers-m"},
      {"--beta-s 0.001,0.002", "--beta-s"},
      {"--case " + toml.string(), "receviers_m"},
  };
  for (const auto& [args, item] : cases) {
    std::string output;
    EXPECT_NE(run(args, out, output), 0) << args;
    EXPECT_NE(output.find(item), std::string::npos) << args << ": " << output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  // The case-file error names the file and the line.
  std::string output;
  run("--case " + toml.string(), out, output);
  EXPECT_NE(output.find(toml.string() + ":2"), std::string::npos) << output;
}

TEST(LambCli, SmallBoxRunWritesReceiversCaseAndSnapshots) {
  const fs::path out = fs::temp_directory_path() / "roadvib_lamb_cli_box";
  fs::remove_all(out);
  std::string output;
  ASSERT_EQ(run("--ricker-f0-hz 30 --receivers-m 2,3 --extent-m 6 --duration-s 0.08 --snapshot-every 25", out, output), 0)
      << output;
  EXPECT_NE(output.find("Courant"), std::string::npos) << output;
  expect_run_outputs(output, out, "resolution check at f_max");
  EXPECT_TRUE(fs::exists(out / "case.toml"));
  EXPECT_TRUE(fs::exists(out / "surface.pvd"));
  EXPECT_TRUE(fs::exists(out / "snapshots" / "surface_00000.vtu"));
  // The resolved case runs again to the same receivers (the case file round-trips).
  const fs::path again = fs::temp_directory_path() / "roadvib_lamb_cli_box2";
  fs::remove_all(again);
  ASSERT_EQ(run("--case " + (out / "case.toml").string(), again, output), 0) << output;
  std::ifstream a(out / "receivers.csv"), b(again / "receivers.csv");
  const std::string sa(std::istreambuf_iterator<char>(a), {}), sb(std::istreambuf_iterator<char>(b), {});
  EXPECT_EQ(sa, sb);
  fs::remove_all(out);
  fs::remove_all(again);
}

TEST(LambCli, SmallHemisphereRunWritesReceivers) {
  const fs::path out = fs::temp_directory_path() / "roadvib_lamb_cli_ok";
  fs::remove_all(out);
  std::string output;
  ASSERT_EQ(run("--mesh hemisphere --radius-m 6 --size-m 1.5 --order 1 --ricker-f0-hz 20 --receivers-m 2,3 --duration-s 0.05",
                out, output),
            0)
      << output;
  expect_run_outputs(output, out, "resolution at f_max");
  fs::remove_all(out);
}

TEST(LambCli, SmallHexahedralHemisphereRunWritesReceivers) {
  const fs::path out = fs::temp_directory_path() / "roadvib_lamb_cli_hex";
  fs::remove_all(out);
  std::string output;
  ASSERT_EQ(run("--mesh hemisphere --elements hexahedral --ricker-f0-hz 30 --receivers-m 2,3 --duration-s 0.06", out, output), 0)
      << output;
  expect_run_outputs(output, out, "GLL intervals per shear wavelength");
  fs::remove_all(out);
}
