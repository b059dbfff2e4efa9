// OutputDir: staged writes, commit by rename that replaces the previous run's files (its manifest), clean-up on
// failure, removal of the staging folders of dead runs.
#include "roadvib/common/output_dir.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

#include <algorithm>
#include <fstream>
#include <set>
#include <stdexcept>

#include "roadvib/common/error.hpp"

namespace roadvib {
namespace fs = std::filesystem;

namespace {

bool is_staging_name(const std::string& name) { return name.rfind(".partial-", 0) == 0; }

/// Removes the staging folders (".partial-PID") that runs killed without a chance to clean up (SIGKILL, a
/// crash, a power cut) left in dir: those whose process no longer exists.
void remove_stale_staging(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!is_staging_name(name)) continue;
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + 9, &end, 10);
    if (pid <= 0 || *end != '\0') continue;
    if (::kill(pid_t(pid), 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), ec);
  }
}

/// The files the previous run left in dir: the lines of its manifest that name a path inside dir (relative,
/// without "." or "..", outside any staging folder). No manifest: none.
std::vector<fs::path> previous_run_files(const fs::path& dir) {
  std::vector<fs::path> out;
  std::ifstream in(dir / OutputDir::kManifest);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const fs::path p(line);
    bool inside = !p.empty() && p.is_relative() && !p.has_root_path();
    for (const auto& part : p) {
      const std::string s = part.string();
      inside = inside && !s.empty() && s != "." && s != ".." && !is_staging_name(s);
    }
    if (inside) out.push_back(p);
  }
  return out;
}

/// Whether every folder on the way from dir to dir / p is a real folder (no link leads out of dir).
bool folders_are_real(const fs::path& dir, const fs::path& p) {
  fs::path at = dir;
  for (const auto& part : p.parent_path()) {
    at /= part;
    if (!fs::is_directory(fs::symlink_status(at))) return false;
  }
  return true;
}

/// Every entry under root that is not a folder (files, links), relative to root, sorted.
std::vector<fs::path> files_under(const fs::path& root) {
  std::vector<fs::path> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    if (fs::is_directory(it->symlink_status())) {
      if (is_staging_name(it->path().filename().string())) it.disable_recursion_pending();
      continue;
    }
    out.push_back(it->path().lexically_relative(root));
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Moves `from` to `to`: into place if nothing is there, folder into folder entry by entry, a file over a file.
void move_into(const fs::path& from, const fs::path& to) {
  const auto there = fs::symlink_status(to);
  if (fs::is_directory(fs::symlink_status(from)) && fs::is_directory(there)) {
    for (const auto& e : fs::directory_iterator(from)) move_into(e.path(), to / e.path().filename());
    fs::remove(from);
    return;
  }
  if (!fs::exists(there)) fs::create_directories(to.parent_path());
  fs::rename(from, to);
}

}  // namespace

OutputDir::OutputDir(fs::path dir, Mode mode) : dir_(std::move(dir)), mode_(mode) {
  if (!dir_.has_filename() && dir_.has_relative_path()) dir_ = dir_.parent_path();  // "out/" is "out"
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
  fs::path p = staging_ / name;
  fs::create_directories(p.parent_path());
  return p;
}

void OutputDir::keep(const fs::path& input, const std::string& item) const {
  if (mode_ != Mode::run || input.empty()) return;
  std::error_code ec;
  const fs::path rel = fs::weakly_canonical(input, ec).lexically_relative(fs::weakly_canonical(dir_, ec));
  if (ec || rel.empty() || *rel.begin() == "..") return;
  for (const auto& p : previous_run_files(dir_))
    if (p.lexically_normal() == rel.lexically_normal())
      throw InputError("--out", "'" + dir_.string() + "' holds " + item + " '" + input.string() +
                                    "', a file of the run that last wrote that folder: a run replaces the files of the "
                                    "run before it, so write this run to another folder (or copy the input out first)");
}

void OutputDir::commit() {
  const std::vector<fs::path> fresh = files_under(staging_);
  if (mode_ == Mode::run) {
    const std::vector<fs::path> old = previous_run_files(dir_);
    const std::set<fs::path> old_set(old.begin(), old.end());
    // Before anything moves: every file of this run can come in (a folder or file in its way that no manifest
    // lists stops the commit; nothing foreign is removed or merged over).
    for (const auto& f : fresh) {
      fs::path at;
      for (auto part = f.begin(); part != f.end(); ++part) {
        at /= *part;
        const bool last = std::next(part) == f.end();
        const auto st = fs::symlink_status(dir_ / at);
        if (!fs::exists(st) || old_set.count(at)) continue;
        if (last ? fs::is_directory(st) : !fs::is_directory(st))
          throw std::runtime_error("cannot put '" + (dir_ / f).string() + "' in place: '" + (dir_ / at).string() +
                                   "' is in the way and is not a file of the run that last wrote " + dir_.string());
      }
    }
    // The previous run's files, then the folders they leave empty (deepest first).
    std::set<fs::path> parents;
    std::error_code ec;
    for (const auto& p : old) {
      // A folder now, or behind a link: not the run's file.
      if (!folders_are_real(dir_, p) || fs::is_directory(fs::symlink_status(dir_ / p))) continue;
      fs::remove(dir_ / p, ec);
      for (fs::path q = p.parent_path(); !q.empty(); q = q.parent_path()) parents.insert(q);
    }
    std::vector<fs::path> folders(parents.begin(), parents.end());
    std::sort(folders.begin(), folders.end(), [](const fs::path& a, const fs::path& b) {
      return std::distance(a.begin(), a.end()) > std::distance(b.begin(), b.end());
    });
    for (const auto& q : folders)
      if (fs::is_directory(fs::symlink_status(dir_ / q)) && fs::is_empty(dir_ / q, ec)) fs::remove(dir_ / q, ec);
    std::ofstream m(staging_ / kManifest);
    m << "# roadvib: the files the last run wrote into this folder (the next run into it replaces them)\n";
    for (const auto& f : fresh) m << f.generic_string() << "\n";
    m.close();
    if (!m) throw std::runtime_error("cannot write " + (staging_ / kManifest).string());
  }
  for (const auto& e : fs::directory_iterator(staging_))
    if (e.path().filename() != kManifest) move_into(e.path(), dir_ / e.path().filename());
  if (mode_ == Mode::run) fs::rename(staging_ / kManifest, dir_ / kManifest);  // last: the run is in place
  committed_ = true;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

}  // namespace roadvib
