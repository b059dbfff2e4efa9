// The resolved whole-run case: every key of the case with the value the run used. Keys the case left unset
// are read back from the stage programs' own resolved cases (vehicle/resolved_case.toml, ground/case.toml,
// post/resolved_case.toml), so the defaults are never copied here. --case on the file reproduces the run.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "run_case.hpp"
#include "stage_args.hpp"

namespace roadvib::pipeline {

struct ResolvedCase {
  std::string toml;                   // the file's text
  std::vector<std::string> warnings;  // stage options the whole-run case does not carry
};

/// `program`: "validation" or "sensitivity". Keys in `no_fill` are not read back from the stages (a
/// sensitivity scenario changed them). `sensitivity`: the [sensitivity] section to write (sensitivity only).
ResolvedCase resolve_case(const RunCase& rc, const std::string& program, const StageDirs& dirs,
                          const std::set<std::string>& no_fill = {}, const SensitivitySpec* sensitivity = nullptr);

}  // namespace roadvib::pipeline
