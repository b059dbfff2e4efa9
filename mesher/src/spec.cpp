// GroundMeshSpec: derived defaults (refined regions, receiver points) and validation of the inputs.
// Every rejection is an InputError naming the offending item.
#include <cmath>
#include <numeric>
#include <set>

#include <fmt/format.h>

#include "roadvib/common/error.hpp"
#include "roadvib/mesh/ground_mesh.hpp"

namespace roadvib::mesh {

double GroundMeshSpec::road_thickness_m() const {
  return std::accumulate(road_layer_thickness_m.begin(), road_layer_thickness_m.end(), 0.0);
}

namespace {

constexpr double kTol = 1e-9;  // geometric tolerance for "on the surface" tests [m]

double norm(const Vec3& p) { return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]); }

void positive(double v, const std::string& item) {
  require(std::isfinite(v) && v > 0, item, fmt::format("must be > 0 (got {})", v));
}

std::string receiver_name(double d) {
  if (std::abs(d - std::round(d)) < 1e-9) return fmt::format("d{}m", static_cast<long>(std::round(d)));
  return fmt::format("d{:g}m", d);
}

}  // namespace

GroundMeshSpec resolved(const GroundMeshSpec& in) {
  GroundMeshSpec s = in;
  positive(s.radius_m, "mesh.radius_m");
  positive(s.shell_thickness_m, "mesh.shell_thickness_m");
  require(s.shell_thickness_m < 0.5 * s.radius_m, "mesh.shell_thickness_m", "must be below half the radius");
  require(s.shell_layers >= 1, "mesh.shell_layers", "must be >= 1");
  positive(s.interior_size_m, "mesh.interior_size_m");
  positive(s.grading, "mesh.grading");
  positive(s.facet_distance_m, "mesh.facet_distance_m");
  positive(s.cell_size_factor, "mesh.cell_size_factor");
  require(s.optimise_time_limit_s >= 0, "mesh.optimise_time_limit_s", "must be >= 0 (0: no limit)");
  positive(s.facet_size_factor, "mesh.facet_size_factor");
  positive(s.refined_size_m, "mesh.refined_size_m");
  positive(s.refined_depth_m, "mesh.refined_depth_m");
  require(s.min_dihedral_target_deg >= 0 && s.min_dihedral_target_deg < 30, "mesh.min_dihedral_target_deg",
          "must be in [0, 30) degrees");
  require(s.order == 1 || s.order == 2, "mesh.order", "must be 1 (tet4, wedge6) or 2 (tet10, wedge15)");
  const double ri = s.radius_m - s.shell_thickness_m;

  double prev = 0;
  for (std::size_t k = 0; k < s.layer_depths_m.size(); ++k) {
    const std::string item = fmt::format("mesh.layer_depths_m[{}]", k);
    require(std::isfinite(s.layer_depths_m[k]) && s.layer_depths_m[k] > prev, item,
            fmt::format("layer depths must be positive and increasing (got {} after {})", s.layer_depths_m[k], prev));
    require(s.layer_depths_m[k] < ri, item, fmt::format("deeper than the interior radius {} m", ri));
    prev = s.layer_depths_m[k];
  }
  if (s.soil_layer_names.size() != s.layer_depths_m.size() + 1) {
    // Names follow the number of layers unless given one per layer.
    require(in.soil_layer_names == GroundMeshSpec{}.soil_layer_names, "mesh.soil_layer_names",
            fmt::format("needs {} names (one per layer, half-space included)", s.layer_depths_m.size() + 1));
    s.soil_layer_names.clear();
    for (std::size_t k = 0; k < s.layer_depths_m.size(); ++k) s.soil_layer_names.push_back(fmt::format("soil_layer_{}", k + 1));
    s.soil_layer_names.push_back("soil_halfspace");
  }

  const double zt = s.road ? s.road_thickness_m() : 0.0;
  if (s.road) {
    positive(s.road_width_m, "mesh.road_width_m");
    positive(s.road_length_m, "mesh.road_length_m");
    positive(s.road_size_m, "mesh.road_size_m");
    positive(s.road_layer_max_size_m, "mesh.road_layer_max_size_m");
    require(!s.road_layer_thickness_m.empty(), "mesh.road_layer_thickness_m", "needs at least one layer");
    for (std::size_t k = 0; k < s.road_layer_thickness_m.size(); ++k)
      positive(s.road_layer_thickness_m[k], fmt::format("mesh.road_layer_thickness_m[{}]", k));
    if (s.road_layer_names.size() != s.road_layer_thickness_m.size()) {
      require(in.road_layer_names == GroundMeshSpec{}.road_layer_names, "mesh.road_layer_names",
              fmt::format("needs {} names (one per road layer)", s.road_layer_thickness_m.size()));
      s.road_layer_names.clear();
      for (std::size_t k = 0; k < s.road_layer_thickness_m.size(); ++k) s.road_layer_names.push_back(fmt::format("road_layer_{}", k + 1));
    }
    // The road footprint must lie on the interior's surface disc (inside the shell).
    const double hx = 0.5 * s.road_length_m;
    const double ymax = std::max(std::abs(s.road_y_min_m()), std::abs(s.road_y_max_m()));
    require(std::hypot(hx, ymax) < ri, "mesh.road_length_m",
            fmt::format("the road ({} m x {} m, corners up to {:.3f} m from the centre) is longer than the model: it "
                        "must lie inside the interior disc of radius {} m (radius - shell thickness)",
                        s.road_length_m, s.road_width_m, std::hypot(hx, ymax), ri));
  }

  // Requested points.
  auto top_at = [&](double y) {
    return s.road && y >= s.road_y_min_m() - kTol && y <= s.road_y_max_m() + kTol ? zt : 0.0;
  };
  if (s.default_points) {
    positive(s.receiver_spacing_m, "mesh.receiver_spacing_m");
    require(s.receiver_max_distance_m >= 0, "mesh.receiver_max_distance_m", "must be >= 0");
    std::vector<RequestedPoint> pts{{"load", {0.0, 0.0, top_at(0.0)}}};
    const long n = static_cast<long>(std::floor(s.receiver_max_distance_m / s.receiver_spacing_m + 1e-9));
    for (long k = 0; k <= n; ++k) {
      const double d = static_cast<double>(k) * s.receiver_spacing_m;
      pts.push_back({receiver_name(d), {0.0, -d, top_at(-d)}});
    }
    pts.insert(pts.end(), s.points.begin(), s.points.end());
    s.points = std::move(pts);
    s.default_points = false;
  }
  std::set<std::string> names;
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const auto& p = s.points[k];
    const std::string item = fmt::format("mesh.points[{}] '{}'", k, p.name);
    require(!p.name.empty(), item, "needs a name");
    require(names.insert(p.name).second, item, "duplicate point name");
    const bool in_road_plan = s.road && std::abs(p.position_m[0]) <= 0.5 * s.road_length_m + kTol &&
                              p.position_m[1] >= s.road_y_min_m() - kTol && p.position_m[1] <= s.road_y_max_m() + kTol;
    if (in_road_plan && p.position_m[2] > kTol) {
      require(std::abs(p.position_m[2] - zt) < kTol, item,
              fmt::format("above the road footprint a requested point must be on the road top z = {} m", zt));
    } else {
      require(p.position_m[2] <= kTol, item, "is above the ground surface (outside the hemisphere)");
      require(norm(p.position_m) < ri - kTol, item,
              fmt::format("is outside the hemisphere's interior (|P| = {:.3f} m, interior radius {} m)", norm(p.position_m), ri));
    }
  }

  // Refined regions.
  if (s.default_refined_regions) {
    std::vector<SizedBox> boxes;
    if (s.road)
      boxes.push_back({"road_zone", {-0.5 * s.road_length_m, s.road_y_min_m(), -s.refined_depth_m},
                       {0.5 * s.road_length_m, s.road_y_max_m(), 0.0}, s.refined_size_m});
    if (s.receiver_max_distance_m > 0)
      boxes.push_back({"receiver_line", {-1.0, -(s.receiver_max_distance_m + 0.5), -s.refined_depth_m},
                       {1.0, 0.0, 0.0}, s.refined_size_m});
    boxes.insert(boxes.end(), s.refined_regions.begin(), s.refined_regions.end());
    s.refined_regions = std::move(boxes);
    s.default_refined_regions = false;
  }
  for (std::size_t k = 0; k < s.refined_regions.size(); ++k) {
    const auto& b = s.refined_regions[k];
    const std::string item = fmt::format("mesh.refined[{}] '{}'", k, b.name);
    positive(b.size_m, item + ".size_m");
    for (int j = 0; j < 3; ++j)
      require(b.min_m[static_cast<std::size_t>(j)] <= b.max_m[static_cast<std::size_t>(j)], item, "min_m must be <= max_m");
    require(b.max_m[2] <= kTol, item, "is above the ground surface (outside the hemisphere)");
    for (int c = 0; c < 8; ++c) {
      const Vec3 p{c & 1 ? b.max_m[0] : b.min_m[0], c & 2 ? b.max_m[1] : b.min_m[1], c & 4 ? b.max_m[2] : b.min_m[2]};
      require(norm(p) <= ri + kTol, item,
              fmt::format("corner ({}, {}, {}) is outside the hemisphere's interior (radius {} m)", p[0], p[1], p[2], ri));
    }
  }
  return s;
}

}  // namespace roadvib::mesh
