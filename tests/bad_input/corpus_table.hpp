// The bad-input corpus table (corpus.tsv): one row per case, read into CorpusRow; the escapes of its input
// files' contents.
#pragma once

#include <string>
#include <vector>

namespace roadvib::test {

/// One input file a case writes into its scratch folder before running (a name ending in '/': a folder).
struct CorpusFile {
  std::string name, content;
};

/// One case: run `program` with `args` (@DIR@: the scratch folder, @OUT@: the output directory that must not
/// exist afterwards); expect `exit_code` and every word of `words` in the output.
struct CorpusRow {
  std::string name, program, args;
  int exit_code = 0;
  std::vector<std::string> words;
  std::vector<CorpusFile> files;
  int line = 0;  // line of the row in corpus.tsv
};

/// "a\nb\x41" -> the bytes: \n newline, \t tab, \\ backslash, \xHH any byte. Throws std::invalid_argument.
std::string unescape(const std::string& text);

/// Reads the table: tab-separated name, program, exit code, words ('|'-separated), arguments, then any number
/// of NAME=CONTENT file columns; '#' lines and blank lines are comments. Throws std::runtime_error naming the
/// line of a malformed row (a missing column, a bad exit code, a name that is not [A-Za-z0-9_]+ or repeats).
std::vector<CorpusRow> read_corpus(const std::string& path);

}  // namespace roadvib::test
