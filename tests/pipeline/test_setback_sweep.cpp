// setback_sweep on a very coarse ground: one vehicle at two speeds, each into its own folder, with its own
// Green's-function cache; the CSV headers, one setback row per vehicle, speed and building class, setbacks
// that grow (or stay) from the commercial to the sensitive class and match the PPV and guideline arrays of
// summary.json; the second run reuses the first run's Green's functions; bad --speeds-kmh and --vehicles
// values are refused with the option named and nothing written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_helpers.hpp"

using namespace roadvib_test;
using nlohmann::json;

namespace {

int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

// The tiny ground of the pipeline tests (run_helpers.hpp), on the command line; lead_m left to the program.
const std::string kTiny =
    " --vehicles truck_2d --speeds-kmh 20,40 --fmax-hz 6 --receivers-m 0,4,8 --set ground.ramp_s=0.1 "
    " --set ground.depth_m=10 --set ground.margin_m=3 --set ground.y_margin_m=3 --set ground.absorbing_layer_m=none"
    " --set ground.order=4";

const char* kClasses[] = {"commercial/industrial", "dwellings", "sensitive"};

std::vector<std::vector<std::string>> read_rows(const fs::path& p, std::string& header) {
  std::istringstream in(slurp(p));
  std::getline(in, header);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::istringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    rows.push_back(f);
  }
  return rows;
}

/// The scenario of a setback row of summary.json: "<vehicle>_<speed>kmh" (the test's speeds are whole numbers).
std::string scenario_name(const json& e) {
  return e["vehicle"].get<std::string>() + "_" + std::to_string(std::lround(e["speed_km_h"].get<double>())) + "kmh";
}

double setback_value(const std::string& s) { return s == "-" ? std::numeric_limits<double>::infinity() : std::stod(s); }

}  // namespace

