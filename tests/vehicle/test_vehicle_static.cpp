// Flat road: the contact forces equal the static axle loads from t = 0 and over the whole run
// (independent check: moment balance of the truck, 46.6 kN and 72.1 kN).
#include <gtest/gtest.h>

#include "roadvib/common/error.hpp"
#include "roadvib/road/profile_spec.hpp"
#include "vehicle_test_util.hpp"

using namespace roadvib;

class FlatRoad : public ::testing::TestWithParam<const char*> {};

TEST_P(FlatRoad, TruckContactForcesEqualStaticAxleLoads) {
  vehicle::VehicleCase c;
  c.tyre = GetParam();
  c.road.kind = "flat";
  c.duration_s = 2.0;
  c.progress = false;
  auto s = test::prepare(c);
  const auto& m = *s.model;
  // Moment balance about the front axle, with the unsprung weights on their own axles.
  const double g = test::param(m, "g_m_s2"), L = test::param(m, "wheelbase_m"), a = test::param(m, "cg_behind_front_m");
  const double mb = test::param(m, "m_body_kg");
  const double F1 = test::param(m, "m_axle1_kg") * g + mb * g * (L - a) / L;
  const double F2 = test::param(m, "m_axle2_kg") * g + mb * g * a / L;
  EXPECT_NEAR(F1, 46.6e3, 0.05e3);
  EXPECT_NEAR(F2, 72.1e3, 0.05e3);
  auto r = vehicle::run_vehicle(*s.pv.system, s.pv.run);
  const auto& tab = r.contact;
  const auto& f1 = tab.data[tab.column("F_axle1_N")];
  const auto& f2 = tab.data[tab.column("F_axle2_N")];
  ASSERT_GT(f1.size(), 100u);
  double worst = 0;
  for (std::size_t k = 0; k < f1.size(); ++k)
    worst = std::max({worst, std::abs(f1[k] - F1) / F1, std::abs(f2[k] - F2) / F2});
  EXPECT_LT(worst, 1e-6) << "worst relative deviation from the static axle loads";
  EXPECT_NEAR(r.static_load_N[0], F1, 1e-6 * F1);
  EXPECT_NEAR(r.static_load_N[1], F2, 1e-6 * F2);
  EXPECT_TRUE(r.lift_offs.empty());
}

INSTANTIATE_TEST_SUITE_P(AllTyres, FlatRoad, ::testing::Values("point", "disc", "cam"));

TEST(FlatRoad, QuarterCarCarriesItsWeight) {
  vehicle::VehicleCase c;
  c.model = "quarter_car";
  c.tyre = "point";
  c.road.kind = "flat";
  c.duration_s = 1.0;
  c.progress = false;
  auto s = test::prepare(c);
  double mtot = 0;
  for (const auto& p : s.model->parameter_info())
    if (p.unit == "kg") mtot += s.model->parameters()[s.model->parameter_index(p.name)];
  const double W = mtot * test::param(*s.model, "g_m_s2");
  auto r = vehicle::run_vehicle(*s.pv.system, s.pv.run);
  for (double f : r.contact.data[r.contact.column("F_axle1_N")]) ASSERT_NEAR(f, W, 1e-6 * W);
}

TEST(Integrator, NewtonFailureNamesTimeStepAndResidual) {
  vehicle::VehicleCase c;
  c.road.kind = "flat";
  c.progress = false;
  auto s = test::prepare(c);
  vehicle::IntegratorOptions o;
  o.max_iterations = 0;
  o.tolerance = 1e-300;  // unreachable: the first step must fail
  vehicle::Integrator integ(*s.pv.system, o);
  integ.initialise(0.0, Eigen::VectorXd::Constant(4, 0.01), Eigen::VectorXd::Zero(4));
  try {
    integ.step();
    FAIL() << "expected a SolverError";
  } catch (const SolverError& e) {
    std::string w = e.what();
    EXPECT_NE(w.find("t = "), std::string::npos) << w;
    EXPECT_NE(w.find("step 1"), std::string::npos) << w;
    EXPECT_NE(w.find("residual"), std::string::npos) << w;
  }
}

TEST(StaticEquilibrium, RoughRoadStartStaysOnTheUprightBranch) {
  // The wheels start at different road heights (ISO 8608 class C): the truck is statically determinate,
  // so the axle loads stay those of the moment balance up to the small tilt, and the search must not
  // wander to another equilibrium (e.g. the body hanging upside down).
  vehicle::VehicleCase c;
  c.road.kind = "flat";
  road::RoughnessSpec rs;
  rs.iso_class = 'C';
  c.road.roughness = rs;
  c.duration_s = 0.01;
  c.progress = false;
  auto s = test::prepare(c);
  auto r = vehicle::run_vehicle(*s.pv.system, s.pv.run);
  const double g = test::param(*s.model, "g_m_s2"), L = test::param(*s.model, "wheelbase_m");
  const double a = test::param(*s.model, "cg_behind_front_m"), mb = test::param(*s.model, "m_body_kg");
  const double F1 = test::param(*s.model, "m_axle1_kg") * g + mb * g * (L - a) / L;
  EXPECT_LT(std::abs(r.q_static[1]), 0.05) << "pitch at equilibrium, rad";
  EXPECT_NEAR(r.static_load_N[0], F1, 1e-3 * F1);
}

namespace {
// A user force element through the fixed hook: a constant ground-frame force at a named body point.
class ConstantPointForce : public vehicle::ForceElement {
 public:
  ConstantPointForce(const vehicle::MultibodyModel& m, int point, Eigen::Vector3d F) : point_(point), F_(F) {
    ps_.resize(m.n_all(), m.n_free());
  }
  const std::string& name() const override { return name_; }
  void add(const vehicle::ForceContext& ctx, vehicle::ForceAccumulator& acc) override {
    ctx.model.point(point_, ctx.t, ctx.q, ctx.qd, ps_.k);
    vehicle::add_point_force(ctx, point_, ps_, F_, Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(), acc, scratch_);
  }

 private:
  std::string name_ = "payload";
  int point_;
  Eigen::Vector3d F_;
  vehicle::PointState ps_;
  Eigen::MatrixXd scratch_;
};
}  // namespace

TEST(UserForce, PayloadAboveTheFrontAxleLoadsOnlyTheFrontAxle) {
  // A 10 kN downward force on the body right above the front axle: by moment balance the front static
  // load grows by exactly 10 kN and the rear one is unchanged (up to the small equilibrium pitch).
  vehicle::VehicleCase c;
  c.road.kind = "flat";
  c.duration_s = 0.2;
  c.progress = false;
  auto s = test::prepare(c);
  auto r0 = vehicle::run_vehicle(*s.pv.system, s.pv.run);
  const int p = s.model->point_index("susp1_top");
  ASSERT_GE(p, 0);
  s.pv.system->add_element(std::make_unique<ConstantPointForce>(*s.model, p, Eigen::Vector3d(0, 0, -1e4)));
  auto r1 = vehicle::run_vehicle(*s.pv.system, s.pv.run);
  EXPECT_NEAR(r1.static_load_N[0] - r0.static_load_N[0], 1e4, 1.0);
  EXPECT_NEAR(r1.static_load_N[1] - r0.static_load_N[1], 0.0, 1.0);
  for (double f : r1.contact.data[r1.contact.column("F_dynamic_axle1_N")]) ASSERT_NEAR(f, 0.0, 1e-6 * r1.static_load_N[0]);
}
