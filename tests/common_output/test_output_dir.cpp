// OutputDir's commit replaces the previous run as a whole: a re-run that writes fewer snapshots leaves none of
// the older ones, a stage's sub-folder is replaced, a folder roadvib did not write keeps its own files, a file
// in the way stops the commit before anything changes, the manifest cannot reach outside the folder, an input
// of the run that the commit would remove is refused, and a shared folder (generated code) is only added to.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "../support/files.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/output_dir.hpp"

namespace fs = std::filesystem;
using roadvib::OutputDir;

namespace {

/// A fresh scratch folder named after the running test.
fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d =
      fs::temp_directory_path() / (std::string("roadvib_output_dir_") + info->name() + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

/// Every file under root (folders left out), relative, in generic form.
std::set<std::string> files(const fs::path& root) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (!e.is_directory()) out.insert(e.path().lexically_relative(root).generic_string());
  return out;
}

/// One run of a ground stage into dir: receivers.csv, `snapshots` snapshot files and, with any, surface.pvd.
void ground_run(const fs::path& dir, int snapshots, const std::string& tag) {
  OutputDir out(dir);
  write(out.file("receivers.csv"), tag);
  for (int k = 0; k < snapshots; ++k) write(out.file("snapshots/surface_0000" + std::to_string(k) + ".vtu"), tag);
  if (snapshots > 0) write(out.file("surface.pvd"), tag);
  out.commit();
}

}  // namespace

TEST(OutputDir, ARerunWithFewerSnapshotsLeavesNoStaleSnapshot) {
  const auto d = scratch();
  ground_run(d, 5, "first");
  EXPECT_EQ(files(d).size(), 8u);  // receivers.csv, 5 snapshots, surface.pvd, the manifest
  ground_run(d, 2, "second");
  EXPECT_EQ(files(d), (std::set<std::string>{".roadvib-run", "receivers.csv", "snapshots/surface_00000.vtu",
                                             "snapshots/surface_00001.vtu", "surface.pvd"}));
  EXPECT_EQ(roadvib::test::slurp(d / "snapshots" / "surface_00001.vtu"), "second");
  ground_run(d, 0, "third");  // no snapshots at all: no surface.pvd, no snapshots/ folder
  EXPECT_EQ(files(d), (std::set<std::string>{".roadvib-run", "receivers.csv"}));
  EXPECT_FALSE(fs::exists(d / "snapshots"));
  EXPECT_EQ(roadvib::test::slurp(d / OutputDir::kManifest).find("snapshots/"), std::string::npos);
  fs::remove_all(d);
}

TEST(OutputDir, StageSubFoldersAreReplacedWhole) {
  const auto d = scratch();
  for (int snapshots : {3, 0}) {
    OutputDir run(d);  // the pipeline: each stage writes its own staged folder inside the run's staging area
    ground_run(run.file("ground"), snapshots, "g");
    write(run.file("summary.json"), "{}");
    run.commit();
  }
  EXPECT_EQ(files(d), (std::set<std::string>{".roadvib-run", "summary.json", "ground/.roadvib-run", "ground/receivers.csv"}));
  // A stage re-run alone into its folder replaces that stage's files only.
  ground_run(d / "ground", 1, "alone");
  EXPECT_TRUE(fs::exists(d / "ground" / "surface.pvd"));
  EXPECT_TRUE(fs::exists(d / "summary.json"));
  fs::remove_all(d);
}

TEST(OutputDir, AForeignFolderIsNotWiped) {
  const auto d = scratch();
  write(d / "notes.txt", "mine");
  write(d / "data" / "keep.csv", "mine too");
  {
    OutputDir out(d);
    write(out.file("a.csv"), "run 1");
    write(out.file("data/b.csv"), "run 1");
    out.commit();
  }
  {
    OutputDir out(d);
    write(out.file("c.csv"), "run 2");
    out.commit();
  }
  EXPECT_EQ(files(d), (std::set<std::string>{".roadvib-run", "c.csv", "data/keep.csv", "notes.txt"}));
  EXPECT_EQ(roadvib::test::slurp(d / "notes.txt"), "mine");
  EXPECT_EQ(roadvib::test::slurp(d / "data" / "keep.csv"), "mine too");
  fs::remove_all(d);
}

TEST(OutputDir, AFolderInTheWayStopsTheCommitBeforeAnythingChanges) {
  const auto d = scratch();
  {
    OutputDir out(d);
    write(out.file("a.csv"), "run 1");
    out.commit();
  }
  write(d / "ppv.csv" / "mine.txt", "a folder of the user's where the run writes a file");
  {
    OutputDir out(d);
    write(out.file("ppv.csv"), "run 2");
    EXPECT_THROW(out.commit(), std::runtime_error);
  }
  EXPECT_EQ(files(d), (std::set<std::string>{".roadvib-run", "a.csv", "ppv.csv/mine.txt"}));
  fs::remove_all(d);
}

TEST(OutputDir, TheManifestCannotReachOutsideTheFolder) {
  const auto base = scratch();
  const auto d = base / "out", outside = base / "outside";
  write(outside / "victim.txt", "not the run's");
  fs::create_directories(d);
  fs::create_directory_symlink(outside, d / "link");
  write(d / OutputDir::kManifest, "../outside/victim.txt\n" + (outside / "victim.txt").string() + "\nlink/victim.txt\n");
  {
    OutputDir out(d);
    write(out.file("a.csv"), "run");
    out.commit();
  }
  EXPECT_EQ(roadvib::test::slurp(outside / "victim.txt"), "not the run's");
  EXPECT_TRUE(fs::is_symlink(d / "link"));
  fs::remove_all(base);
}

TEST(OutputDir, AnInputThePreviousRunLeftIsRefused) {
  const auto d = scratch();
  ground_run(d, 0, "first");
  write(d / "mine.csv", "the user's");
  OutputDir out(d);
  EXPECT_NO_THROW(out.keep(d / "mine.csv", "--forces"));        // no run wrote it: it stays
  EXPECT_NO_THROW(out.keep(d.parent_path() / "x.csv", "--forces"));  // outside the folder
  try {
    out.keep(d / "receivers.csv", "--receivers");
    ADD_FAILURE() << "an input the commit would remove was accepted";
  } catch (const roadvib::InputError& e) {
    EXPECT_EQ(e.item(), "--out");
    EXPECT_NE(std::string(e.what()).find("--receivers"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

TEST(OutputDir, ASharedFolderIsOnlyAddedTo) {
  const auto d = scratch();
  for (const char* name : {"a.hpp", "b.hpp"}) {
    OutputDir out(d, OutputDir::Mode::shared);
    write(out.file(name), name);
    out.commit();
  }
  EXPECT_EQ(files(d), (std::set<std::string>{"a.hpp", "b.hpp"}));
  fs::remove_all(d);
}
