// The memory estimate of a spectral-element box run (box_memory.hpp) against the peak resident size the run
// then reaches: within 30 %. One test in its own program, so that the peak is this run's alone.
#include <gtest/gtest.h>

#include <sstream>

#include "roadvib/sem/point_load_box.hpp"

using namespace roadvib;
using namespace roadvib::sem;

TEST(BoxMemory, EstimateWithinThirtyPercentOfThePeak) {
  PointLoadBoxCase c;
  c.layers = {{1.5, fem::Material::from_speeds("top", 130, 260, 1800, 0, "top")},
              {0, fem::Material::from_speeds("half-space", 250, 500, 1900, 0, "half-space")}};
  c.size_m = 2.0, c.duration_s = 0.02, c.progress = false;  // ~1.5 M DOF; a few steps are enough to allocate all
  std::ostringstream log;
  const auto r = run_point_load_box(c, log);
  const double est = r.memory_estimate.total_mb(), peak = r.peak_rss_mb;
  std::printf("%zu DOF: estimate %.0f MB, peak %.0f MB (%+.1f %%)\n", r.n_dofs, est, peak, 100 * (est / peak - 1));
  ASSERT_GT(r.n_dofs, 500000u);
  EXPECT_NEAR(est / peak, 1.0, 0.3);
}
