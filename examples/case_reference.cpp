// case_reference: writes the case-file reference generated from the stages' schemas (to stdout, or to the
// file given), e.g. ./build/default/examples/case_reference docs/case-reference.md
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <string>

#include "case_reference.hpp"

int main(int argc, char** argv) {
  CLI::App app{"roadvib case_reference: the case-file reference (Markdown) generated from the stages' schemas"};
  std::string file;
  app.add_option("FILE", file, "file to write (default: stdout)");
  CLI11_PARSE(app, argc, argv);
  const std::string text = roadvib::pipeline::case_reference_markdown();
  if (!file.empty()) {
    std::ofstream out(file);
    out << text;
    return out ? 0 : 1;
  }
  std::fputs(text.c_str(), stdout);
  return 0;
}
