// stage_main: parse, apply the case file, run, exit code.
#include "roadvib/common/program.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "roadvib/common/error.hpp"
#include "roadvib/common/interrupt.hpp"

namespace roadvib {

int guarded(const std::string& name, const std::function<int()>& body) {
  install_interrupt_handlers();
  try {
    return body();
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    return 128 + e.signal();
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", name.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", name.c_str(), e.what());
    return 1;
  }
}

int command_line_exit(const CLI::App& app, const CLI::ParseError& e) {
  return app.exit(e) == 0 ? 0 : 2;  // CLI11's own codes (e.g. 109 for an extra argument) folded into ours
}

int stage_main(const std::string& name, const std::string& description, int argc, char** argv, Schema& schema,
               const std::function<void(CLI::App&)>& extra, const std::function<int()>& run,
               const std::string& case_table) {
  CLI::App app{description};
  std::string case_file;
  app.add_option("--case", case_file,
                 "TOML case file of " + name + " (keys: the option names in snake_case" +
                     (case_table.empty() ? std::string(")") : ", in its [" + case_table + "] table)"));
  schema.add_to(app);
  if (extra) extra(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return command_line_exit(app, e);
  }
  return guarded(name, [&] {
    if (!case_file.empty()) schema.apply_toml(case_file, case_table);
    schema.apply_command_line();
    try {
      return run();
    } catch (const InputError& e) {
      throw schema.located(e);  // a key set in the case file is named there, with its line
    }
  });
}

}  // namespace roadvib
