// Reading corpus.tsv into CorpusRow (see corpus_table.hpp for the format).
#include "corpus_table.hpp"

#include <cctype>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace roadvib::test {

std::string unescape(const std::string& t) {
  std::string o;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] != '\\') {
      o += t[i];
      continue;
    }
    if (i + 1 >= t.size()) throw std::invalid_argument("a trailing backslash in '" + t + "'");
    const char c = t[++i];
    if (c == 'n') o += '\n';
    else if (c == 't') o += '\t';
    else if (c == '\\') o += '\\';
    else if (c == 'x' && i + 2 < t.size()) {
      o += static_cast<char>(std::stoi(t.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      throw std::invalid_argument(std::string("unknown escape \\") + c + " in '" + t + "'");
    }
  }
  return o;
}

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

bool is_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

}  // namespace

std::vector<CorpusRow> read_corpus(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<CorpusRow> rows;
  std::set<std::string> names;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    const auto where = path + ":" + std::to_string(lineno) + ": ";
    const auto cols = split(line, '\t');
    if (cols.size() < 5) throw std::runtime_error(where + "expected at least 5 tab-separated columns");
    CorpusRow r;
    r.line = lineno;
    r.name = cols[0];
    r.program = cols[1];
    if (!is_name(r.name) || !names.insert(r.name).second)
      throw std::runtime_error(where + "the name '" + r.name + "' is not [A-Za-z0-9_]+ or repeats");
    try {
      std::size_t end = 0;
      r.exit_code = std::stoi(cols[2], &end);
      if (end != cols[2].size()) throw std::invalid_argument(cols[2]);
    } catch (const std::exception&) {
      throw std::runtime_error(where + "the exit code '" + cols[2] + "' is not an integer");
    }
    for (auto& w : split(cols[3], '|'))
      if (!w.empty()) r.words.push_back(w);
    if (r.words.empty()) throw std::runtime_error(where + "no words for the message");
    r.args = cols[4];
    for (std::size_t c = 5; c < cols.size(); ++c) {
      const auto eq = cols[c].find('=');
      if (eq == std::string::npos || eq == 0) throw std::runtime_error(where + "a file column is not NAME=CONTENT");
      try {
        r.files.push_back({cols[c].substr(0, eq), unescape(cols[c].substr(eq + 1))});
      } catch (const std::exception& e) {
        throw std::runtime_error(where + e.what());
      }
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace roadvib::test
