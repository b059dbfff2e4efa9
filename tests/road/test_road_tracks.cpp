// make_road: the lateral-extent rule (wheel centre inside the obstacle's [y_from, y_to] or a flat road), a
// pothole under one track, a speed cushion straddled by a 2.0 m track and hit by a 1.5 m track, per-track CSV
// profiles (both layouts, a bad column, a wheel at y = 0), one-track roughness under every wheel equal to
// make_profile value for value, and the errors naming their item.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "../support/input_errors.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/road/road_tracks.hpp"

using namespace roadvib::road;
using roadvib::test::input_error;
using roadvib::test::item_of;
namespace fs = std::filesystem;

namespace {
fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(ROADVIB_BINARY_DIR) / "test_tmp" / "road_tracks";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

std::vector<double> heights(const Profile& p) {
  std::vector<double> h;
  for (int i = 0; i < 400; ++i) h.push_back(p.height_m(-3.0 + 0.0517 * i));
  return h;
}

// A cosine speed cushion 1.7 m wide (y in [-0.85, 0.85] m), 65 mm high, 2.5 m long, starting at x = 4 m.
ProfileSpec cushion() {
  ProfileSpec s;
  s.kind = "cosine";
  s.x_start_m = 4.0;
  s.height_m = 0.065;
  s.length_m = 2.5;
  s.y_from_m = -0.85;
  s.y_to_m = 0.85;
  return s;
}
}  // namespace

// Hand-derived: a wheel's centre inside [-0.85, 0.85] m meets the 65 mm crest at x = 4 + 1.25 m, one outside
// sees h = 0. Truck track 2.0 m: wheels at +-1.0 m, outside, both on flat road; car track 1.5 m: +-0.75 m, inside.
TEST(RoadTracks, SpeedCushionStraddledByTruckHitByCar) {
  const Road road = make_road(cushion(), 0.0);
  const double crest = 4.0 + 1.25;
  for (double y : {1.0, -1.0}) {
    EXPECT_EQ(road.under_wheel(y)->height_m(crest), 0.0) << "truck wheel at y = " << y;
    EXPECT_EQ(road.under_wheel(y)->kinks_m().size(), 0u);
  }
  for (double y : {0.75, -0.75}) EXPECT_NEAR(road.under_wheel(y)->height_m(crest), 0.065, 1e-15) << y;
  const std::vector<double> truck{1.0, -1.0}, car{0.75, -0.75};
  EXPECT_TRUE(road.same_under_all(truck));  // both on the flat road: a planar truck model may run
  EXPECT_TRUE(road.same_under_all(car));    // both on the cushion
  EXPECT_FALSE(road.same_under_all(std::vector<double>{0.75, 1.0}));
  EXPECT_FALSE(road.two_tracks());
  EXPECT_EQ(road.profiles().size(), 2u);
  EXPECT_NE(road.describe().find("[-0.85, 0.85] m"), std::string::npos) << road.describe();
}

// The rule at the bounds: the wheel centre at y_from or y_to is inside (closed interval), just beyond is outside.
TEST(RoadTracks, PotholeUnderTheLeftTrackOnly) {
  ProfileSpec s;
  s.kind = "pothole";
  s.x_start_m = 5.0;
  s.height_m = 0.05;
  s.length_m = 1.0;
  s.pothole_shape = "cosine";
  s.y_from_m = 0.4;
  s.y_to_m = 1.1;
  const Road road = make_road(s, 0.0);
  EXPECT_NEAR(road.under_wheel(0.75)->height_m(5.5), -0.05, 1e-15);
  EXPECT_EQ(road.under_wheel(-0.75)->height_m(5.5), 0.0);
  EXPECT_NEAR(road.under_wheel(0.4)->height_m(5.5), -0.05, 1e-15);
  EXPECT_NEAR(road.under_wheel(1.1)->height_m(5.5), -0.05, 1e-15);
  EXPECT_EQ(road.under_wheel(std::nextafter(0.4, 0.0))->height_m(5.5), 0.0);
  EXPECT_EQ(road.under_wheel(std::nextafter(1.1, 2.0))->height_m(5.5), 0.0);
  EXPECT_EQ(road.under_wheel(0.0)->height_m(5.5), 0.0);  // centre line: outside, flat
  // a planar model standing for wheels at +-0.75 m must be refused on this road
  EXPECT_FALSE(road.same_under_all(std::vector<double>{0.75, -0.75}));
  EXPECT_TRUE(road.same_under_all(std::vector<double>{0.75, 0.9}));
  EXPECT_TRUE(road.same_under_all(std::vector<double>{}));
  EXPECT_FALSE(road.two_tracks());  // the wheels differ by their y, not by their side
  // a bound alone: [0.4, +inf)
  s.y_to_m.reset();
  const Road open = make_road(s, 0.0);
  EXPECT_NEAR(open.under_wheel(50.0)->height_m(5.5), -0.05, 1e-15);
  EXPECT_EQ(open.under_wheel(0.3)->height_m(5.5), 0.0);
}

