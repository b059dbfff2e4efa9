// The Green's functions' cache and the route's bad input: a second run reuses the cached tracks (same
// receivers.csv, nothing computed); a per-axle file's two tracks share one paired impulse run, and tracks
// stored one by one (from a per-wheel file) serve it instead, with the same receivers to float rounding; a file of another soil under the entry's name is refused by its hash
// and recomputed, not used; green_compute = never names the missing track and the tracks that are there; a
// wheel off every stored track names the wheel and the tracks; an unknown method is refused.
#include "green_cases.hpp"

#include <nlohmann/json.hpp>

#include "../support/input_errors.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/green/convolution.hpp"
#include "roadvib/green/green_cache.hpp"
#include "roadvib/green/green_store.hpp"

using namespace roadvib;
using namespace roadvib::test;

namespace {

nlohmann::json run_json(const stages::GroundCase& c, const std::string& method) {
  std::ifstream in(fs::path(c.out + "_" + method) / "run.json");
  return nlohmann::json::parse(in);
}

/// A quick case: one axle pair only, no road, a short window.
stages::GroundCase quick_case(const std::string& out, const std::string& cache) {
  auto c = small_green_case(write_two_axle_forces("cache_" + out + ".csv", 30 / 3.6, 3.0), out, false);
  c.receivers = "4,10";
  c.load = "dynamic";
  c.green_cache = (green_work_dir() / cache).string();
  return c;
}

}  // namespace

TEST(GreenCache, SecondRunReusesTheTracksAndGivesTheSameReceivers) {
  auto c = quick_case("reuse1", "cache_reuse");
  const Table first = run_stage(c, "green");
  const auto j1 = run_json(c, "green");
  ASSERT_EQ(j1["green"]["tracks"].size(), 1u) << "the per-axle file's two tracks: one paired entry";
  EXPECT_EQ(j1["green"]["tracks"][0]["y_m"].get<double>(), -1.0);
  EXPECT_EQ(j1["green"]["tracks"][0]["twin_y_m"].get<double>(), 1.0);
  for (const auto& t : j1["green"]["tracks"]) EXPECT_TRUE(t["computed"].get<bool>());
  c.out = (green_work_dir() / "reuse2").string();
  const Table second = run_stage(c, "green");
  const auto j2 = run_json(c, "green");
  for (const auto& t : j2["green"]["tracks"]) EXPECT_FALSE(t["computed"].get<bool>()) << t.dump();
  ASSERT_EQ(first.data.size(), second.data.size());
  for (std::size_t q = 0; q < first.data.size(); ++q) EXPECT_EQ(first.data[q], second.data[q]) << first.columns[q];
}

TEST(GreenCache, AFileOfAnotherSoilUnderTheEntrysNameIsRefusedNotUsed) {
  // Fill a cache with a softer soil's functions, then put them under the names of this soil's entries.
  auto soft = quick_case("soft", "cache_foreign");
  // Another soil on the same mesh: a denser top layer at the same wave speeds.
  soft.soil = stages::parse_soil_layers("1.5,130,260,1700,0.06;2.5,180,360,1850,0.06;inf,250,500,1900,0.04", "soil");
  (void)run_stage(soft, "green");
  auto c = quick_case("foreign", "cache_foreign");
  auto fresh = quick_case("fresh", "cache_fresh");
  const Table reference = run_stage(fresh, "green");
  const auto jf = run_json(fresh, "green");
  const auto js = run_json(soft, "green");
  ASSERT_EQ(js["green"]["tracks"].size(), jf["green"]["tracks"].size());
  for (std::size_t k = 0; k < jf["green"]["tracks"].size(); ++k) {
    const auto theirs = fs::path(js["green"]["tracks"][k]["file"].get<std::string>());
    const auto ours = fs::path(c.green_cache) / fs::path(jf["green"]["tracks"][k]["file"].get<std::string>()).filename();
    fs::copy_file(theirs, ours, fs::copy_options::overwrite_existing);
  }
  const Table got = run_stage(c, "green");
  const auto jc = run_json(c, "green");
  for (const auto& t : jc["green"]["tracks"]) EXPECT_TRUE(t["computed"].get<bool>()) << "refused, so recomputed";
  ASSERT_EQ(got.data.size(), reference.data.size());
  for (std::size_t q = 0; q < got.data.size(); ++q) EXPECT_EQ(got.data[q], reference.data[q]) << got.columns[q];
  const auto look = green::look_up(fs::path(soft.green_cache), "another key", 0, 0);
  EXPECT_EQ(look.state, green::CacheLookup::State::missing);
}

