// The resolution report: derived figures (wavelength, elements and points per wavelength), the printed
// header and table (Courant numbers for an explicit step only), the coarsest region, and a warning for a
// region below the target, checked on the largest or the mean element as the route asks.
#include <gtest/gtest.h>

#include "roadvib/ground/resolution.hpp"

using namespace roadvib;
using namespace roadvib::ground;

namespace {

ResolutionReport two_regions(double dt) {
  ResolutionReport rep;
  rep.fmax_hz = 25, rep.f_ref_hz = 15, rep.dt_s = dt, rep.elements = "test elements of order 2";
  rep.target_points_per_wavelength = 5;
  RegionResolution fine{fem::Material::from_speeds("fine", 150, 300, 1900, 1e-3, "fine"), 10, 2, 0.5, 1.0, 1.2, 0.3};
  RegionResolution coarse{fem::Material::from_speeds("coarse", 150, 300, 1900, 0, "coarse"), 4, 2, 1.0, 1.5, 2.0, 0.2};
  RegionResolution empty{fem::Material::from_speeds("empty", 150, 300, 1900, 0, "empty"), 0, 1, 0, 0, 0, 0};
  rep.regions = {fine, coarse, empty};
  return rep;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

}  // namespace

TEST(GroundResolution, DerivedFigures) {
  const auto rep = two_regions(0);
  const auto& r = rep.regions[1];
  EXPECT_DOUBLE_EQ(r.wavelength_m(25), 6.0);
  EXPECT_DOUBLE_EQ(r.elements_per_wavelength(25), 4.0);
  EXPECT_DOUBLE_EQ(r.points_per_wavelength(25), 8.0);
  EXPECT_DOUBLE_EQ(r.points_per_wavelength_worst(25), 6.0);
  EXPECT_FALSE(rep.coarse(r));
}

TEST(GroundResolution, PrintedReport) {
  const std::string expl = joined(format_resolution(two_regions(1e-4)));
  EXPECT_EQ(expl.rfind("resolution check at f_max = 25 Hz", 0), 0u) << expl;
  EXPECT_NE(expl.find("Courant"), std::string::npos) << expl;
  EXPECT_NE(expl.find("xi(15Hz)"), std::string::npos) << expl;
  EXPECT_NE(expl.find("coarsest resolution at f_max: coarse, 6.0 points"), std::string::npos) << expl;
  EXPECT_EQ(expl.find("empty"), std::string::npos) << expl;
  EXPECT_EQ(expl.find("TOO COARSE"), std::string::npos) << expl;
  const std::string impl = joined(format_resolution(two_regions(0)));
  EXPECT_EQ(impl.find("Courant"), std::string::npos) << impl;
}

TEST(GroundResolution, WarningsFollowTheCheckedSize) {
  auto rep = two_regions(0);
  rep.target_points_per_wavelength = 7;  // coarse: 8 on the mean size, 6 on the largest
  rep.target_on_largest = false;
  EXPECT_TRUE(resolution_warnings(rep).empty());
  rep.target_on_largest = true;
  const auto w = resolution_warnings(rep);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].rfind("coarse: 6.0 points per shear wavelength at 25 Hz (< 7)", 0), 0u) << w[0];
  EXPECT_NE(joined(format_resolution(rep)).find("TOO COARSE"), std::string::npos);
}
