// Schema: every key type read from a stage TOML file and from the command line (the command line wins),
// written back as TOML that reads back to the same values, lists and [table] files (another table beside it
// refused), errors naming the file, line and key (unknown key, wrong type, non-finite number), the equivalent
// command, the whole-run places of the keys, and the program skeleton's exit codes.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <unistd.h>

#include "../support/input_errors.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/program.hpp"
#include "roadvib/common/schema.hpp"

using namespace roadvib;
namespace fs = std::filesystem;

namespace {

struct Case {
  double speed_kmh = 30;
  int order = 4;
  std::string tyre = "disc";
  bool springs = true;
  std::optional<double> x0_m;
  unsigned seed = 1;
  std::vector<double> depths_m{1.5, 4.0};
  std::vector<std::string> names{"a", "b"};
  std::map<std::string, double> parameters;
};

void bind(Schema& s, Case& c) {
  s.add("speed_kmh", c.speed_kmh, "speed, km/h", "speed_km_h");
  s.add("order", c.order, "order");
  s.add("tyre", c.tyre, "tyre model", "vehicle.tyre");
  s.add("viscous_springs", c.springs, "springs");
  s.add("x0_m", c.x0_m, "start, m");
  s.add("seed", c.seed, "seed", "mesh.seed");
  s.add("depths_m", c.depths_m, "depths, m");
  s.add("names", c.names, "names");
  s.add("out", c.tyre, "not in the whole-run case", "-");
  s.add_table("parameters", "--param", c.parameters, "model parameter");
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".toml");
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(Schema, StageTomlSetsEveryTypeAndRoundTrips) {
  Case c;
  Schema s("prog", "ground");
  bind(s, c);
  const auto f = write("schema_all", "speed_kmh = 45\norder = 2\ntyre = \"cam\"\nviscous_springs = false\nx0_m = -3.5\n"
                                     "seed = 7\ndepths_m = [1.0, 2.5, 6]\nnames = [\"x\"]\n[parameters]\nk_N_m = 7e5\n");
  s.apply_toml(f.string());
  EXPECT_EQ(c.speed_kmh, 45.0);
  EXPECT_EQ(c.order, 2);
  EXPECT_EQ(c.tyre, "cam");
  EXPECT_FALSE(c.springs);
  ASSERT_TRUE(c.x0_m);
  EXPECT_EQ(*c.x0_m, -3.5);
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(c.depths_m, (std::vector<double>{1.0, 2.5, 6.0}));
  EXPECT_EQ(c.names, (std::vector<std::string>{"x"}));
  EXPECT_EQ(c.parameters.at("k_N_m"), 7e5);
  EXPECT_EQ(s.origin("order"), f.string() + ":2");
  EXPECT_EQ(s.line_of("parameters", "k_N_m"), 10);
  // The resolved TOML reads back into a fresh case to the same values.
  const auto g = write("schema_again", s.to_toml());
  Case d;
  Schema t("prog", "ground");
  bind(t, d);
  t.apply_toml(g.string());
  EXPECT_EQ(t.to_toml(), s.to_toml());
  EXPECT_EQ(d.depths_m, c.depths_m);
  EXPECT_EQ(d.parameters, c.parameters);
  fs::remove(f), fs::remove(g);
}

TEST(Schema, CommandLineWinsOverTheCaseFile) {
  Case c;
  Schema s("prog", "ground");
  bind(s, c);
  CLI::App app;
  s.add_to(app);
  const char* argv[] = {"prog", "--speed-kmh", "60", "--depths-m", "2,3", "--viscous-springs=false", "--param", "m_kg=5"};
  app.parse(8, const_cast<char**>(argv));
  const auto f = write("schema_cli", "speed_kmh = 45\norder = 3\n[parameters]\nm_kg = 1.0\n");
  s.apply_toml(f.string());
  s.apply_command_line();
  EXPECT_EQ(c.speed_kmh, 60.0);  // the command line
  EXPECT_EQ(c.order, 3);         // the file
  EXPECT_EQ(c.depths_m, (std::vector<double>{2.0, 3.0}));
  EXPECT_FALSE(c.springs);
  EXPECT_EQ(c.parameters.at("m_kg"), 5.0);
  EXPECT_EQ(s.origin("speed_kmh"), "--speed-kmh");
  fs::remove(f);
}

TEST(Schema, ErrorsNameFileLineAndKey) {
  Case c;
  Schema s("prog", "ground");
  bind(s, c);
  auto e = test::input_error([&] { s.apply_toml(write("schema_e1", "order = 2\nspeed = 4\n").string()); });
  EXPECT_EQ(e.item(), "speed");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos);
  e = test::input_error([&] { s.apply_toml(write("schema_e2", "\norder = 2.5\n").string()); });
  EXPECT_EQ(e.item(), "order");
  EXPECT_EQ(e.line(), 2);
  e = test::input_error([&] { s.apply_toml(write("schema_e3", "depths_m = [1.0, \"x\"]\n").string()); });
  EXPECT_EQ(e.item(), "depths_m[1]");
  e = test::input_error([&] { s.apply_toml(write("schema_e4", "speed_kmh = nan\n").string()); });
  EXPECT_EQ(e.item(), "speed_kmh");
  e = test::input_error([&] { s.set_text("speed_kmh", "inf", "--speed-kmh"); });
  EXPECT_EQ(e.item(), "--speed-kmh");
  e = test::input_error([&] { s.set_text("seed", "-1", "--seed"); });
  EXPECT_EQ(e.item(), "--seed");
  e = test::input_error([&] { s.set_text("order", "4x", "--order"); });
  EXPECT_EQ(e.item(), "--order");
  for (const char* n : {"schema_e1", "schema_e2", "schema_e3", "schema_e4"})
    fs::remove(fs::temp_directory_path() / (std::string(n) + "_" + std::to_string(::getpid()) + ".toml"));
}

