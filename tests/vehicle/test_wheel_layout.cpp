// Wheels of the vehicle step: a planar model's tyre unfolded into two wheels at -+track/2 with half its
// force each (every sample of contact_forces.csv), the per-axle columns as the sums over the axle's wheels,
// the wheel numbering, and the track width's checks.
#include <gtest/gtest.h>

#include "roadvib/common/error.hpp"
#include "roadvib/vehicle/vehicle_run.hpp"
#include "vehicle_test_util.hpp"

using namespace roadvib;

TEST(WheelLayout, PlanarTruckTyresAreTwoWheelsEach) {
  auto model = models::make_model("truck_2d");
  const auto L = vehicle::wheel_layout(*model, 2.4);
  ASSERT_TRUE(L.planar);
  ASSERT_EQ(L.n_axles, 2);
  ASSERT_EQ(L.wheels.size(), 4u);
  const double y[4] = {1.2, -1.2, 1.2, -1.2};
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(L.wheels[j].axle, j / 2);
    EXPECT_EQ(L.wheels[j].tyre, j / 2);
    EXPECT_DOUBLE_EQ(L.wheels[j].y_m, y[j]);
    EXPECT_DOUBLE_EQ(L.wheels[j].share, 0.5);
  }
  // Front axle first: the design x of tyre 1 is ahead of tyre 2 by the wheelbase.
  EXPECT_NEAR(L.tyre_x_m[0] - L.tyre_x_m[1], test::param(*model, "wheelbase_m"), 1e-12);
}

TEST(WheelLayout, TrackWidthMustBePositive) {
  auto model = models::make_model("truck_2d");
  for (double bad : {0.0, -1.0, std::nan("")})
    EXPECT_THROW(
        {
          try {
            (void)vehicle::wheel_layout(*model, bad);
          } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("--track-width-m"), std::string::npos) << e.what();
            throw;
          }
        },
        InputError);
}

TEST(WheelColumns, PlanarWheelsCarryHalfTheAxleForceAtEverySample) {
  vehicle::VehicleCase c;
  c.tyre = "disc";
  c.progress = false;
  c.track_width_m = 1.8;
  auto s = test::prepare(c);
  const auto r = vehicle::run_vehicle(*s.pv.system, s.pv.run);
  const auto& t = r.contact;
  ASSERT_EQ(r.static_wheel_N.size(), 4u);
  for (int j = 1; j <= 4; ++j) {
    const int a = (j + 1) / 2;
    const auto& Fw = t.data[t.column("F_wheel" + std::to_string(j) + "_N")];
    const auto& Fdw = t.data[t.column("F_dynamic_wheel" + std::to_string(j) + "_N")];
    const auto& Fsw = t.data[t.column("F_static_wheel" + std::to_string(j) + "_N")];
    const auto& Fxw = t.data[t.column("Fx_wheel" + std::to_string(j) + "_N")];
    const auto& yw = t.data[t.column("y_wheel" + std::to_string(j) + "_m")];
    const auto& xw = t.data[t.column("x_wheel" + std::to_string(j) + "_m")];
    const auto& cw = t.data[t.column("contact_wheel" + std::to_string(j))];
    const auto& Fa = t.data[t.column("F_axle" + std::to_string(a) + "_N")];
    const auto& Fda = t.data[t.column("F_dynamic_axle" + std::to_string(a) + "_N")];
    const auto& Fxa = t.data[t.column("Fx_axle" + std::to_string(a) + "_N")];
    const auto& xa = t.data[t.column("x_axle" + std::to_string(a) + "_m")];
    const auto& ca = t.data[t.column("contact_axle" + std::to_string(a))];
    for (std::size_t k = 0; k < t.rows(); ++k) {
      ASSERT_EQ(Fw[k], 0.5 * Fa[k]) << "wheel " << j << " row " << k;
      ASSERT_EQ(Fxw[k], 0.5 * Fxa[k]);
      ASSERT_EQ(Fsw[k], 0.5 * r.static_load_N[a - 1]);
      ASSERT_NEAR(Fdw[k], 0.5 * Fda[k], 1e-9 * r.static_load_N[a - 1]);
      ASSERT_EQ(xw[k], xa[k]);
      ASSERT_EQ(yw[k], j % 2 ? 0.9 : -0.9);
      ASSERT_EQ(cw[k], ca[k]);
    }
  }
  // The bump excites the truck: the check above is not over a constant record.
  EXPECT_GT(r.peak_dynamic_wheel_N[0], 0.1 * r.static_wheel_N[0]);
  EXPECT_DOUBLE_EQ(r.peak_dynamic_wheel_N[0], 0.5 * r.peak_dynamic_N[0]);
}
