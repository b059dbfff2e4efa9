// OutputDir: staged writes, atomic-ish commit by rename, clean-up on failure, removal of the staging folders of
// dead runs.
#include "roadvib/common/output_dir.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

#include <algorithm>
#include <fstream>

#include "roadvib/common/error.hpp"

namespace roadvib {
namespace fs = std::filesystem;

namespace {
/// Removes the staging folders (".partial-PID") that runs killed without a chance to clean up (SIGKILL, a
/// crash, a power cut) left in dir: those whose process no longer exists.
void remove_stale_staging(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(".partial-", 0) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + 9, &end, 10);
    if (pid <= 0 || *end != '\0') continue;
    if (::kill(pid_t(pid), 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), ec);
  }
}
}  // namespace

OutputDir::OutputDir(fs::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (!fs::exists(dir_, ec)) {
    fs::create_directories(dir_, ec);
    if (ec) throw InputError("--out", "cannot create output directory '" + dir_.string() + "': " + ec.message());
    created_dir_ = true;
  } else if (!fs::is_directory(dir_, ec)) {
    throw InputError("--out", "'" + dir_.string() + "' exists and is not a directory");
  }
  remove_stale_staging(dir_);
  staging_ = dir_ / (".partial-" + std::to_string(::getpid()));
  fs::create_directories(staging_, ec);
  if (ec) throw InputError("--out", "cannot write into output directory '" + dir_.string() + "': " + ec.message());
  std::ofstream probe(staging_ / ".probe");
  if (!probe) {
    fs::remove_all(staging_, ec);
    if (created_dir_) fs::remove_all(dir_, ec);
    throw InputError("--out", "output directory '" + dir_.string() + "' is not writable");
  }
  probe.close();
  fs::remove(staging_ / ".probe", ec);
}

OutputDir::~OutputDir() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!committed_ && created_dir_) fs::remove_all(dir_, ec);
}

fs::path OutputDir::file(const std::string& name) {
  if (std::find(names_.begin(), names_.end(), name) == names_.end()) names_.push_back(name);
  fs::path p = staging_ / name;
  fs::create_directories(p.parent_path());
  return p;
}

void OutputDir::commit() {
  for (const auto& n : names_) {
    fs::path from = staging_ / n, to = dir_ / n;
    if (!fs::exists(from)) continue;
    fs::create_directories(to.parent_path());
    if (fs::is_directory(from) && fs::exists(to)) fs::remove_all(to);  // a stage's folder replaces the old one
    fs::rename(from, to);
  }
  committed_ = true;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

}  // namespace roadvib