TEST(Schema, TableFileReadsItsTableOnly) {
  Case c;
  Schema s("mesher", "mesh");
  bind(s, c);
  const auto f = write("schema_table", "[mesh]\norder = 2\nradius = 3\n");
  const auto e = test::input_error([&] { s.apply_toml(f.string(), "mesh"); });
  EXPECT_EQ(e.item(), "mesh.radius");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(s.to_toml("mesh").rfind("[mesh]\n", 0), 0u);
  // Another table beside it is refused, not left unread.
  const auto g = write("schema_table_other", "[mesh]\norder = 2\n[vehicle]\nanything = 1\n");
  const auto eo = test::input_error([&] { s.apply_toml(g.string(), "mesh"); });
  EXPECT_EQ(eo.item(), "vehicle");
  EXPECT_EQ(eo.line(), 3);
  fs::remove(f), fs::remove(g);
}

TEST(Schema, WholeRunPlacesAndTheEquivalentCommand) {
  Case c;
  Schema s("prog", "ground");
  bind(s, c);
  EXPECT_EQ(s.find("speed_kmh")->case_id, "speed_km_h");
  EXPECT_EQ(s.find("order")->case_id, "ground.order");
  EXPECT_EQ(s.find("out")->case_id, "");
  EXPECT_EQ(s.find("tyre")->case_id, "vehicle.tyre");
  EXPECT_EQ(s.find("seed")->case_id, "mesh.seed");
  EXPECT_EQ(s.find_case_id("ground.order")->key, "order");
  EXPECT_EQ(s.find("order")->default_text, "4");
  s.set("order", Value(std::int64_t(6)), "case.toml:3");
  const auto cmd = s.command_line();
  EXPECT_NE(std::find(cmd.begin(), cmd.end(), "--order=6"), cmd.end());
  EXPECT_NE(std::find(cmd.begin(), cmd.end(), "--depths-m=1.5,4"), cmd.end());
  EXPECT_EQ(std::find(cmd.begin(), cmd.end(), "--x0-m="), cmd.end());  // unset optional: left out
  EXPECT_NE(s.reference_markdown().find("| `order` | `ground.order` | an integer | `4` |"), std::string::npos);
}

TEST(Program, ExitCodesFollowTheConvention) {
  EXPECT_EQ(guarded("t", [] { return 0; }), 0);
  EXPECT_EQ(guarded("t", []() -> int { throw InputError("--x", "bad"); }), 2);
  EXPECT_EQ(guarded("t", []() -> int { throw std::runtime_error("failed"); }), 1);
  Case c;
  Schema s("prog", "ground");
  bind(s, c);
  const char* argv[] = {"prog", "--order", "five"};
  EXPECT_EQ(stage_main("prog", "test", 3, const_cast<char**>(argv), s, {}, [] { return 0; }), 2);
  const char* ok[] = {"prog", "--order", "5"};
  Case d;
  Schema t("prog", "ground");
  bind(t, d);
  EXPECT_EQ(stage_main("prog", "test", 3, const_cast<char**>(ok), t, {}, [&] { return d.order == 5 ? 0 : 3; }), 0);
}