// Full width, one roughness track: one profile under every wheel (y = 0 included), equal to make_profile.
TEST(RoadTracks, FullWidthOneTrackIsMakeProfileUnderEveryWheel) {
  ProfileSpec s;
  s.kind = "trapezoid";
  s.x_start_m = 2.0;
  RoughnessSpec r;
  r.iso_class = 'C';
  r.seed = 11;
  s.roughness = r;
  const Road road = make_road(s, 2.0);
  const ProfilePtr p = road.under_wheel(0.9);
  for (double y : {-1.2, 0.0, 0.3}) EXPECT_EQ(road.under_wheel(y), p);
  EXPECT_EQ(road.profiles().size(), 1u);
  EXPECT_FALSE(road.two_tracks());
  EXPECT_EQ(heights(*p), heights(*make_profile(s)));
  EXPECT_EQ(p->describe(), make_profile(s)->describe());
}

// Narrow obstacle with one roughness track: inside = make_profile (obstacle + roughness), outside = the same
// roughness on a flat road.
TEST(RoadTracks, RoughnessUnderBothTheObstacleAndTheFlatRoadBeside) {
  ProfileSpec s = cushion();
  RoughnessSpec r;
  r.iso_class = 'D';
  r.table_x_min_m = -5;
  r.table_x_max_m = 30;
  s.roughness = r;
  const Road road = make_road(s, 2.0);
  EXPECT_EQ(heights(*road.under_wheel(0.75)), heights(*make_profile(s)));
  EXPECT_EQ(heights(*road.under_wheel(-1.0)), heights(*add_roughness(make_flat(), r)));
  EXPECT_TRUE(road.same_under_all(std::vector<double>{1.0, -1.0}));
}

TEST(RoadTracks, CsvTwoTracks) {
  const auto path = write_file("two.csv", "# left and right wheel paths\nx_m,z_left_m,z_right_m\n0,0,0\n1,0.02,-0.01\n"
                                          "2,0,0\n");
  ProfileSpec s;
  s.kind = "csv";
  s.csv_path = path.string();
  const Road road = make_road(s, 0.0);
  EXPECT_NEAR(road.under_wheel(0.8)->height_m(0.5), 0.01, 1e-15);
  EXPECT_NEAR(road.under_wheel(-0.8)->height_m(0.5), -0.005, 1e-15);
  EXPECT_NEAR(road.under_wheel(-0.8)->slope(1.5), 0.01, 1e-15);
  EXPECT_TRUE(road.two_tracks());
  EXPECT_FALSE(road.same_under_all(std::vector<double>{0.8, -0.8}));
  const auto e = input_error([&] { road.under_wheel(0.0); });
  EXPECT_EQ(e.item(), "csv_path");
  EXPECT_EQ(e.file(), path.string());
  EXPECT_NE(std::string(e.what()).find("z_left_m"), std::string::npos) << e.what();
  EXPECT_EQ(item_of([&] { road.same_under_all(std::vector<double>{0.8, 0.0}); }), "csv_path");
  // the obstacle restricted to y >= 0.2: a wheel at y = 0 is beside it, on the flat road
  s.y_from_m = 0.2;
  EXPECT_EQ(make_road(s, 0.0).under_wheel(0.0)->height_m(0.5), 0.0);
  // one profile needs z_m
  const auto e1 = input_error([&] { make_csv_profile(path); });
  EXPECT_EQ(e1.item(), "z_m");
  EXPECT_EQ(e1.file(), path.string());
  EXPECT_EQ(e1.line(), 2);
}

