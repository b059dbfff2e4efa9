// The ground stage's checkpoints: folder, run identities, removal (see the header).
#include "ground_checkpoint.hpp"
#include "process_ranks.hpp"

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <iterator>

#include "roadvib/common/error.hpp"
#include "roadvib/common/text_key.hpp"
#include "roadvib/sem/ground_run.hpp"

namespace roadvib::stages {

namespace fs = std::filesystem;

namespace {

bool has_checkpoint(const fs::path& dir, const std::string& prefix = {}) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const auto name = e.path().filename().string();
    if (e.path().extension() == ".ckpt" && name.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

}  // namespace

fs::path checkpoint_folder(const GroundCase& c) {
  require(std::isfinite(c.checkpoint_every) && c.checkpoint_every >= 0, "--checkpoint-every-s",
          fmt::format("expected wall-clock seconds between checkpoints, >= 0 (0: none), got {:g}", c.checkpoint_every));
  std::error_code ec;
  if (!c.resume.empty()) {
    const fs::path dir = c.resume;
    if (!fs::exists(dir, ec))
      throw InputError("--resume", fmt::format("no checkpoint folder '{}' (a run with --checkpoint-every-s S keeps its "
                                               "checkpoints in OUT.checkpoint)", c.resume));
    if (!fs::is_directory(dir, ec))
      throw InputError("--resume", fmt::format("'{}' is not a folder: give the checkpoint folder (OUT.checkpoint)", c.resume));
    if (!has_checkpoint(dir))
      throw InputError("--resume", fmt::format("the folder '{}' holds no checkpoint (*.ckpt)", c.resume));
    return dir;
  }
  if (c.checkpoint_every <= 0) return {};
  if (!c.checkpoint_dir.empty()) return c.checkpoint_dir;
  fs::path out = fs::path(c.out).lexically_normal();
  if (!out.has_filename()) out = out.parent_path();  // "results/g/" -> "results/g"
  out += ".checkpoint";
  return out;
}

sem::CheckpointPolicy direct_checkpoint(const GroundCase& c, const fs::path& folder) {
  sem::CheckpointPolicy p;
  if (folder.empty()) return p;
  // The run's identity: every option that changes its results (paths and checkpoint options aside), and the
  // force file's bytes.
  GroundCase k = c;
  k.out.clear(), k.forces.clear(), k.mesh.clear(), k.green_cache.clear();
  k.checkpoint_every = 0, k.resume.clear(), k.checkpoint_dir.clear();
  std::ifstream in(c.forces, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  p.key = fmt::format("format = roadvib-ground-checkpoint-1\nroadvib = {}\nforces_fnv1a = {}\n", ROADVIB_VERSION,
                      text_hash(bytes)) +
          resolved_case_toml("ground_response", "ground", ground_schema, k);
  // A run split over N processes: one file per rank, of a run that only N ranks resume.
  const int ranks = ground_ranks();
  if (ranks > 1) p.key += fmt::format("ranks = {}\n", ranks);
  p.file = folder / ("ground-" + text_hash(p.key) + (ranks > 1 ? fmt::format(".rank{}of{}", ground_rank(), ranks) : "") +
                     ".ckpt");
  p.every_s = c.checkpoint_every;
  p.resume = !c.resume.empty();
  std::error_code ec;
  if (p.resume && c.resume_strict && !fs::exists(p.file, ec)) {
    for (const auto& e : fs::directory_iterator(folder, ec)) {
      const auto name = e.path().filename().string();
      if (name.rfind("ground-", 0) != 0 || e.path().extension() != ".ckpt") continue;
      const std::string other = sem::read_checkpoint_key(e.path(), "--resume");  // a damaged one: its InputError
      throw InputError("--resume", fmt::format("{} holds no checkpoint of this run: {} is of another (its case differs: "
                                               "{}); resume with the command that made it",
                                               folder.string(), e.path().filename().string(), first_difference(other, p.key)));
    }
  }
  return p;
}

sem::CheckpointPolicy track_checkpoint(const GroundCase& c, const fs::path& folder, const std::string& key,
                                       const std::string& length) {
  sem::CheckpointPolicy p;
  if (folder.empty()) return p;
  p.key = key + length;
  p.file = folder / ("green-" + text_hash(p.key) + ".ckpt");
  p.every_s = c.checkpoint_every;
  p.resume = !c.resume.empty();
  return p;
}

void finish_checkpoint(const sem::CheckpointPolicy& policy) {
  if (!policy.enabled()) return;
  sem::remove_checkpoint(policy);
  std::error_code ec;
  fs::remove(policy.file.parent_path(), ec);  // only when empty
}

}  // namespace roadvib::stages
