// The Green's functions' cache: entry names from the key's hash, the default folder, lookups.
#include "roadvib/green/green_cache.hpp"

#include <cstdint>
#include <cstdlib>
#include <fmt/format.h>

#include "roadvib/common/error.hpp"
#include "roadvib/common/text_key.hpp"
#include "roadvib/green/green_store.hpp"

namespace roadvib::green {

namespace fs = std::filesystem;

std::string key_hash(const std::string& text) { return text_hash(text); }

fs::path default_cache_dir() {
  if (const char* d = std::getenv("ROADVIB_GREEN_CACHE"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return fs::path(d) / "roadvib" / "green";
  if (const char* d = std::getenv("HOME"); d && *d) return fs::path(d) / ".cache" / "roadvib" / "green";
  return fs::temp_directory_path() / "roadvib-green-cache";
}

fs::path cache_entry(const fs::path& dir, const std::string& hash) { return dir / ("green-" + hash + ".h5"); }

CacheLookup look_up(const fs::path& dir, const std::string& key_text, double x_max_m, double duration_s) {
  CacheLookup out;
  const std::string hash = key_hash(key_text);
  out.file = cache_entry(dir, hash);
  std::error_code ec;
  if (!fs::exists(out.file, ec)) return out;
  try {
    out.header = read_track_green_header(out.file);
  } catch (const InputError& e) {
    out.state = CacheLookup::State::refused;
    out.reason = e.what();
    return out;
  }
  const TrackGreen& h = out.header;
  if (key_hash(h.key_text) != h.key_hash) {
    out.state = CacheLookup::State::refused;
    out.reason = fmt::format("its stored hash {} is not that of its own key ({}): a damaged or edited file", h.key_hash,
                             key_hash(h.key_text));
  } else if (h.key_hash != hash || h.key_text != key_text) {
    out.state = CacheLookup::State::refused;
    out.reason = fmt::format("it holds the Green's functions of another ground or track (hash {}, this run's {}; first "
                             "difference: {})",
                             h.key_hash, hash, first_difference(h.key_text, key_text));
  } else if (h.x_max_m < x_max_m - 1e-9 || h.duration_s < duration_s - 1e-9) {
    out.state = CacheLookup::State::too_small;
    out.reason = fmt::format("it reaches x = {:g} m over {:g} s, this run needs {:g} m over {:g} s", h.x_max_m,
                             h.duration_s, x_max_m, duration_s);
  } else {
    out.state = CacheLookup::State::hit;
  }
  return out;
}

}  // namespace roadvib::green
