// An output directory that never holds half-written results and, once a run is done, holds what that run
// wrote and nothing of the run before it: files are written into a hidden staging folder inside it
// (.partial-PID) and moved into place only by commit(), which first removes the files the previous run left
// there (listed in that run's manifest, .roadvib-run) and then leaves this run's manifest. Nothing that no
// manifest lists is removed: in a folder roadvib did not write, the folder's own files stay beside the run's.
// If the run fails (exception, early return) the staging folder is removed, and so is the output directory if
// this run created it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace roadvib {

class OutputDir {
 public:
  /// What the folder is: a run's own output (commit() replaces the previous run's files, listed in its
  /// manifest), or a folder other writers share (generated code: commit() adds and replaces this run's files
  /// only, and leaves no manifest).
  enum class Mode { run, shared };
  /// The manifest in a run's output directory: every file the run wrote there, one relative path per line.
  static constexpr const char* kManifest = ".roadvib-run";

  /// Creates (or reuses) dir and a staging folder in it (first removing the staging folders of runs whose
  /// process no longer exists). Throws InputError("--out", ...) if the
  /// directory cannot be created or written.
  explicit OutputDir(std::filesystem::path dir, Mode mode = Mode::run);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Path where a file named `name` must be written now (inside the staging folder).
  std::filesystem::path file(const std::string& name);
  /// Refuses an input of this run that the commit would remove, a file the previous run left in the folder
  /// (a stage run on its own output's files): InputError("--out", ...) naming the input as `item` does.
  void keep(const std::filesystem::path& input, const std::string& item) const;
  /// Moves every staged file into the output directory. Mode::run: the previous run's files go first (with
  /// the folders they leave empty), then this run's files and its manifest come in. A file in the way that
  /// no manifest lists (a folder where this run writes a file) stops the commit before anything moves.
  void commit();
  const std::filesystem::path& dir() const { return dir_; }
  /// The staging folder (inside dir()) where the files are written until commit().
  const std::filesystem::path& staging() const { return staging_; }
  /// Final path of `name` once committed.
  std::filesystem::path final_path(const std::string& name) const { return dir_ / name; }

 private:
  std::filesystem::path dir_, staging_;
  Mode mode_;
  bool created_dir_ = false, committed_ = false;
};

}  // namespace roadvib