TEST(RoadTracks, CsvOneTrackUnderEveryWheel) {
  const auto path = write_file("one.csv", "x_m,z_m,comment_m\n0,0,7\n1,0.02,7\n2,0,7\n");
  ProfileSpec s;
  s.kind = "csv";
  s.csv_path = path.string();
  const Road road = make_road(s, 0.0);
  for (double y : {0.8, 0.0, -0.8}) EXPECT_NEAR(road.under_wheel(y)->height_m(0.5), 0.01, 1e-15) << y;
  EXPECT_FALSE(road.two_tracks());
  const CsvTracks t = make_csv_tracks(path);
  EXPECT_FALSE(t.two_tracks);
  EXPECT_EQ(t.left, t.right);
}

// A track column that is not a track: error naming the column, the file, the header's line and the tracks.
TEST(RoadTracks, CsvBadTrackColumns) {
  const auto mid = write_file("mid.csv", "# three paths\nx_m,z_left_m,z_middle_m,z_right_m\n0,0,0,0\n1,1,1,1\n");
  const auto e = input_error([&] { make_csv_tracks(mid); });
  EXPECT_EQ(e.item(), "z_middle_m");
  EXPECT_EQ(e.file(), mid.string());
  EXPECT_EQ(e.line(), 2);
  const std::string what = e.what();
  for (const char* t : {"z_m", "z_left_m", "z_right_m", "y > 0", "y < 0"})
    EXPECT_NE(what.find(t), std::string::npos) << t << " in " << what;
  EXPECT_EQ(item_of([&] { make_csv_tracks(write_file("left.csv", "x_m,z_left_m\n0,0\n1,1\n")); }), "z_right_m");
  EXPECT_EQ(item_of([&] { make_csv_tracks(write_file("mix.csv", "x_m,z_m,z_left_m,z_right_m\n0,0,0,0\n1,1,1,1\n")); }),
            "z_m");
  EXPECT_EQ(item_of([&] { make_csv_tracks(write_file("none.csv", "x_m,height\n0,0\n1,1\n")); }), "z_m");
  const auto e2 = input_error([&] { make_csv_tracks(write_file("inf.csv", "x_m,z_left_m,z_right_m\n0,0,0\n1,0,inf\n")); });
  EXPECT_EQ(e2.item(), "z_right_m");
  EXPECT_EQ(e2.line(), 3);
  ProfileSpec s;
  s.kind = "csv";
  s.csv_path = mid.string();
  EXPECT_EQ(item_of([&] { make_road(s, 0.0); }), "z_middle_m");
}

TEST(RoadTracks, ErrorsNameTheItem) {
  ProfileSpec s = cushion();
  s.y_to_m = -0.85;
  EXPECT_EQ(item_of([&] { make_road(s, 0.0); }), "y_to_m");
  s = cushion();
  s.y_from_m = NAN;
  EXPECT_EQ(item_of([&] { make_road(s, 0.0); }), "y_from_m");
  s = cushion();
  s.length_m = 0.0;
  EXPECT_EQ(item_of([&] { make_road(s, 0.0); }), "length_m");  // the obstacle's own checks
  s = cushion();
  s.kind = "csv";
  EXPECT_EQ(item_of([&] { make_road(s, 0.0); }), "csv_path");
  EXPECT_EQ(item_of([&] { make_road(cushion(), 0.0).under_wheel(NAN); }), "wheel y_m");
  // two roughness tracks need a track spacing, and a wheel at y = 0 is on neither
  s = cushion();
  RoughnessSpec r;
  r.tracks = RoughnessTracks::two;
  s.roughness = r;
  EXPECT_EQ(item_of([&] { make_road(s, 0.0); }), "track_spacing_m");
  EXPECT_EQ(item_of([&] { make_road(s, NAN); }), "track_spacing_m");
  EXPECT_EQ(item_of([&] { make_road(s, 1.8).under_wheel(0.0); }), "roughness_tracks");
  EXPECT_EQ(item_of([&] { make_profile(s); }), "roughness_tracks");  // one profile cannot hold two tracks
  r.n_waves = 0;
  s.roughness = r;
  EXPECT_EQ(item_of([&] { make_road(s, 1.8); }), "n_waves");
}

TEST(RoadTracks, RoughnessTracksFromText) {
  EXPECT_EQ(roughness_tracks_from("auto", true), RoughnessTracks::two);
  EXPECT_EQ(roughness_tracks_from("auto", false), RoughnessTracks::one);
  EXPECT_EQ(roughness_tracks_from("one", true), RoughnessTracks::one);
  EXPECT_EQ(roughness_tracks_from("two", false), RoughnessTracks::two);
  EXPECT_EQ(item_of([] { roughness_tracks_from("three", true); }), "roughness_tracks");
}
