// CSV with a header line: a writer of numeric tables and a reader that reports file and line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace roadvib {

/// A numeric table: named columns of equal length (SI units in every name).
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> data;  // data[c][row]
  std::vector<int> row_lines;             // source line of each row (read_csv only; empty otherwise)
  int header_line = 0;                    // source line of the header (read_csv only; 0 otherwise)
  std::size_t rows() const { return data.empty() ? 0 : data[0].size(); }
  /// Source line of row r, 0 when unknown.
  int line_of(std::size_t r) const { return r < row_lines.size() ? row_lines[r] : 0; }
  /// Index of a column, or throws InputError naming the file and the missing column.
  std::size_t column(const std::string& name, const std::string& file = {}) const;
  void add_column(std::string name, std::vector<double> values);
};

/// Writes `t` as CSV with full double precision (%.10g). Throws std::runtime_error on I/O failure.
void write_csv(const std::filesystem::path& path, const Table& t);

/// Reads a numeric CSV whose first non-comment line is the header ('#' lines are comments).
/// Errors (wrong field count, not a number) throw InputError with file and line.
Table read_csv(const std::filesystem::path& path);

}  // namespace roadvib
