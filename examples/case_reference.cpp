// case_reference: writes the case-file reference generated from the stages' schemas (to stdout, or to the
// file given), e.g. ./build/default/examples/case_reference docs/case-reference.md
#include <cstdio>
#include <fstream>

#include "case_reference.hpp"

int main(int argc, char** argv) {
  const std::string text = roadvib::pipeline::case_reference_markdown();
  if (argc > 1) {
    std::ofstream out(argv[1]);
    out << text;
    return out ? 0 : 1;
  }
  std::fputs(text.c_str(), stdout);
  return 0;
}
