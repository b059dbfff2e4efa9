// The skeleton every stage program shares: its schema's options on the command line, --case FILE (the
// stage's TOML case), the run, and one exit-code convention: 0 done, 1 a failure during the run, 2 bad input
// (an InputError: file and line or the option, and what was expected; a malformed command line too), 0 for
// --help; 128 + the signal's number after SIGINT or SIGTERM (common/interrupt.hpp). Messages go to stderr as "PROGRAM: error: ...".
#pragma once

#include <functional>
#include <string>

#include "roadvib/common/schema.hpp"

namespace CLI {
class App;
class ParseError;
}

namespace roadvib {

/// Parses argv into `schema` (and the extra options `extra` adds to the app), applies --case (its keys at
/// the top level, or in [case_table] if given), then calls `run`; returns the process exit code.
int stage_main(const std::string& name, const std::string& description, int argc, char** argv, Schema& schema,
               const std::function<void(CLI::App&)>& extra, const std::function<int()>& run,
               const std::string& case_table = {});

/// A stage program over a typed case: the case bound by `schema_fn` (keys in the whole-run section `section`),
/// run by `run_fn` after the command line and --case are applied.
template <class Case>
int stage_program(const std::string& name, const std::string& section, const std::string& description, int argc,
                  char** argv, void (*schema_fn)(Schema&, Case&), void (*run_fn)(const Case&)) {
  Case c;
  Schema s(name, section);
  schema_fn(s, c);
  return stage_main(name, description, argc, argv, s, {}, [&] { return run_fn(c), 0; });
}

/// Prints CLI11's message for a parse error (or the help) and returns the exit code of the convention above:
/// 0 for --help, 2 for a malformed command line (an unknown option, an extra argument, a bad value).
int command_line_exit(const CLI::App& app, const CLI::ParseError& e);

/// Runs `body`, turning its exceptions into the exit-code convention above with "NAME: error: ..." on stderr.
int guarded(const std::string& name, const std::function<int()>& body);

}  // namespace roadvib
