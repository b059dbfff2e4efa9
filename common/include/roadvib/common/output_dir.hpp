// An output directory that never holds half-written results: files are written into a hidden staging
// folder inside it and moved into place only by commit(); if the run fails (exception, early return)
// the staging folder is removed, and so is the output directory if this run created it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace roadvib {

class OutputDir {
 public:
  /// Creates (or reuses) dir and a staging folder in it (first removing the staging folders of runs whose
  /// process no longer exists). Throws InputError("--out", ...) if the
  /// directory cannot be created or written.
  explicit OutputDir(std::filesystem::path dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Path where a file named `name` must be written now (inside the staging folder).
  std::filesystem::path file(const std::string& name);
  /// Moves every staged file into the output directory (replacing older ones).
  void commit();
  const std::filesystem::path& dir() const { return dir_; }
  /// Final path of `name` once committed.
  std::filesystem::path final_path(const std::string& name) const { return dir_ / name; }

 private:
  std::filesystem::path dir_, staging_;
  std::vector<std::string> names_;
  bool created_dir_ = false, committed_ = false;
};

}  // namespace roadvib
