// The work folder of a benchmark that calls the stages in process (as the pipeline does), and the call of
// one stage with its output into the folder's bench.log: a failure prints the stage's message and ends the
// benchmark with exit code 1.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>

#include "stage_call.hpp"

namespace roadvib::bench {

class BenchStages {
 public:
  /// Empties (or creates) dir.
  explicit BenchStages(std::filesystem::path dir) : dir_(std::move(dir)), log_(dir_ / "bench.log") {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  const std::filesystem::path& dir() const { return dir_; }

  pipeline::StageRun run(const std::string& name, const std::function<void()>& body) const {
    std::printf("running %s (log %s)\n", name.c_str(), log_.c_str());
    std::fflush(stdout);
    try {
      return pipeline::call_stage(name, log_, "  " + name, body);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      std::exit(1);
    }
  }

 private:
  std::filesystem::path dir_, log_;
};

}  // namespace roadvib::bench
