// The case-file reference (docs/case-reference.md), generated from the stages' schemas: the whole-run case
// section by section, then each stage program's own keys.
#pragma once

#include <string>

namespace roadvib::pipeline {

/// The Markdown text of docs/case-reference.md.
std::string case_reference_markdown();

}  // namespace roadvib::pipeline
