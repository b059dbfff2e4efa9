// The cache of Green's functions: one HDF5 file per ground and wheel track (green/green_store.hpp), named by
// the hash of the canonical text of everything its functions depend on (soil, road, resolution, box,
// receivers, track, pulse, roadvib version), in a folder outside run directories, so that every run with the
// same ground reuses them. The default folder is $ROADVIB_GREEN_CACHE, else $XDG_CACHE_HOME/roadvib/green,
// else $HOME/.cache/roadvib/green.
#pragma once

#include <filesystem>
#include <string>

#include "roadvib/green/track_green.hpp"

namespace roadvib::green {

/// The entry's hash of `text` (roadvib::text_hash: 16 hex digits of its FNV-1a 64-bit hash).
std::string key_hash(const std::string& text);

/// The default cache folder (see the file comment).
std::filesystem::path default_cache_dir();

/// dir / "green-HASH.h5".
std::filesystem::path cache_entry(const std::filesystem::path& dir, const std::string& hash);

struct CacheLookup {
  enum class State { missing, hit, too_small, refused } state = State::missing;
  std::filesystem::path file;
  TrackGreen header;   ///< the entry's attributes and grids (hit, too_small)
  std::string reason;  ///< too_small, refused: why it is not used
};

/// Looks up the entry of `key_text` in `dir`: hit when it exists, its stored key and hash are key_text's and
/// it reaches x_max_m and duration_s; too_small when it is shorter or narrower; refused when the file named
/// by the hash holds another key or a hash that does not match its own key (a foreign or stale file), or
/// cannot be read.
CacheLookup look_up(const std::filesystem::path& dir, const std::string& key_text, double x_max_m, double duration_s);

}  // namespace roadvib::green
