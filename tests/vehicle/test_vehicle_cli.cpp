// truck_over_bump as a user runs it: the contact_forces.csv contract, --list-models (every model of the
// registry, one line each, from the models themselves), and bad input (unknown parameter or
// key, negative mass or stiffness, v <= 0, zero-length obstacle, profile with x not increasing; a track
// width for a 3D model, a road that differs between a planar model's wheels, a profile for a track that does
// not exist, a model without tyres): each an error naming the item, a non-zero exit, and no output directory
// left behind; implausible results (a wheel leaving the road, forces far beyond the static load) and runs beyond
// the tyre models' range (speed, obstacle height, a step under the point follower) warned.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

#include "registry.hpp"
#include "roadvib/common/csv.hpp"

namespace fs = std::filesystem;

namespace {

struct CliRun {
  int status;
  std::string output;
};

CliRun run(const std::string& args) {
  std::string cmd = std::string(TRUCK_OVER_BUMP) + " --no-progress " + args + " 2>&1";
  CliRun r{0, {}};
  FILE* p = popen(cmd.c_str(), "r");
  char buf[512];
  while (fgets(buf, sizeof buf, p)) r.output += buf;
  r.status = pclose(p);
  return r;
}

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("roadvib_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

void expect_rejected(const std::string& args, const std::string& item, const std::string& name) {
  fs::path out = scratch(name);
  CliRun r = run(args + " --out " + out.string());
  EXPECT_NE(r.status, 0) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(item), std::string::npos) << "the error must name '" << item << "':\n" << r.output;
  EXPECT_FALSE(fs::exists(out)) << "no output may be left behind for: " << args;
}

}  // namespace

