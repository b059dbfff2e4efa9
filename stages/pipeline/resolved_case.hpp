// The resolved whole-run case: every key of the case with the value the run used, taken from the stages'
// typed cases as they ran (so the defaults are the stages' own, never copied here). --case on the file
// reproduces the run.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "run_case.hpp"
#include "stage_cases.hpp"

namespace roadvib::pipeline {

struct ResolvedCase {
  std::string toml;                   // the file's text
};

/// `program`: "validation" or "sensitivity"; `cases`: the stage cases of the run. Keys in `no_fill` are not
/// taken from the stages (a sensitivity scenario changed them). `sensitivity`: the [sensitivity] section to
/// write (sensitivity only).
ResolvedCase resolve_case(const RunCase& rc, const std::string& program, const StageCases& cases,
                          const std::set<std::string>& no_fill = {}, const SensitivitySpec* sensitivity = nullptr);

}  // namespace roadvib::pipeline
