// The bad-input corpus: every row of corpus.tsv run as its own test. Each case writes its input files into a
// scratch folder, runs the program, and checks the exit code (program.hpp: 2 for bad input, 1 for a failure
// during the run), that the message holds every expected word, that no stage of a whole run started (bad
// input is refused before the first stage), and that the output directory (@OUT@) does not exist
// afterwards: a refused run leaves nothing behind.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "../support/files.hpp"
#include "corpus_table.hpp"

namespace fs = std::filesystem;
using roadvib::test::CorpusRow;

namespace {

const std::map<std::string, std::string>& programs() {
  static const std::map<std::string, std::string> p = {
#ifdef ROADVIB_EXE_truck_over_bump
      {"truck_over_bump", ROADVIB_EXE_truck_over_bump},
#endif
#ifdef ROADVIB_EXE_ground_response
      {"ground_response", ROADVIB_EXE_ground_response},
#endif
#ifdef ROADVIB_EXE_postprocess
      {"postprocess", ROADVIB_EXE_postprocess},
#endif
#ifdef ROADVIB_EXE_validation
      {"validation", ROADVIB_EXE_validation},
#endif
#ifdef ROADVIB_EXE_sensitivity
      {"sensitivity", ROADVIB_EXE_sensitivity},
#endif
#ifdef ROADVIB_EXE_lamb
      {"lamb", ROADVIB_EXE_lamb},
#endif
#ifdef ROADVIB_EXE_mesh_ground
      {"mesh_ground", ROADVIB_EXE_mesh_ground},
#endif
  };
  return p;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size()) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

namespace roadvib::test {
// The case's name and line in test logs (instead of gtest's bytes of the object).
void PrintTo(const CorpusRow& r, std::ostream* os) { *os << r.name << " (corpus.tsv:" << r.line << ")"; }
}  // namespace roadvib::test

namespace {

class BadInput : public ::testing::TestWithParam<CorpusRow> {};

TEST_P(BadInput, RefusedWithItsMessageAndNothingWritten) {
  const CorpusRow& r = GetParam();
  SCOPED_TRACE("corpus.tsv:" + std::to_string(r.line) + " (" + r.name + ")");
  const auto exe = programs().find(r.program);
  if (exe == programs().end()) GTEST_SKIP() << r.program << " is not in this build";
  const fs::path dir = fs::temp_directory_path() / ("roadvib_bad_input_" + r.name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "out";
  for (const auto& f : r.files) {
    const std::string name = replace_all(f.name, "@DIR@", dir.string());
    if (name.back() == '/') {
      fs::create_directories(dir / name);
      continue;
    }
    std::ofstream(dir / name, std::ios::binary) << replace_all(replace_all(f.content, "@DIR@", dir.string()), "@OUT@",
                                                               out.string());
  }
  const std::string args = replace_all(replace_all(r.args, "@DIR@", dir.string()), "@OUT@", out.string());
  std::string output;
  // Run in the scratch folder: a case that would write relative paths writes them there.
  const int status = roadvib::test::run_capture("cd " + dir.string() + " && " + exe->second + " " + args, output);
  ASSERT_TRUE(WIFEXITED(status)) << "status " << status << "\n" << output;
  EXPECT_EQ(WEXITSTATUS(status), r.exit_code) << args << "\n" << output;
  for (const auto& w : r.words) EXPECT_NE(output.find(w), std::string::npos) << "missing '" << w << "' in:\n" << output;
  // Refused before any long computation: a whole run (validation, sensitivity) before its first stage.
  EXPECT_EQ(output.find("stage 1/"), std::string::npos) << "a stage ran before the refusal:\n" << output;
  EXPECT_FALSE(fs::exists(out)) << out << " was written";
  fs::remove_all(dir);
}

// A malformed table stops the test program (and so the test discovery) with the line at fault.
std::vector<CorpusRow> corpus() { return roadvib::test::read_corpus(ROADVIB_BAD_INPUT_CORPUS); }

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<CorpusRow>& i) { return i.param.name; });

}  // namespace
