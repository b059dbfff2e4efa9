// The scenarios of sensitivity (paper section 4.2): the base whole-run case with another obstacle and/or
// speed each, plus a speed sweep of the base obstacle; and the comparisons of their PPV that the paper
// reports (Fig. 7a: half-sine against trapezoid; Fig. 7b: PPV at 60 km/h against 30 km/h).
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "pipeline_run.hpp"
#include "run_case.hpp"

namespace roadvib::pipeline {

struct PlannedScenario {
  std::string name;
  RunCase rc;                      // the base case with the scenario's changes
  std::set<std::string> changed;   // keys the scenario set (not read back from the stages in the base's resolved case)
  std::string obstacle_type;
  double speed_km_h = 0;
  bool base_obstacle = false;      // the base case's obstacle, only the speed differs
};

/// The paper's scenarios: trapezoid 30 km/h, the half-sine bump at 30 km/h (H = 54 mm and H = 120 mm,
/// L = 1.7 m as in the validation case; the paper's "(120 mm)" is ambiguous), trapezoid 60 km/h.
std::vector<Scenario> default_scenarios();
/// The default speed sweep of the base obstacle, km/h (quick: a shorter list).
std::vector<double> default_sweep_km_h(bool full);

/// The scenarios to run: `scenarios`, then the sweep speeds not already among them (named TYPE_<v>kmh).
std::vector<PlannedScenario> plan_scenarios(const RunCase& base, const std::vector<Scenario>& scenarios,
                                            const std::vector<double>& sweep_km_h);

/// "speed_ratio" (PPV(2v)/PPV(v) per receiver and its median, v = 30 km/h, base obstacle), "shape_comparison"
/// (each other obstacle against the base obstacle at the same speed: below it at every receiver beyond 2 m?)
/// and "speed_sweep" (median PPV_z over the receivers per speed, exponent n of PPV ~ v^n). Reported as found.
nlohmann::json compare_scenarios(const std::vector<PlannedScenario>& plan, const std::vector<PipelineResult>& results,
                                 std::vector<std::string>& warnings);

}  // namespace roadvib::pipeline
