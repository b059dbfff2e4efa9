// run_vehicle: static equilibrium, then the generalized-alpha integration with output every
// output_dt_s; the dynamic contact force is the total minus the static load, per wheel and per axle.
#include "roadvib/vehicle/vehicle_run.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "roadvib/common/error.hpp"
#include "roadvib/common/progress.hpp"

namespace roadvib::vehicle {

std::string rate_column(std::string_view coordinate, std::string_view unit) {
  std::string base(coordinate), suffix = fmt::format("_{}", unit);
  if (base.size() > suffix.size() && base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0)
    base.resize(base.size() - suffix.size());
  return fmt::format("{}_dot_{}_s", base, unit);
}

RunResult run_vehicle(VehicleSystem& sys, const RunOptions& opt) {
  if (!(opt.duration_s > 0)) throw InputError("duration_s", fmt::format("must be > 0, got {}", opt.duration_s));
  if (!(opt.output_dt_s > 0)) throw InputError("output_dt_s", fmt::format("must be > 0, got {}", opt.output_dt_s));
  const double ratio = opt.output_dt_s / opt.integrator.dt_s;
  const long sub = std::lround(ratio);
  if (sub < 1 || std::abs(ratio - sub) > 1e-9 * ratio)
    throw InputError("output_dt_s", fmt::format("must be a whole multiple of the integration step dt_s = {:g} s, got {:g} s",
                                                opt.integrator.dt_s, opt.output_dt_s));
  const auto t_start = std::chrono::steady_clock::now();
  const int nf = sys.n_free(), na = sys.n_all(), ni = na - nf;
  const auto& tyres = sys.tyres();
  const int ntyre = static_cast<int>(tyres.size());
  auto coords = sys.model().coordinates();

  RunResult res;
  res.wheels = opt.wheels.wheels.empty() ? wheel_layout(sys.model(), std::nullopt) : opt.wheels;
  const WheelLayout& L = res.wheels;
  if (static_cast<int>(L.tyre_axle.size()) != ntyre)
    throw InputError("wheels", fmt::format("the wheel layout has {} tyres, the system {}", L.tyre_axle.size(), ntyre));
  const int naxle = L.n_axles, nwheel = static_cast<int>(L.wheels.size());
  res.q_static = static_equilibrium(sys, opt.t0_s, Eigen::VectorXd::Zero(nf));
  Integrator integ(sys, opt.integrator);
  integ.initialise(opt.t0_s, res.q_static, Eigen::VectorXd::Zero(nf));
  std::vector<double> tyre_static(ntyre);
  for (int i = 0; i < ntyre; ++i) tyre_static[i] = tyres[i]->last().Fz_N;
  res.static_load_N.assign(naxle, 0.0);
  std::vector<int> axle_tyres(naxle, 0);
  for (int i = 0; i < ntyre; ++i) res.static_load_N[L.tyre_axle[i]] += tyre_static[i], ++axle_tyres[L.tyre_axle[i]];
  for (const auto& w : L.wheels) res.static_wheel_N.push_back(w.share * tyre_static[w.tyre]);
  res.peak_dynamic_N.assign(naxle, 0.0);
  res.peak_dynamic_wheel_N.assign(nwheel, 0.0);

  const long n_out = std::lround(opt.duration_s / opt.output_dt_s);
  const std::size_t rows = static_cast<std::size_t>(n_out) + 1;
  const int axle_cols = 6 * naxle, wheel_cols = 7 * nwheel;
  std::vector<std::vector<double>> c(1 + axle_cols + wheel_cols), m(1 + 2 * na + ni);
  for (auto& v : c) v.reserve(rows);
  for (auto& v : m) v.reserve(rows);
  std::vector<double> lift_start(ntyre, -1.0);
  std::vector<double> ax_x(naxle), ax_F(naxle), ax_Fx(naxle);
  std::vector<char> ax_contact(naxle);
  auto lift_off = [&](int i, double t1) {
    LiftOff l{L.tyre_axle[i] + 1, {}, lift_start[i], t1};
    for (int j = 0; j < nwheel; ++j)
      if (L.wheels[j].tyre == i) l.wheels.push_back(j + 1);
    res.lift_offs.push_back(std::move(l));
  };

  auto record = [&]() {
    const double t = integ.t();
    c[0].push_back(t);
    std::fill(ax_x.begin(), ax_x.end(), 0.0);
    std::fill(ax_F.begin(), ax_F.end(), 0.0);
    std::fill(ax_Fx.begin(), ax_Fx.end(), 0.0);
    std::fill(ax_contact.begin(), ax_contact.end(), 1);
    for (int i = 0; i < ntyre; ++i) {
      const auto& f = tyres[i]->last();
      const int a = L.tyre_axle[i];
      ax_x[a] += tyres[i]->last_centre()[0];
      ax_F[a] += f.Fz_N;
      ax_Fx[a] += f.Fx_N;
      if (!f.in_contact) ax_contact[a] = 0;
      if (!f.in_contact && lift_start[i] < 0) lift_start[i] = t;
      if (f.in_contact && lift_start[i] >= 0) lift_off(i, t), lift_start[i] = -1;
    }
    for (int a = 0; a < naxle; ++a) {
      const double F = ax_F[a], Fs = res.static_load_N[a];
      c[1 + 4 * a].push_back(axle_tyres[a] == 1 ? ax_x[a] : ax_x[a] / axle_tyres[a]);
      c[2 + 4 * a].push_back(Fs);
      c[3 + 4 * a].push_back(F - Fs);
      c[4 + 4 * a].push_back(F);
      c[1 + 4 * naxle + 2 * a].push_back(ax_Fx[a]);
      c[2 + 4 * naxle + 2 * a].push_back(ax_contact[a] ? 1.0 : 0.0);
      res.peak_dynamic_N[a] = std::max(res.peak_dynamic_N[a], std::abs(F - Fs));
    }
    for (int j = 0; j < nwheel; ++j) {
      const Wheel& w = L.wheels[j];
      const auto& f = tyres[w.tyre]->last();
      const double F = w.share * f.Fz_N, Fs = res.static_wheel_N[j];
      const std::size_t b = 1 + axle_cols + 7 * j;
      c[b].push_back(tyres[w.tyre]->last_centre()[0]);
      c[b + 1].push_back(w.folded ? w.y_m : tyres[w.tyre]->last_centre()[1]);
      c[b + 2].push_back(Fs);
      c[b + 3].push_back(F - Fs);
      c[b + 4].push_back(F);
      c[b + 5].push_back(w.share * f.Fx_N);
      c[b + 6].push_back(f.in_contact ? 1.0 : 0.0);
      res.peak_dynamic_wheel_N[j] = std::max(res.peak_dynamic_wheel_N[j], std::abs(F - Fs));
    }
    m[0].push_back(t);
    for (int j = 0; j < na; ++j) {
      m[1 + j].push_back(sys.q()[j]);
      m[1 + na + j].push_back(sys.qd()[j]);
    }
    for (int j = 0; j < ni; ++j) m[1 + 2 * na + j].push_back(integ.evaluation().reactions[j]);
  };

  record();
  Progress prog("vehicle step", opt.progress);
  for (long k = 1; k <= n_out; ++k) {
    for (long s = 0; s < sub; ++s) integ.step();
    record();
    prog.update(static_cast<double>(k) / n_out);
  }
  prog.finish();
  for (int i = 0; i < ntyre; ++i)
    if (lift_start[i] >= 0) lift_off(i, integ.t());

  res.contact.columns.push_back("t_s");
  for (int i = 1; i <= naxle; ++i)
    for (const char* f : {"x_axle{}_m", "F_static_axle{}_N", "F_dynamic_axle{}_N", "F_axle{}_N"})
      res.contact.columns.push_back(fmt::format(fmt::runtime(f), i));
  for (int i = 1; i <= naxle; ++i) {
    res.contact.columns.push_back(fmt::format("Fx_axle{}_N", i));
    res.contact.columns.push_back(fmt::format("contact_axle{}", i));
  }
  for (int j = 1; j <= nwheel; ++j)
    for (const char* f : {"x_wheel{}_m", "y_wheel{}_m", "F_static_wheel{}_N", "F_dynamic_wheel{}_N", "F_wheel{}_N",
                          "Fx_wheel{}_N", "contact_wheel{}"})
      res.contact.columns.push_back(fmt::format(fmt::runtime(f), j));
  res.contact.data = std::move(c);
  res.motion.columns.push_back("t_s");
  for (int j = 0; j < na; ++j) res.motion.columns.push_back(std::string(coords[j].name));
  for (int j = 0; j < na; ++j) res.motion.columns.push_back(rate_column(coords[j].name, coords[j].unit));
  for (int j = 0; j < ni; ++j)
    res.motion.columns.push_back("reaction_" + std::string(coords[nf + j].name) +
                                 (coords[nf + j].unit == "rad" ? "_N_m" : "_N"));
  res.motion.data = std::move(m);
  res.steps = integ.steps();
  res.newton_iterations = integ.newton_iterations();
  res.jacobians = integ.jacobian_evaluations();
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return res;
}

}  // namespace roadvib::vehicle
