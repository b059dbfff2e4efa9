// The command-line options validation and sensitivity share: --case FILE, then options that override single
// keys of the case (--speed-kmh, --fmax-hz, ..., --set SECTION.KEY=VALUE, --param NAME=VALUE), --full,
// --dry-run. The command line always wins over the case file.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <vector>

#include "run_case.hpp"

namespace roadvib::pipeline {

class CaseCli {
 public:
  explicit CaseCli(CLI::App& app);
  /// After app.parse: reads the case file (if any) and applies the command-line overrides. --full sets
  /// ground.fmax_hz = 50 unless --fmax-hz is given; --direct sets ground.method = direct.
  RunCase load() const;
  bool full = false, dry_run = false, direct = false;
  std::string case_file;
  /// Checkpoints of the ground runs (ground_response's --checkpoint-every-s, --resume): kept in
  /// OUT.checkpoint beside the output folder.
  double checkpoint_every_s = 0;
  std::string resume;

 private:
  struct Override {
    std::string id, flag;
    CLI::Option* opt;
    std::string value;
  };
  std::vector<Override> overrides_;  // stable addresses: reserved in the constructor
  std::vector<std::string> params_, sets_, ground_extra_;
};

/// Prints the stage command lines a run would use (--dry-run).
void print_dry_run(const RunCase& rc, const std::string& label);

}  // namespace roadvib::pipeline