TEST(GreenCache, NeverComputeNamesTheMissingTrackAndTheTracksThere) {
  auto c = quick_case("never", "cache_never");
  c.green_compute = "never";
  c.method = "green";
  c.out += "_green";
  const auto e = input_error([&] { stages::run_ground_stage(c); });
  EXPECT_EQ(e.item(), "--green-compute");
  EXPECT_NE(std::string(e.what()).find("tracks y = -1 and 1 m (loaded together)"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("tracks of this ground there: none"), std::string::npos) << e.what();
  EXPECT_FALSE(fs::exists(c.out)) << "nothing written";
}

TEST(GreenCache, TracksStoredOneByOneServeAPerAxleFileAsThePairedEntryDoes) {
  // A per-wheel file of a vehicle with unequal wheels fills a cache with the two tracks one by one; the
  // planar vehicle's per-axle file then uses them (nothing computed) and gives what the paired entry of a
  // fresh cache gives. The two differ by the float rounding of the stored series only: G(a) + G(b) stored
  // once or twice.
  auto wheels = quick_case("singles", "cache_singles");
  wheels.forces = write_two_axle_wheel_forces("cache_singles_wheels.csv", 30 / 3.6, 3.0, 1.1).string();
  (void)run_stage(wheels, "green");
  const auto jw = run_json(wheels, "green");
  ASSERT_EQ(jw["green"]["tracks"].size(), 2u);
  for (const auto& t : jw["green"]["tracks"]) EXPECT_FALSE(t.contains("twin_y_m")) << t.dump();
  auto axles = quick_case("singles_axles", "cache_singles");
  const Table from_singles = run_stage(axles, "green");
  const auto ja = run_json(axles, "green");
  ASSERT_EQ(ja["green"]["tracks"].size(), 2u);
  for (const auto& t : ja["green"]["tracks"]) EXPECT_FALSE(t["computed"].get<bool>()) << t.dump();
  auto paired = quick_case("paired", "cache_paired");
  const Table from_pair = run_stage(paired, "green");
  const auto jp = run_json(paired, "green");
  ASSERT_EQ(jp["green"]["tracks"].size(), 1u);
  EXPECT_TRUE(jp["green"]["tracks"][0]["computed"].get<bool>());
  ASSERT_EQ(from_pair.columns, from_singles.columns);
  double worst = 0;
  for (std::size_t q = 1; q < from_pair.data.size(); ++q) {
    double peak = 0, diff = 0;
    for (std::size_t i = 0; i < from_pair.data[q].size(); ++i)
      peak = std::max(peak, std::abs(from_pair.data[q][i])),
      diff = std::max(diff, std::abs(from_pair.data[q][i] - from_singles.data[q][i]));
    ASSERT_GT(peak, 0) << from_pair.columns[q];
    worst = std::max(worst, diff / peak);
  }
  std::printf("paired entry against the two tracks stored one by one: worst difference %.3g of a column's peak\n", worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(GreenCache, APerWheelFileOfEqualWheelsUsesOnePairedEntry) {
  // The vehicle step writes a planar vehicle per wheel, each axle's two wheels with the same force: one
  // paired impulse run, as for the per-axle file.
  auto c = quick_case("wheels_paired", "cache_wheels_paired");
  c.forces = write_two_axle_wheel_forces("wheels_paired.csv", 30 / 3.6, 3.0, 1.0).string();
  (void)run_stage(c, "green");
  const auto j = run_json(c, "green");
  ASSERT_EQ(j["green"]["tracks"].size(), 1u);
  EXPECT_EQ(j["green"]["tracks"][0]["twin_y_m"].get<double>(), 1.0);
}

TEST(GreenCache, APairedEntryRefusesWheelsWithUnequalForces) {
  // A paired entry holds G(a) + G(b) under one force: a vehicle whose right wheels carry 10 % more than its
  // left ones is refused, not convolved with it.
  auto c = quick_case("unequal", "cache_unequal");
  (void)run_stage(c, "green");  // the per-axle file: the paired entry
  const auto j = run_json(c, "green");
  ASSERT_EQ(j["green"]["tracks"].size(), 1u);
  const auto g = green::read_track_green(fs::path(j["green"]["tracks"][0]["file"].get<std::string>()));
  ASSERT_TRUE(g.paired());
  const auto f = sem::read_wheel_forces(write_two_axle_wheel_forces("unequal_wheels.csv", 30 / 3.6, 3.0, 1.1), 2.0);
  green::ConvolutionCase cc;
  cc.t_begin_s = 1, cc.duration_s = 1, cc.receiver_names = {"d4m", "d10m"};  // the axles within the stored reach
  const auto e = input_error([&] { (void)green::convolve({&g}, f, cc); });
  EXPECT_EQ(e.item(), "--forces");
  EXPECT_NE(std::string(e.what()).find("do not carry the forces"), std::string::npos) << e.what();
  const auto same = sem::read_wheel_forces(write_two_axle_wheel_forces("equal_wheels.csv", 30 / 3.6, 3.0, 1.0), 2.0);
  EXPECT_NO_THROW((void)green::convolve({&g}, same, cc)) << "equal wheels: served";
}

TEST(GreenCache, AWheelOffTheStoredTracksNamesTheWheelAndTheTracks) {
  sem::WheelForces f;
  f.source = "forces.csv", f.per_wheel = true, f.t_s = {0, 1};
  for (double y : {1.0, 0.5}) {
    sem::WheelForceHistory w;
    w.x_m = {0, 1}, w.y_m = {y, y}, w.F_N = w.F_static_N = {1, 1}, w.F_dynamic_N = {0, 0};
    f.wheels.push_back(w);
  }
  green::ConvolutionCase cc;
  cc.t_begin_s = 0, cc.duration_s = 1;
  const auto e = input_error([&] { (void)green::assign_tracks(f, {-1.0, 1.0}, cc); });
  EXPECT_EQ(e.item(), "--forces y_wheel2_m");
  EXPECT_NE(std::string(e.what()).find("wheel 2 runs at y = 0.5 m"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("y = -1, 1 m"), std::string::npos) << e.what();
}

TEST(GreenCache, UnknownMethodIsRefused) {
  auto c = quick_case("method", "cache_method");
  c.method = "fast";
  const auto e = input_error([&] { stages::run_ground_stage(c); });
  EXPECT_EQ(e.item(), "--method");
}
