// CSV reading and writing for roadvib tables.
#include "roadvib/common/csv.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "roadvib/common/error.hpp"

namespace roadvib {

std::size_t Table::column(const std::string& name, const std::string& file) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw InputError(name, "missing column (the header has " + std::to_string(columns.size()) + " columns)", file);
}

void Table::add_column(std::string name, std::vector<double> values) {
  if (!data.empty() && values.size() != rows())
    throw std::logic_error("Table::add_column: column '" + name + "' has the wrong length");
  columns.push_back(std::move(name));
  data.push_back(std::move(values));
}

void write_csv(const std::filesystem::path& path, const Table& t) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path.string());
  for (std::size_t c = 0; c < t.columns.size(); ++c) std::fprintf(f, "%s%s", c ? "," : "", t.columns[c].c_str());
  std::fputc('\n', f);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (std::size_t c = 0; c < t.columns.size(); ++c) std::fprintf(f, "%s%.10g", c ? "," : "", t.data[c][r]);
    std::fputc('\n', f);
  }
  if (std::fclose(f) != 0) throw std::runtime_error("error writing " + path.string());
}

static std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream ss(line);
  while (std::getline(ss, cur, ',')) {
    auto b = cur.find_first_not_of(" \t\r"), e = cur.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cur.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

Table read_csv(const std::filesystem::path& path) {
  std::error_code dir_ec;
  if (std::filesystem::is_directory(path, dir_ec)) throw InputError(path.string(), "is a directory, expected a CSV file");
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot open file");
  Table t;
  std::string line;
  int lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // A UTF-8 byte-order mark (spreadsheet exports) before the first line is not part of the header.
    if (lineno == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (line.empty() || line[0] == '#') continue;
    auto fields = split(line);
    if (!header) {
      t.columns = fields;
      t.data.assign(fields.size(), {});
      t.header_line = lineno;
      header = true;
      continue;
    }
    if (fields.size() != t.columns.size())
      throw InputError("row", "expected " + std::to_string(t.columns.size()) + " fields, found " +
                                  std::to_string(fields.size()), path.string(), lineno);
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double v = 0;
      const char* b = fields[c].data();
      auto [p, ec] = std::from_chars(b, b + fields[c].size(), v);
      if (ec != std::errc() || p != b + fields[c].size())
        throw InputError(t.columns[c], "expected a number, found '" + fields[c] + "'", path.string(), lineno);
      t.data[c].push_back(v);
    }
    t.row_lines.push_back(lineno);
  }
  if (!header) throw InputError(path.string(), "empty file: expected a header line");
  return t;
}

}  // namespace roadvib
