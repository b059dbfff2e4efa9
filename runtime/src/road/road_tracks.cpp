// make_road: the obstacle with its lateral extent, per-track CSV profiles and roughness on one or two tracks,
// combined into at most four profiles (obstacle or flat beside it, left or right track).
#include "roadvib/road/road_tracks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>

#include <fmt/format.h>

#include "checks.hpp"
#include "rough_track.hpp"
#include "roadvib/common/error.hpp"

namespace roadvib::road {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string metres(double v) { return std::isinf(v) ? (v < 0 ? "-inf" : "+inf") : fmt::format("{:g}", v); }
}  // namespace

Road make_road(const ProfileSpec& spec, double track_spacing_m) {
  Road road;
  // Lateral extent.
  road.y_from_m_ = -kInf;
  road.y_to_m_ = kInf;
  if (spec.y_from_m) roadvib::detail::require_finite(*spec.y_from_m, "y_from_m"), road.y_from_m_ = *spec.y_from_m;
  if (spec.y_to_m) roadvib::detail::require_finite(*spec.y_to_m, "y_to_m"), road.y_to_m_ = *spec.y_to_m;
  if (!(road.y_to_m_ > road.y_from_m_))
    throw InputError("y_to_m", fmt::format("must exceed y_from_m = {:g} m, got {:g} m", road.y_from_m_, road.y_to_m_));
  const bool whole_width = !spec.y_from_m && !spec.y_to_m;

  // The obstacle per track and the flat road beside it.
  ProfilePtr flat = make_flat(), obstacle[2];
  std::string obstacle_text;
  bool csv_two = false;
  std::string csv_file;
  if (spec.kind == "csv") {
    if (spec.csv_path.empty())
      throw InputError("csv_path", "kind csv needs a file (columns x_m,z_m or x_m,z_left_m,z_right_m)");
    CsvTracks t = make_csv_tracks(spec.csv_path);
    obstacle[0] = t.left;
    obstacle[1] = t.right;
    csv_two = t.two_tracks;
    csv_file = t.file;
    obstacle_text = csv_two ? fmt::format("CSV profile {}, two tracks (z_left_m: wheels with y > 0, z_right_m: "
                                          "wheels with y < 0)", t.file)
                            : t.left->describe();
  } else {
    ProfileSpec s = spec;
    s.roughness.reset();
    obstacle[0] = obstacle[1] = spec.kind == "flat" ? flat : make_profile(s);  // flat: the road beside it
    obstacle_text = obstacle[0]->describe();
  }

  // Roughness tracks.
  std::shared_ptr<const detail::RoughTrack> track[2];
  std::string rough_text = "no roughness";
  bool rough_two = false;
  if (spec.roughness) {
    const RoughnessSpec& rs = *spec.roughness;
    detail::validate_roughness(rs);
    std::mt19937_64 rng(rs.seed);
    detail::Waves left = detail::left_track_waves(rs, rng);
    if (rs.tracks == RoughnessTracks::one) {
      track[0] = track[1] = std::make_shared<detail::RoughTrack>(rs, std::move(left), "");
      rough_text = fmt::format("ISO 8608 class {} roughness, one track (the same under every wheel)", rs.iso_class);
    } else {
      roadvib::detail::require_positive(track_spacing_m, "track_spacing_m",
                                        "two roughness tracks need the distance between the tracks, > 0 m");
      rough_two = true;
      const double b = track_spacing_m;
      detail::Waves right = detail::right_track_waves(left, b, rng);
      const std::string coherence =
          fmt::format("isotropic coherence gamma = u K_1(u), u = 2 pi n b, b = {:g} m (Dodds and Robson 1973)", b);
      track[0] = std::make_shared<detail::RoughTrack>(
          rs, std::move(left), fmt::format("; left track (wheels with y > 0) of two, {:g} m apart", b));
      track[1] = std::make_shared<detail::RoughTrack>(
          rs, std::move(right),
          fmt::format("; right track (wheels with y < 0) of two, {:g} m apart: phases phi_i +- acos gamma(n_i), {}",
                      b, coherence));
      rough_text = fmt::format("ISO 8608 class {} roughness on two tracks (left: wheels with y > 0, right: y < 0), {}",
                               rs.iso_class, coherence);
    }
  }

  // Combined profiles; equal components give the same pointer.
  std::vector<std::tuple<const Profile*, const detail::RoughTrack*, ProfilePtr>> made;
  auto combine = [&](const ProfilePtr& base, const std::shared_ptr<const detail::RoughTrack>& t) -> ProfilePtr {
    if (!t) return base;
    for (const auto& [b, r, p] : made)
      if (b == base.get() && r == t.get()) return p;
    made.emplace_back(base.get(), t.get(), detail::add_track(base, t));
    return std::get<2>(made.back());
  };
  for (int side = 0; side < 2; ++side) {
    road.inside_[side] = combine(obstacle[side], track[side]);
    road.beside_[side] = whole_width ? road.inside_[side] : combine(flat, track[side]);
  }
  road.two_tracks_ = road.inside_[0] != road.inside_[1] || road.beside_[0] != road.beside_[1];
  if (rough_two) {
    road.y0_item_ = "roughness_tracks";
    road.y0_why_ = "a wheel at y = 0 m (the vehicle's centre line) is on neither of the two roughness tracks "
                   "(left: y > 0, right: y < 0)";
  } else if (csv_two) {
    road.y0_item_ = "csv_path";
    road.y0_file_ = csv_file;
    road.y0_why_ = "a wheel at y = 0 m (the vehicle's centre line) is on neither track of this two-track profile "
                   "(z_left_m: y > 0, z_right_m: y < 0)";
  }
  for (const auto& p : {road.inside_[0], road.inside_[1], road.beside_[0], road.beside_[1]})
    if (std::find(road.profiles_.begin(), road.profiles_.end(), p) == road.profiles_.end()) road.profiles_.push_back(p);

  const std::string extent =
      whole_width ? std::string("across the whole width")
                  : fmt::format("under wheel centres at y in [{}, {}] m (y to the left), flat beside it",
                                metres(road.y_from_m_), metres(road.y_to_m_));
  // The same road under every wheel: the profile's own description, as for a single wheel track.
  road.description_ = whole_width && !road.two_tracks_ ? road.inside_[0]->describe()
                                                      : fmt::format("{} {}; {}", obstacle_text, extent, rough_text);
  return road;
}

ProfilePtr Road::under_wheel(double y) const {
  if (!std::isfinite(y)) throw InputError("wheel y_m", fmt::format("must be a finite number, got {}", y));
  const bool inside = y >= y_from_m_ && y <= y_to_m_;
  const ProfilePtr* slot = inside ? inside_ : beside_;
  if (y == 0.0) {
    if (slot[0] != slot[1]) throw InputError(y0_item_, y0_why_, y0_file_);
    return slot[0];
  }
  return slot[y > 0 ? 0 : 1];
}

bool Road::same_under_all(std::span<const double> wheel_y_m) const {
  ProfilePtr first;
  for (double y : wheel_y_m) {
    ProfilePtr p = under_wheel(y);
    if (!first) first = p;
    else if (p != first) return false;
  }
  return true;
}

}  // namespace roadvib::road
