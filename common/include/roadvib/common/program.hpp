// The skeleton every stage program shares: its schema's options on the command line, --case FILE (the
// stage's TOML case), the run, and one exit-code convention: 0 done, 1 a failure during the run, 2 bad input
// (an InputError: file and line or the option, and what was expected), CLI11's own code for --help and
// malformed command lines. Messages go to stderr as "PROGRAM: error: ...".
#pragma once

#include <functional>
#include <string>

#include "roadvib/common/schema.hpp"

namespace CLI {
class App;
}

namespace roadvib {

/// Parses argv into `schema` (and the extra options `extra` adds to the app), applies --case (its keys at
/// the top level, or in [case_table] if given), then calls `run`; returns the process exit code.
int stage_main(const std::string& name, const std::string& description, int argc, char** argv, Schema& schema,
               const std::function<void(CLI::App&)>& extra, const std::function<int()>& run,
               const std::string& case_table = {});

/// Runs `body`, turning its exceptions into the exit-code convention above with "NAME: error: ..." on stderr.
int guarded(const std::string& name, const std::function<int()>& body);

}  // namespace roadvib