TEST(SetbackSweep, TinySweepWritesTheSetbackTableAndReusesTheGreenFunctions) {
  const auto d = scratch();
  const auto out = d / "out";
  std::string output;
  ASSERT_EQ(run(std::string(SETBACK_SWEEP_EXE) + kTiny + " --green-cache " + (d / "green").string() + " --out " +
                    out.string(),
                output),
            0)
      << output;
  for (const char* f : {"ppv_vs_distance_speed.csv", "setback.csv", "setback.png", "summary.json", "pipeline.log",
                        "truck_2d_20kmh/vehicle/contact_forces.csv", "truck_2d_20kmh/ground/run.json",
                        "truck_2d_40kmh/post/ppv.csv", "truck_2d_40kmh/resolved_case.toml"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(output.find("Setback distance (m)"), std::string::npos) << output;

  std::string header;
  const auto ppv = read_rows(out / "ppv_vs_distance_speed.csv", header);
  EXPECT_EQ(header, "distance_m,truck_2d_20kmh_ppv_vector_mm_s,truck_2d_40kmh_ppv_vector_mm_s");
  ASSERT_EQ(ppv.size(), 3u);
  for (std::size_t r = 0; r < ppv.size(); ++r) {
    ASSERT_EQ(ppv[r].size(), 3u);
    EXPECT_DOUBLE_EQ(std::stod(ppv[r][0]), 4.0 * double(r));
    for (int c = 1; c < 3; ++c) EXPECT_TRUE(std::isfinite(std::stod(ppv[r][c])) && std::stod(ppv[r][c]) > 0);
  }

  const auto sb = read_rows(out / "setback.csv", header);
  EXPECT_EQ(header,
            "vehicle,speed_km_h,building_class,guideline_mm_s_at_setback,ppv_vector_mm_s_at_setback,"
            "dominant_frequency_hz_at_setback,setback_m");
  ASSERT_EQ(sb.size(), 1u * 2u * 3u);  // vehicles x speeds x building classes
  std::map<std::pair<std::string, std::string>, double> setback;  // (speed, class) -> m
  for (const auto& row : sb) {
    ASSERT_EQ(row.size(), 7u);
    EXPECT_EQ(row[0], "truck_2d");
    EXPECT_TRUE(row[1] == "20" || row[1] == "40") << row[1];
    EXPECT_TRUE(setback.emplace(std::pair(row[1], row[2]), setback_value(row[6])).second) << row[1] << " " << row[2];
    if (row[6] != "-") {
      EXPECT_LE(std::stod(row[4]), std::stod(row[3]));  // at or below the guideline at the setback
    }
  }
  for (const std::string v : {"20", "40"}) {
    for (const char* c : kClasses) ASSERT_TRUE(setback.count({v, c})) << v << " " << c;
    // A stricter guideline: as far or farther.
    const double commercial = setback[{v, kClasses[0]}], dwellings = setback[{v, kClasses[1]}],
                 sensitive = setback[{v, kClasses[2]}];
    EXPECT_LE(commercial, dwellings) << v;
    EXPECT_LE(dwellings, sensitive) << v;
  }

  const auto s = json::parse(slurp(out / "summary.json"));
  EXPECT_TRUE(s["representative_data"].get<bool>());
  const std::string note = s["setback_note"].get<std::string>();
  EXPECT_NE(note.find("FOUNDATIONS"), std::string::npos) << note;
  EXPECT_NE(note.find("FREE-FIELD"), std::string::npos) << note;
  ASSERT_EQ(s["setback"].size(), 6u);
  // Each setback follows from the scenario's PPV and guideline arrays: the nearest receiver from which on
  // every one is at or below.
  for (const auto& e : s["setback"]) {
    const std::string name = scenario_name(e);
    const auto& sc = s["scenarios"][name];
    const auto& p = sc["ppv_mm_s"]["vector"];
    const auto& g = sc["din4150_3_guideline_mm_s"][e["building_class"].get<std::string>()];
    std::size_t first = p.size();
    while (first > 0 && !g[first - 1].is_null() && p[first - 1].get<double>() <= g[first - 1].get<double>()) --first;
    if (first == p.size())
      EXPECT_TRUE(e["setback_m"].is_null()) << e.dump();
    else
      EXPECT_DOUBLE_EQ(e["setback_m"].get<double>(), s["receivers_m"][first].get<double>()) << e.dump();
    const std::string v = e["speed_km_h"].get<double>() == 20 ? "20" : "40";
    const double csv = setback[{v, e["building_class"].get<std::string>()}];
    EXPECT_EQ(e["setback_m"].is_null() ? std::numeric_limits<double>::infinity() : e["setback_m"].get<double>(), csv);
  }

  // The fastest speed runs first and computes the Green's functions of both wheel tracks; the other speed
  // reuses them (only a convolution).
  ASSERT_EQ(s["run_order"], json({"truck_2d_40kmh", "truck_2d_20kmh"}));
  const auto first_run = json::parse(slurp(out / "truck_2d_40kmh/ground/run.json"));
  const auto second_run = json::parse(slurp(out / "truck_2d_20kmh/ground/run.json"));
  ASSERT_EQ(second_run["method"], "green");
  ASSERT_FALSE(first_run["green"]["tracks"].empty());
  ASSERT_EQ(second_run["green"]["tracks"].size(), first_run["green"]["tracks"].size());
  for (const auto& t : first_run["green"]["tracks"]) EXPECT_TRUE(t["computed"].get<bool>()) << t.dump();
  for (const auto& t : second_run["green"]["tracks"]) EXPECT_FALSE(t["computed"].get<bool>()) << t.dump();
  // Both speeds share the longest lead (one set of Green's functions serves both).
  EXPECT_EQ(s["scenarios"]["truck_2d_20kmh"]["ground_lead_m"], s["scenarios"]["truck_2d_40kmh"]["ground_lead_m"]);
  fs::remove_all(d);
}

TEST(SetbackSweep, BadSpeedsAndVehiclesAreRefused) {
  const auto d = scratch();
  const auto out = d / "out";
  std::string output;
  for (const char* speeds : {"20,0", "20,abc", "30,30"}) {
    EXPECT_EQ(exit_code(run(std::string(SETBACK_SWEEP_EXE) + " --vehicles truck_2d --speeds-kmh " + speeds + " --out " +
                                out.string(),
                            output)),
              2)
        << output;
    EXPECT_NE(output.find("--speeds-kmh"), std::string::npos) << output;
  }
  EXPECT_EQ(exit_code(run(std::string(SETBACK_SWEEP_EXE) + " --vehicles truck_2d,no_such_truck --out " + out.string(),
                          output)),
            2)
      << output;
  EXPECT_NE(output.find("--vehicles"), std::string::npos) << output;
  EXPECT_NE(output.find("no_such_truck"), std::string::npos) << output;
  EXPECT_NE(output.find("truck_3axle_2d"), std::string::npos) << output;  // the available models are listed
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(d);
}

TEST(SetbackSweep, DryRunUsesTheGreenFunctionsUnlessDirect) {
  std::string output;
  ASSERT_EQ(run(std::string(SETBACK_SWEEP_EXE) + kTiny + " --dry-run", output), 0) << output;
  EXPECT_NE(output.find("--method=green"), std::string::npos) << output;
  EXPECT_NE(output.find("# truck_2d_40kmh"), std::string::npos) << output;
  ASSERT_EQ(run(std::string(SETBACK_SWEEP_EXE) + kTiny + " --dry-run --direct", output), 0) << output;
  EXPECT_NE(output.find("--method=direct"), std::string::npos) << output;
  EXPECT_EQ(output.find("--method=green"), std::string::npos) << output;
}