TEST(TruckOverBumpCli, WritesTheContactForceContract) {
  fs::path out = scratch("ok");
  CliRun r = run("--tyre point --duration-s 0.5 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  auto t = roadvib::read_csv(out / "contact_forces.csv");
  const std::vector<std::string> head = {"t_s",       "x_axle1_m",         "F_static_axle1_N", "F_dynamic_axle1_N",
                                         "F_axle1_N", "x_axle2_m",         "F_static_axle2_N", "F_dynamic_axle2_N",
                                         "F_axle2_N"};
  ASSERT_GE(t.columns.size(), head.size());
  for (std::size_t i = 0; i < head.size(); ++i) EXPECT_EQ(t.columns[i], head[i]);
  for (const char* f : {"body_motion.csv", "parameters.csv", "modes.csv", "vehicle_summary.json", "resolved_case.toml"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(r.output.find("representative data"), std::string::npos) << r.output;
  // The resolved case reproduces the run.
  fs::path out2 = scratch("ok2");
  CliRun r2 = run("--case " + (out / "resolved_case.toml").string() + " --out " + out2.string());
  ASSERT_EQ(r2.status, 0) << r2.output;
  auto t2 = roadvib::read_csv(out2 / "contact_forces.csv");
  EXPECT_EQ(t2.data, t.data);
  fs::remove_all(out);
  fs::remove_all(out2);
}

TEST(TruckOverBumpCli, RejectsBadInput) {
  expect_rejected("--param k_foo_N_m=3", "k_foo_N_m", "unknown_param");
  expect_rejected("--param m_body_kg=-10", "m_body_kg", "negative_mass");
  expect_rejected("--param k_tyre1_N_m=-1", "k_tyre1_N_m", "negative_stiffness");
  expect_rejected("--speed-kmh 0", "--speed-kmh", "zero_speed");
  expect_rejected("--speed-kmh -30", "--speed-kmh", "negative_speed");
  expect_rejected("--obstacle half-sine --length-m 0", "--length-m", "zero_length");
  expect_rejected("--tyre banana", "--tyre", "bad_tyre");
  fs::path dir = scratch("files");
  fs::create_directories(dir);
  {
    std::ofstream p(dir / "profile.csv");
    p << "x_m,z_m\n0,0\n1,0.05\n0.5,0.02\n2,0\n";
    std::ofstream c(dir / "case.toml");
    c << "speed_kmh = 30.0\nspeed_kms = 2.0\n";
    std::ofstream c2(dir / "case2.toml");
    c2 << "speed_kmh = 30.0\n[parameters]\nm_body_kg = 1.0\nk_bogus_N_m = 2.0\n";
  }
  expect_rejected("--obstacle csv --profile-csv " + (dir / "profile.csv").string(), "profile.csv:4", "csv");
  expect_rejected("--case " + (dir / "case.toml").string(), "case.toml:2", "unknown_key");
  expect_rejected("--case " + (dir / "case2.toml").string(), "k_bogus_N_m", "unknown_param_toml");
  expect_rejected("--case " + (dir / "case2.toml").string(), "case2.toml:4", "unknown_param_toml_line");
  fs::remove_all(dir);
}

TEST(TruckOverBumpCli, RejectsBadWheelsAndRoads) {
  expect_rejected("--model truck_3d --track-width-m 2", "--track-width-m", "track_3d");
  expect_rejected("--model truck_2d --obstacle pothole --obstacle-y-from-m 0", "--obstacle-y-from-m", "planar_one_sided");
  expect_rejected("--model truck_2d --roughness-class B --roughness-tracks two", "--roughness-tracks", "planar_two_tracks");
  expect_rejected("--model truck_3d --roughness-class B --roughness-tracks three", "--roughness-tracks", "bad_tracks");
  expect_rejected("--model truck_3d --obstacle-y-from-m 1 --obstacle-y-to-m 0", "--obstacle-y-to-m", "empty_extent");
  expect_rejected("--model pendulum", "declares no tyre", "no_tyre");
  fs::path dir = scratch("track_files");
  fs::create_directories(dir);
  std::ofstream(dir / "middle.csv") << "x_m,z_middle_m\n0,0\n1,0.05\n2,0\n";
  std::ofstream(dir / "two.csv") << "x_m,z_left_m,z_right_m\n0,0,0\n1,0.05,0\n2,0,0\n";
  // A profile for a track that does not exist; a two-track profile under a planar model's folded wheels.
  expect_rejected("--model truck_3d --obstacle csv --profile-csv " + (dir / "middle.csv").string(), "z_middle_m",
                  "csv_middle");
  expect_rejected("--model truck_2d --obstacle csv --profile-csv " + (dir / "two.csv").string(), "--profile-csv",
                  "csv_two_planar");
  // ... which a 3D model takes: its left wheels see the bump, its right wheels a flat road.
  fs::path out = scratch("csv_two_3d");
  CliRun r = run("--model car_3d --obstacle csv --profile-csv " + (dir / "two.csv").string() + " --x0-m -5 --out " +
                 out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  auto t = roadvib::read_csv(out / "contact_forces.csv");
  double left = 0, right = 0;
  for (double f : t.data[t.column("F_dynamic_wheel1_N")]) left = std::max(left, std::abs(f));
  for (double f : t.data[t.column("F_dynamic_wheel2_N")]) right = std::max(right, std::abs(f));
  EXPECT_GT(left, 2 * right) << r.output;
  fs::remove_all(dir);
  fs::remove_all(out);
}

TEST(TruckOverBumpCli, ListModelsDescribesEveryModelOfTheRegistry) {
  CliRun r = run("--list-models");
  ASSERT_EQ(r.status, 0) << r.output;
  std::vector<std::string> lines;
  for (std::size_t a = 0, b; a < r.output.size(); a = b + 1) {
    b = r.output.find('\n', a);
    if (b == std::string::npos) b = r.output.size();
    if (b > a) lines.push_back(r.output.substr(a, b - a));
  }
  const auto names = roadvib::models::model_names();
  ASSERT_EQ(lines.size(), names.size()) << r.output;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& line = lines[i];
    SCOPED_TRACE(line);
    const auto m = roadvib::models::make_model(names[i]);
    EXPECT_EQ(line.rfind(names[i] + " ", 0), 0u);
    // The description on one line: the first words of the model's own, cut with "..." if long.
    const std::string desc(m->description());
    EXPECT_NE(line.find(desc.substr(0, std::min<std::size_t>(desc.size(), 30))), std::string::npos);
    EXPECT_EQ(desc.size() > 80, line.find("... | free: ") != std::string::npos);
    std::string free, imposed;
    for (const auto& c : m->coordinates()) {
      std::string& list = c.imposed ? imposed : free;
      list += (list.empty() ? "" : ", ") + std::string(c.name);
    }
    EXPECT_NE(line.find("| free: " + free + " | imposed: " + (imposed.empty() ? "none" : imposed) + " |"), std::string::npos);
    std::string centres;
    int tyres = 0;
    for (const auto& fe : m->force_elements())
      if (fe.type == "tyre") {
        ++tyres;
        centres += (centres.empty() ? "" : ", ") + std::string(m->points()[fe.point_a].name);
      }
    EXPECT_NE(line.find("| tyres: " + std::to_string(tyres) + (tyres ? " at " + centres : std::string(" ("))), std::string::npos);
  }
  // The shipped planar models: every tyre a whole axle; the pendulum has no wheel at all.
  EXPECT_NE(r.output.find("truck_2d"), std::string::npos);
  for (const auto& line : lines) {
    if (line.rfind("truck_2d ", 0) == 0 || line.rfind("truck_3axle_2d ", 0) == 0) {
      EXPECT_NE(line.find("(planar: each tyre stands for two wheels)"), std::string::npos) << line;
    } else if (line.rfind("pendulum ", 0) == 0) {
      EXPECT_NE(line.find("tyres: 0 (no wheel"), std::string::npos) << line;
    }
  }
}

TEST(TruckOverBumpCli, ImplausibleResultsAreWarnedOnScreenAndInTheSummary) {
  // A 0.2 m plateau at 60 km/h: the axles leave the road and land with several times their static load.
  fs::path out = scratch("implausible");
  CliRun r = run("--height-m 0.2 --speed-kmh 60 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: axle 1 (wheels 1, 2) leaves the road"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("times its static load"), std::string::npos) << r.output;
  std::ifstream in(out / "vehicle_summary.json");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("leaves the road"), std::string::npos);
  EXPECT_NE(json.find("times its static load"), std::string::npos);
  // The paper's case (54 mm at 30 km/h) stays within 1.5 times the static load at every wheel.
  fs::path base = scratch("plausible");
  CliRun b = run("--out " + base.string());
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_EQ(b.output.find("times its static load"), std::string::npos) << b.output;
  fs::remove_all(out), fs::remove_all(base);
}

TEST(TruckOverBumpCli, TyreModelRangeIsWarnedOnScreenAndInTheSummary) {
  // 1000 km/h (beyond the quasi-static tyre models), a 2 m plateau (four times the tyre radius), a step under
  // the point follower: each warned on screen and in vehicle_summary.json, beside the estimate made before.
  const std::pair<std::string, std::string> cases[] = {
      {"--speed-kmh 1000", "1000 km/h is beyond the tyre models' range"},
      {"--height-m 2", "times the tyre's unloaded radius"},
      {"--tyre point --obstacle step", "the point follower has no enveloping"}};
  for (const auto& [args, words] : cases) {
    fs::path out = scratch("range");
    CliRun r = run(args + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << args << "\n" << r.output;
    const auto at = r.output.find(words);
    ASSERT_NE(at, std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(r.output.rfind("\nwarning: ", at) + 1, r.output.rfind('\n', at) + 1) << "on a warning line: " << args;
    EXPECT_NE(r.output.find("estimate: "), std::string::npos) << r.output;
    std::ifstream in(out / "vehicle_summary.json");
    const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(json.find(words), std::string::npos) << args << "\n" << json;
    EXPECT_NE(json.find("\"estimate\""), std::string::npos);
    fs::remove_all(out);
  }
  // The validation case: no range warning.
  fs::path base = scratch("range_base");
  CliRun b = run("--out " + base.string());
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_EQ(b.output.find("beyond the tyre models"), std::string::npos) << b.output;
  EXPECT_EQ(b.output.find("unloaded radius"), std::string::npos) << b.output;
  fs::remove_all(base);
}
