// Road profiles from a CSV file: columns x_m,z_m (one profile under every wheel) or x_m,z_left_m,z_right_m
// (one per track); linear interpolation, flat outside the table's ends.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "piecewise_linear.hpp"
#include "roadvib/common/csv.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/road/profiles.hpp"

namespace roadvib::road {

namespace {
constexpr const char* kLayouts =
    "a profile has the track columns z_m (every wheel) or z_left_m (wheels with y > 0) and z_right_m "
    "(wheels with y < 0)";

bool is_track_column(const std::string& c) { return c == "z" || c.rfind("z_", 0) == 0; }

// The z column `name` against x: finite values (x strictly increasing is checked once, by the caller).
ProfilePtr track_profile(const Table& t, const std::vector<double>& xs, const std::string& name,
                         const std::string& file, const std::string& description) {
  const auto& zs = t.data[t.column(name, file)];
  for (std::size_t r = 0; r < zs.size(); ++r)
    if (!std::isfinite(zs[r])) throw InputError(name, "must be finite", file, t.line_of(r));
  return std::make_shared<detail::PiecewiseLinear>(xs, zs, description);
}
}  // namespace

CsvTracks make_csv_tracks(const std::filesystem::path& path) {
  const std::string file = path.string();
  const Table t = read_csv(path);  // throws InputError with file and line on malformed rows
  std::vector<std::string> tracks;
  for (const auto& c : t.columns)
    if (is_track_column(c)) tracks.push_back(c);
  auto has = [&](const char* c) { return std::find(tracks.begin(), tracks.end(), c) != tracks.end(); };
  std::string found;
  for (const auto& c : tracks)
    if (c == "z_m" || c == "z_left_m" || c == "z_right_m") found += (found.empty() ? "" : ", ") + c;
  found = found.empty() ? "no track column" : "its track columns: " + found;
  for (const auto& c : tracks)
    if (c != "z_m" && c != "z_left_m" && c != "z_right_m")
      throw InputError(c, fmt::format("not a track of this road ({}; {})", kLayouts, found), file, t.header_line);
  const bool two = has("z_left_m") || has("z_right_m");
  if (two && has("z_m"))
    throw InputError("z_m", fmt::format("z_m together with z_left_m/z_right_m: give one layout ({})", kLayouts),
                     file, t.header_line);
  if (!two && !has("z_m"))
    throw InputError("z_m", fmt::format("missing column ({}; {})", kLayouts, found), file, t.header_line);
  for (const char* c : {"z_left_m", "z_right_m"})
    if (two && !has(c))
      throw InputError(c, fmt::format("missing column: a two-track profile needs z_left_m and z_right_m ({})",
                                      found),
                       file, t.header_line);

  const auto& xs = t.data[t.column("x_m", file)];
  auto line_of = [&](std::size_t r) { return t.line_of(r); };
  if (xs.size() < 2)
    throw InputError("x_m", fmt::format("a profile needs at least 2 rows, found {}", xs.size()), file);
  for (std::size_t r = 0; r < xs.size(); ++r) {
    if (!std::isfinite(xs[r])) throw InputError("x_m", "must be finite", file, line_of(r));
    if (r > 0 && !(xs[r] > xs[r - 1]))
      throw InputError("x_m",
                       fmt::format("must be strictly increasing: {} follows {} (line {})", xs[r], xs[r - 1],
                                   line_of(r - 1)),
                       file, line_of(r));
  }
  const std::string range = fmt::format("{} points, x {} .. {} m, linear interpolation, flat outside", xs.size(),
                                        xs.front(), xs.back());
  CsvTracks out;
  out.file = file;
  out.header_line = t.header_line;
  if (!two) {
    out.left = out.right = track_profile(t, xs, "z_m", file, fmt::format("CSV profile {}: {}", file, range));
    return out;
  }
  out.two_tracks = true;
  out.left = track_profile(t, xs, "z_left_m", file,
                           fmt::format("CSV profile {}, column z_left_m (wheels with y > 0): {}", file, range));
  out.right = track_profile(t, xs, "z_right_m", file,
                            fmt::format("CSV profile {}, column z_right_m (wheels with y < 0): {}", file, range));
  return out;
}

ProfilePtr make_csv_profile(const std::filesystem::path& path) {
  CsvTracks t = make_csv_tracks(path);
  if (t.two_tracks)
    throw InputError("z_m",
                     "this file has two tracks (z_left_m, z_right_m): one profile under every wheel needs the "
                     "column z_m",
                     t.file, t.header_line);
  return t.left;
}

}  // namespace roadvib::road
