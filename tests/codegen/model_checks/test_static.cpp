// Static equilibrium of any model on a flat road, as the vehicle stage starts every run: prepare_vehicle
// (point-follower tyres) and static_equilibrium converge; re-evaluated independently of the solver, the
// residual of the free coordinates vanishes, every tyre touches the road and carries a load, and the
// equilibrium is stable (every undamped natural frequency of the linearisation real and > 0: a vehicle at
// rest on its tyres has no mode without stiffness). A model without a tyre cannot run the vehicle step: for
// it prepare_vehicle must name the model and say it declares no tyre.
#include <gtest/gtest.h>

#include <cmath>

#include "model_under_test.hpp"
#include "registry.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/vehicle/analyses.hpp"
#include "roadvib/vehicle/vehicle_case.hpp"

namespace {

using namespace roadvib;

bool has_tyre(const vehicle::MultibodyModel& m) {
  for (const auto& fe : m.force_elements())
    if (fe.type == "tyre") return true;
  return false;
}

vehicle::VehicleCase flat_case(const std::string& model) {
  vehicle::VehicleCase c;
  c.model = model;
  c.tyre = "point";
  c.road.kind = "flat";
  c.progress = false;
  return c;
}

TEST(StaticEquilibrium, ConvergesOnAFlatRoadOrNamesTheMissingTyre) {
  const std::string name = test::model_under_test().name;
  auto model = models::make_model(name);
  const vehicle::VehicleCase c = flat_case(name);
  if (!has_tyre(*model)) {
    try {
      vehicle::prepare_vehicle(*model, c);
      FAIL() << "a model without a tyre must be refused";
    } catch (const InputError& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find("--model"), std::string::npos) << w;
      EXPECT_NE(w.find("'" + name + "' declares no tyre"), std::string::npos) << w;
    }
    return;
  }
  auto pv = vehicle::prepare_vehicle(*model, c);
  auto& sys = *pv.system;
  const int nf = sys.n_free();
  const double t0 = pv.run.t0_s;
  Eigen::VectorXd qe;
  ASSERT_NO_THROW(qe = vehicle::static_equilibrium(sys, t0, Eigen::VectorXd::Zero(nf)));
  ASSERT_TRUE(qe.allFinite());

  const Eigen::VectorXd z = Eigen::VectorXd::Zero(nf);
  sys.set_state(t0, qe, z, z);
  vehicle::Evaluation ev;
  sys.evaluate(false, ev);
  EXPECT_GT(ev.force_scale, 0.0);
  EXPECT_LE(ev.g.lpNorm<Eigen::Infinity>(), 1e-9 * ev.force_scale) << "residual at the equilibrium";
  for (const auto* t : sys.tyres()) {
    SCOPED_TRACE(t->name());
    EXPECT_TRUE(t->last().in_contact);
    EXPECT_GT(t->last().Fz_N, 0.0);
  }

  const auto lin = vehicle::linearise(sys, t0, qe);
  ASSERT_EQ(static_cast<int>(lin.modes.size()), nf);
  for (const auto& mode : lin.modes) {
    EXPECT_TRUE(std::isfinite(mode.f_undamped_hz)) << mode.dominant;
    EXPECT_GT(mode.f_undamped_hz, 0.0) << mode.dominant;
  }
}

TEST(Registry, NameAndDescriptionComeFromTheGeneratedClass) {
  const std::string name = test::model_under_test().name;
  auto model = models::make_model(name);
  EXPECT_EQ(model->name(), name);
  EXPECT_FALSE(model->description().empty());
  EXPECT_EQ(models::model_description(name), model->description());
  const auto names = models::model_names();
  EXPECT_EQ(std::count(names.begin(), names.end(), name), 1);
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
}

}  // namespace
