// SPDX-License-Identifier: MIT
// Error messages are part of the interface: one fixture per error class, each message verbatim.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "scenario/scenario_loader.h"

namespace auvplan::scenario {
namespace {

const std::string kDir = "tests/data/scenarios/invalid/";

struct Case {
  std::string file;     // fixture name without .yaml
  std::string message;  // everything after "<fixture path>:"
};

const std::vector<Case> kCases = {
    {"missing-required-key", "2:1: error: missing required key 'goal'"},
    {"missing-nested-key", "3:3: error: region: missing required key 'lat_max_deg'"},
    {"wrong-type-mapping",
     "4:8: error: start: expected a mapping (lon_deg, lat_deg, depth_m), got a sequence"},
    {"null-value", "6:1: error: planner: expected a mapping, got nothing (null)"},
    {"number-as-word", "7:12: error: start.depth_m: expected a number in [0, 11000], got 'deep'"},
    {"quoted-number",
     "7:15: error: planner.population: expected an integer in [2, 100000], got the string '40'"},
    {"integer-as-float", "7:15: error: planner.population: expected an integer, got 3.5"},
    {"out-of-range-integer",
     "7:15: error: planner.population: expected an integer in [2, 100000], got -3"},
    {"out-of-range-number",
     "8:14: error: planner.pso.inertia: expected a number in [0, 1], got 1.3"},
    {"open-interval", "7:15: error: operators.resistance: expected a number in (0, 1), got 1"},
    {"nan", "7:20: error: vehicle.min_clearance_m: expected a finite number, got '.nan'"},
    {"infinity", "7:27: error: frame.horizontal_compression: expected a finite number, got '.inf'"},
    {"unknown-key",
     "7:3: error: planner: unknown key 'populaton' (did you mean 'population'? valid keys: "
     "profile, algorithms, population, evaluations, runs, seed, use_improve, amfa, fa, pso, ga, "
     "ompl)"},
    {"unknown-key-top-level",
     "4:1: error: unknown key 'strat' (did you mean 'start'? valid keys: name, "
     "description, region, bathymetry, start, goal, frame, path, cost, vehicle, "
     "operators, planner, render)"},
    {"unknown-key-for-source",
     "5:3: error: bathymetry: unknown key 'seed' (valid keys for source etopo5: source, "
     "georeferencing)"},
    {"bad-enum",
     "7:22: error: planner.algorithms[1]: unknown value 'psoo' (expected one of: amfa, fa, pso, "
     "ga, ompl-rrtconnect, ompl-rrtstar, ompl-informedrrtstar, ompl-bitstar)"},
    {"bad-enum-option",
     "8:11: error: planner.amfa.step: unknown value 'per-coordinate' (expected one of: "
     "literal, per_coordinate, root_d, fixed)"},
    {"bad-source",
     "3:22: error: bathymetry.source: unknown value 'gebco' (expected one of: etopo5, file, "
     "synthetic)"},
    {"bad-bool", "7:14: error: operators.excluding: expected true or false, got 'yes'"},
    {"duplicate-key", "8:3: error: planner: duplicate key 'population' (first given at line 7)"},
    {"duplicate-algorithm",
     "7:27: error: planner.algorithms[2]: expected each algorithm once, got 'amfa' again"},
    {"empty-algorithms",
     "7:15: error: planner.algorithms: expected a list of algorithm ids (amfa, fa, pso, ga, "
     "ompl-rrtconnect, ompl-rrtstar, ompl-informedrrtstar, ompl-bitstar), got an empty sequence"},
    {"syntax-error", "3:11: error: invalid YAML: end of map flow not found"},
    {"syntax-error-indentation", "4:3: error: invalid YAML: end of map not found"},
    {"empty",
     "1:1: error: expected a mapping of scenario keys (region, bathymetry, start, goal, …), got an "
     "empty document"},
    {"comments-only",
     "1:1: error: expected a mapping of scenario keys (region, bathymetry, start, goal, …), got "
     "an empty document"},
    {"not-a-mapping",
     "2:1: error: expected a mapping of scenario keys (region, bathymetry, start, goal, …), got "
     "a sequence"},
    {"scalar-document",
     "1:1: error: expected a mapping of scenario keys (region, bathymetry, start, goal, …), "
     "got 'just some text'"},
    {"two-documents", "5:1: error: expected one YAML document, got a second one"},
    {"lone-comma", "2:1: error: invalid YAML: unexpected ','"},
    {"control-character", "2:8: error: invalid YAML: control character \\x00 is not allowed"},
    {"start-outside-region",
     "4:8: error: start: (110.2°E, 17°N) is outside the region 111°E to 113°E, 15.5°N to "
     "17.5°N"},
    {"goal-outside-region",
     "5:7: error: goal: (112.5°E, 18°N) is outside the region 111°E to 113°E, 15.5°N to 17.5°N"},
    {"region-inverted",
     "2:41: error: region.lon_max_deg: expected a number > region.lon_min_deg (113), or one "
     "that puts the region across the antimeridian at most 180° wide (170 to -170), got 111"},
    {"latitude-out-of-range",
     "2:78: error: region.lat_max_deg: expected a number in [-90, 90], got 95"},
    {"weights-not-summing",
     "7:3: error: cost: expected length_weight + danger_weight = 1 (eq. 6), got 0.7 + 0.5 "
     "= 1.2"},
    {"deeper-than-max-depth",
     "5:49: error: goal.depth_m: expected a depth <= vehicle.max_depth_m (400), got 450"},
    {"shallower-than-min-depth",
     "4:50: error: start.depth_m: expected a depth >= vehicle.min_depth_m (30), got 10"},
    {"min-depth-below-max-depth",
     "8:16: error: vehicle.min_depth_m: expected a depth < vehicle.max_depth_m (400), got 400"},
    {"pitch-out-of-range",
     "7:18: error: vehicle.max_pitch_deg: expected a number in [0, 90), got 90"},
    {"bad-profile",
     "7:12: error: planner.profile: unknown value 'fast' (expected one of: paper, recommended)"},
    {"bad-amfa-update",
     "8:13: error: planner.amfa.update: unknown value 'synchronous' (expected one of: "
     "gauss_seidel, jacobi)"},
    {"evaluations-below-population",
     "8:16: error: planner.evaluations: expected an integer in [40, 10000000000], "
     "got 10"},
    {"negative-seed",
     "7:9: error: planner.seed: expected an integer in [0, 18446744073709551615], got -1"},
    {"missing-bathymetry-file",
     "5:9: error: bathymetry.path: cannot read '" AUVPLAN_SOURCE_DIR
     "/tests/data/scenarios/invalid/grids/missing.asc': No such file or directory"},
    {"feature-missing-end", "6:7: error: bathymetry.features[0]: missing required key 'v2'"},
    {"unknown-colormap",
     "7:13: error: render.colormap: unknown value 'jet' (expected one of: deep, viridis, "
     "cividis, haxby, gray)"},
    {"deep-nesting",
     "6:1214: error: invalid YAML: collections nested too deeply (a scenario needs 4 levels)"},
    {"non-string-key", "6:1: error: expected a key name, got a mapping"},
    {"bad-ga-mutation",
     "9:15: error: planner.ga.mutation: unknown value 'per-variable' (expected one of: "
     "per_variable, per_bit)"},
    {"bad-pso-velocity-limit",
     "8:25: error: planner.pso.velocity_limit: unknown value 'range' (expected one of: "
     "magnitude, half_range)"},
    {"bad-amfa-repair",
     "8:13: error: planner.amfa.repair: expected one of: lamarckian, baldwinian, got a "
     "sequence"},
    {"bad-pso-repair",
     "9:13: error: planner.pso.repair: unknown value 'true' (expected one of: lamarckian, "
     "baldwinian)"},
    {"bad-ompl-planner",
     "7:22: error: planner.algorithms[1]: unknown value 'ompl-rrt' (expected one of: amfa, fa, "
     "pso, ga, ompl-rrtconnect, ompl-rrtstar, ompl-informedrrtstar, ompl-bitstar)"},
    {"ompl-match-not-listed",
     "9:20: error: planner.ompl.match_time_of: expected \"\" or an optimizer of "
     "planner.algorithms (amfa), got 'ga'"},
    {"ompl-unknown-key",
     "8:10: error: planner.ompl: unknown key 'time_limit' (did you mean 'time_limit_s'? valid "
     "keys: time_limit_s, match_time_of, max_states_checked, simplify, simplify_share, "
     "motion_step_m, safety_margin_m, range_m)"},
    {"ompl-zero-time-limit",
     "9:19: error: planner.ompl.time_limit_s: expected a number in (0, 1000000], got 0"},
    {"ompl-simplify-share",
     "10:21: error: planner.ompl.simplify_share: expected a number in (0, 1), got 1"},
    {"ompl-negative-states",
     "9:25: error: planner.ompl.max_states_checked: expected an integer in [0, "
     "1000000000000], got -1"},
    // Near misses (issue 17): a unit suffix left off, letter case, tabs for indentation.
    {"unit-suffix-left-off",
     "4:9: error: start: unknown key 'lon' (did you mean 'lon_deg'? valid keys: lon_deg, lat_deg, "
     "depth_m)"},
    {"depth-without-unit",
     "8:3: error: goal: unknown key 'depth' (did you mean 'depth_m'? valid keys: lon_deg, lat_deg, "
     "depth_m)"},
    {"key-in-capitals",
     "7:3: error: planner: unknown key 'SEED' (did you mean 'seed'? valid keys: profile, "
     "algorithms, "
     "population, evaluations, runs, seed, use_improve, amfa, fa, pso, ga, ompl)"},
    {"id-in-capitals",
     "7:16: error: planner.algorithms[0]: unknown value 'AMFA' (did you mean 'amfa'? expected one "
     "of: amfa, fa, pso, ga, ompl-rrtconnect, ompl-rrtstar, ompl-informedrrtstar, ompl-bitstar)"},
    {"tab-indentation",
     "7:1: error: invalid YAML: a tab indents this line (YAML forbids tabs for indentation; indent "
     "with spaces)"},
    {"tab-after-spaces",
     "9:3: error: invalid YAML: a tab indents this line (YAML forbids tabs for indentation; indent "
     "with spaces)"},
};

class InvalidScenario : public ::testing::TestWithParam<Case> {};

TEST_P(InvalidScenario, ReportsExactMessage) {
  const Case& c = GetParam();
  const std::string path = kDir + c.file + ".yaml";
  try {
    load_scenario(path);
    FAIL() << path << " was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":" + c.message);
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, InvalidScenario, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           std::string name = param_info.param.file;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(InvalidScenarioFixtures, EveryFixtureHasAnExpectedMessage) {
  std::set<std::string> expected;
  for (const auto& c : kCases) expected.insert(c.file + ".yaml");
  std::set<std::string> present;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    if (entry.path().extension() == ".yaml") present.insert(entry.path().filename().string());
  }
  EXPECT_EQ(present, expected);
}

}  // namespace
}  // namespace auvplan::scenario
