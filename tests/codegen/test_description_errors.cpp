// Description errors: each names the item, the description file and line; main() then prints them,
// exits non-zero and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include "roadvib/codegen/model.hpp"

namespace {

using namespace roadvib::codegen;
namespace fs = std::filesystem;

bool any_contains(const std::vector<std::string>& v, const std::string& a, const std::string& b = {}) {
  for (const auto& s : v)
    if (s.find(a) != std::string::npos && s.find(b) != std::string::npos) return true;
  return false;
}

int run_main(Model& m, const fs::path& dir, const std::string& description_file = {}) {
  std::string a0 = "gen_bad", a1 = "--out-dir", a2 = dir.string(), a3 = "--description-file", a4 = description_file;
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), a4.data(), nullptr};
  return m.main(description_file.empty() ? 3 : 5, argv);
}

TEST(DescriptionErrors, EachIsReportedWithItemFileAndLine) {
  Model m("bad", "a description with mistakes");
  auto k = m.parameter("k_N_m", 1e5, "N/m", "stiffness", "representative");
  auto c = m.parameter("c_N_s_m", 1e3, "N s/m", "damping", "representative");
  auto l = m.parameter("l_m", 0.5, "m", "free length", "representative");
  auto neg = m.parameter("m_neg_kg", -2.0, "kg", "a negative mass", "representative");
  m.parameter("k_N_m", 2.0, "N/m", "duplicate", "representative");
  m.parameter("x_bad_m", 1.0, "m", "bad status", "guessed");
  auto z = m.free("z_m", "m");
  m.imposed("y_m", "m", z * 2);  // an imposed coordinate cannot follow a free one
  auto& b = m.body("box", neg, Inertia::diagonal(1, 1, 1), m.ground(), Transform::translate(0, 0, z));
  m.point("top", b, {0, 0, 1});
  m.spring_damper("spring", "top", "nowhere", k, c, l);
  const int line_unknown_point = __LINE__ - 1;
  m.spring_damper("spring2", "top", "top", k * 2, c, l);
  m.tyre("tyre", "top", k, c, neg);
  m.free("q_weird", "deg");
  const auto& e = m.errors();
  EXPECT_TRUE(any_contains(e, "force element 'spring'", "unknown point 'nowhere'"));
  EXPECT_TRUE(any_contains(e, "test_description_errors.cpp:" + std::to_string(line_unknown_point) + ":", "nowhere"));
  EXPECT_TRUE(any_contains(e, "body 'box'", "mass must be positive"));
  EXPECT_TRUE(any_contains(e, "parameter 'k_N_m'", "already used"));
  EXPECT_TRUE(any_contains(e, "parameter 'x_bad_m'", "status 'guessed'"));
  EXPECT_TRUE(any_contains(e, "coordinate 'y_m'", "free coordinate 'z_m'"));
  EXPECT_TRUE(any_contains(e, "force element 'spring2'", "both ends"));
  EXPECT_TRUE(any_contains(e, "force element 'spring2'", "must be a parameter"));
  EXPECT_TRUE(any_contains(e, "force element 'tyre'", "unloaded radius 'm_neg_kg' must be > 0"));
  EXPECT_TRUE(any_contains(e, "coordinate 'q_weird'", "unit 'deg'"));

  const fs::path dir = fs::temp_directory_path() / ("roadvib_codegen_bad_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(dir);
  testing::internal::CaptureStderr();
  EXPECT_NE(run_main(m, dir), 0);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("unknown point 'nowhere'"), std::string::npos) << err;
  EXPECT_NE(err.find("nothing written"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(DescriptionErrors, UnknownSymbolAndForeignBody) {
  Model m("bad2", "symbols from elsewhere");
  Model other("other", "another model");
  auto foreign = other.parameter("f_kg", 1.0, "kg", "foreign", "representative");
  auto z = m.free("z_m", "m");
  m.body("b", foreign, Inertia::diagonal(0, 0, 0), m.ground(), Transform::translate(0, 0, z));
  const auto& ob = other.body("ob", foreign, Inertia::diagonal(0, 0, 0), other.ground(), Transform());
  m.body("c", 1, Inertia::diagonal(0, 0, 0), ob, Transform());
  EXPECT_TRUE(any_contains(m.errors(), "body 'b' mass", "uses 'f_kg'"));
  EXPECT_TRUE(any_contains(m.errors(), "body 'c'", "another model"));
}

TEST(DescriptionErrors, ModelWithoutFreeCoordinateRefusesToGenerate) {
  Model m("empty", "nothing");
  const fs::path dir = fs::temp_directory_path() / "roadvib_codegen_empty_model";
  fs::remove_all(dir);
  testing::internal::CaptureStderr();
  EXPECT_NE(run_main(m, dir), 0);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("has no free coordinate"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir));
}

// The build passes the description's real path: the description's own lines are reported under it (the
// compiler's spelling of the file, e.g. relative under ccache, is not what a user opens), and the model's
// name must be the file's name.
TEST(DescriptionErrors, MessagesNameTheDescriptionFileTheBuildGave) {
  Model m("bad3", "a mistake in a user folder");
  auto z = m.free("z_m", "m");
  m.body("b", -1.0, Inertia::diagonal(0, 0, 0), m.ground(), Transform::translate(0, 0, z));
  const int line = __LINE__ - 1;
  const fs::path dir = fs::temp_directory_path() / "roadvib_codegen_bad3";
  fs::remove_all(dir);
  testing::internal::CaptureStderr();
  EXPECT_NE(run_main(m, dir, "/home/user/my models/bad3.cpp"), 0);
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("/home/user/my models/bad3.cpp:" + std::to_string(line) + ": body 'b'"), std::string::npos) << err;
  EXPECT_EQ(err.find("test_description_errors.cpp"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir));

  Model ok("ok3", "named unlike its file");
  auto mass = ok.parameter("m_kg", 1.0, "kg", "mass", "representative");
  auto z3 = ok.free("z_m", "m");
  ok.body("b", mass, Inertia::diagonal(0, 0, 0), ok.ground(), Transform::translate(0, 0, z3));
  testing::internal::CaptureStderr();
  EXPECT_NE(run_main(ok, dir, "/u/my_ok3.cpp"), 0);
  err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("/u/my_ok3.cpp:"), std::string::npos) << err;
  EXPECT_NE(err.find("model 'ok3': the description file is my_ok3.cpp: the model's name must be its file name, 'my_ok3'"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(DescriptionErrors, ValidModelGenerates) {
  Model m("ok_model", "one falling mass");
  auto mass = m.parameter("m_kg", 1.0, "kg", "mass", "representative");
  auto z = m.free("z_m", "m");
  m.body("b", mass, Inertia::diagonal(0, 0, 0), m.ground(), Transform::translate(0, 0, z));
  ASSERT_TRUE(m.errors().empty());
  const fs::path dir = fs::temp_directory_path() / "roadvib_codegen_ok_model";
  fs::remove_all(dir);
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_main(m, dir), 0);
  testing::internal::GetCapturedStdout();
  EXPECT_TRUE(fs::exists(dir / "ok_model.hpp"));
  EXPECT_TRUE(fs::exists(dir / "ok_model.cpp"));
  fs::remove_all(dir);
}

}  // namespace
