// The range in which the tyre-road contact models hold, checked against a run (see tyre_model.hpp).
//
// All three models are quasi-static: a radial spring and damper to an effective road (the road itself, the
// rigid disc's envelope, the tandem cams' effective plane), without the tyre's inertia or belt dynamics. The
// enveloping models' effective road inputs were derived from tyres rolling slowly over obstacles (Schmeitz,
// PhD thesis TU Delft 2004, chapters 3 and 4; Pacejka, Tire and Vehicle Dynamics, 3rd ed., 10.1) and are used
// in vehicle dynamics for road speeds; the assumption made here is that they hold up to about 100 km/h, for
// obstacles small beside the wheel (a height of at most half the unloaded radius: the envelope of a wheel
// over a step higher than its radius is a wall, and the linear radial spring holds for small deflections
// only). The point follower has no enveloping at all: a step or wall (a slope steeper than 1) reaches it
// as a jump of its force that a real tyre spreads over its contact length. The integration must resolve
// the time the wheel takes to cross the road's shortest feature (the point follower's: the shortest segment
// between kinks of the profile; the enveloping models': the contact length).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "roadvib/tyre/tyre_model.hpp"

namespace roadvib::tyre {

namespace {

/// The height range and the steepest slope (over 1 mm) of the road along [x0, x1], with where it is.
struct RoadExtent {
  double lo = 0, hi = 0, steepest = 0, x_steepest = 0;
};

RoadExtent extent(const road::Profile& p, double x0, double x1) {
  constexpr double ds = 1e-3;
  const long n = std::min(10'000'000L, static_cast<long>(std::ceil((x1 - x0) / ds)) + 1);
  const double step = n > 1 ? (x1 - x0) / double(n - 1) : ds;
  RoadExtent e;
  double prev = p.height_m(x0);
  e.lo = e.hi = prev;
  for (long i = 1; i < n; ++i) {
    const double x = x0 + double(i) * step, h = p.height_m(x);
    e.lo = std::min(e.lo, h), e.hi = std::max(e.hi, h);
    const double slope = std::abs(h - prev) / step;
    if (slope > e.steepest) e.steepest = slope, e.x_steepest = x;
    prev = h;
  }
  return e;
}

}  // namespace

std::vector<std::string> validity_warnings(const std::string& kind, const TyreParams& p, const road::Profile& road,
                                           const RunConditions& run) {
  std::vector<std::string> w;
  const double kmh = 3.6 * run.speed_m_s;
  if (kmh > kQuasiStaticSpeedLimit_kmh)
    w.push_back(fmt::format("{:g} km/h is beyond the tyre models' range (quasi-static radial spring and damper, no belt "
                            "dynamics: assumed to hold up to about {:.0f} km/h): the contact forces are not reliable",
                            kmh, kQuasiStaticSpeedLimit_kmh));
  const RoadExtent e = extent(road, run.x_min_m, run.x_max_m);
  const double height = e.hi - e.lo;
  if (height > kObstacleHeightLimit * p.R0_m)
    w.push_back(fmt::format("the road rises or falls {:.3g} m along the wheel path, {:.2g} times the tyre's unloaded "
                            "radius {:g} m: beyond the tyre models' small obstacles (at most {:g} times the radius; "
                            "higher, the wheel meets a wall and the linear tyre spring bottoms out)",
                            height, height / p.R0_m, p.R0_m, kObstacleHeightLimit));
  if (kind == "point" && e.steepest > kPointFollowerSlopeLimit)
    w.push_back(fmt::format("the road has a step (a slope of {:.3g} at x = {:.3f} m): the point follower has no "
                            "enveloping and meets it as a jump of its force, which a real tyre spreads over its "
                            "contact length; use the disc or cam tyre (--tyre disc|cam)",
                            e.steepest, e.x_steepest));
  // The road's shortest feature the model sees, and the travel per integration step and per output sample.
  double feature = p.contact_length_m;
  if (kind == "point") {
    auto kinks = road.kinks_m();
    kinks.erase(std::remove_if(kinks.begin(), kinks.end(), [&](double x) { return x < run.x_min_m || x > run.x_max_m; }),
                kinks.end());
    for (std::size_t i = 1; i < kinks.size(); ++i)
      if (kinks[i] - kinks[i - 1] > 1e-9) feature = std::min(feature, kinks[i] - kinks[i - 1]);
  }
  const double per_step = run.speed_m_s * run.dt_s, per_sample = run.speed_m_s * run.output_dt_s;
  if (per_step > 0.25 * feature)
    w.push_back(fmt::format("the wheel moves {:.3g} mm per integration step, more than a quarter of the road's shortest "
                            "feature the {} tyre sees ({:.3g} mm): the contact force is not resolved in time; give a "
                            "smaller --dt-s",
                            1e3 * per_step, kind, 1e3 * feature));
  else if (per_sample > 0.5 * feature)
    w.push_back(fmt::format("the force history is sampled every {:.3g} mm of travel, more than half the road's shortest "
                            "feature the {} tyre sees ({:.3g} mm): its peaks are not resolved in contact_forces.csv; "
                            "give a smaller --output-dt-s",
                            1e3 * per_sample, kind, 1e3 * feature));
  return w;
}

}  // namespace roadvib::tyre
