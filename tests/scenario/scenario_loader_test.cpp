// SPDX-License-Identifier: MIT
#include "scenario/scenario_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include "core/error.h"
#include "optim/option_spellings.h"

namespace auvplan::scenario {
namespace {

namespace fs = std::filesystem;

const std::string kMinimal =
    R"(region: {lon_min_deg: 111, lon_max_deg: 113, lat_min_deg: 15.5, lat_max_deg: 17.5}
bathymetry: {source: etopo5}
start: {lon_deg: 111.1, lat_deg: 17.07, depth_m: 300}
goal: {lon_deg: 112.5, lat_deg: 16.69, depth_m: 300}
)";

std::string error_of(std::string_view yaml, const std::string& display = "s.yaml") {
  try {
    parse_scenario(yaml, display, ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

// Field-by-field equality, so a round trip that loses any field fails here and names it.
void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.region.lon_min_deg, b.region.lon_min_deg);
  EXPECT_EQ(a.region.lon_max_deg, b.region.lon_max_deg);
  EXPECT_EQ(a.region.lat_min_deg, b.region.lat_min_deg);
  EXPECT_EQ(a.region.lat_max_deg, b.region.lat_max_deg);
  EXPECT_EQ(a.projection, b.projection);
  ASSERT_EQ(a.bathymetry.index(), b.bathymetry.index());
  if (const auto* ea = std::get_if<terrain::Etopo5Source>(&a.bathymetry)) {
    EXPECT_EQ(ea->georeferencing, std::get<terrain::Etopo5Source>(b.bathymetry).georeferencing);
  }
  if (const auto* fa = std::get_if<terrain::GridFileSource>(&a.bathymetry)) {
    const auto& fb = std::get<terrain::GridFileSource>(b.bathymetry);
    EXPECT_EQ(fa->path, fb.path);
    EXPECT_EQ(fa->variable, fb.variable);
    EXPECT_EQ(fa->sign, fb.sign);
  }
  if (const auto* sa = std::get_if<terrain::SyntheticSource>(&a.bathymetry)) {
    const auto& sb = std::get<terrain::SyntheticSource>(b.bathymetry);
    EXPECT_EQ(sa->seed, sb.seed);
    EXPECT_EQ(sa->base_depth_m, sb.base_depth_m);
    EXPECT_EQ(sa->roughness_m, sb.roughness_m);
    EXPECT_EQ(sa->random_seamounts, sb.random_seamounts);
    EXPECT_EQ(sa->resolution, sb.resolution);
    ASSERT_EQ(sa->features.size(), sb.features.size());
    for (std::size_t i = 0; i < sa->features.size(); ++i) {
      const auto &x = sa->features[i], &y = sb.features[i];
      EXPECT_EQ(x.kind, y.kind);
      EXPECT_EQ(x.u, y.u);
      EXPECT_EQ(x.v, y.v);
      EXPECT_EQ(x.u2, y.u2);
      EXPECT_EQ(x.v2, y.v2);
      EXPECT_EQ(x.height_m, y.height_m);
      EXPECT_EQ(x.width, y.width);
    }
  }
  for (const auto& [p, q] : {std::pair{a.start, b.start}, std::pair{a.goal, b.goal}}) {
    EXPECT_EQ(p.lon_deg, q.lon_deg);
    EXPECT_EQ(p.lat_deg, q.lat_deg);
    EXPECT_EQ(p.depth_m, q.depth_m);
  }
  EXPECT_EQ(a.horizontal_compression, b.horizontal_compression);
  EXPECT_EQ(a.path.route_points, b.path.route_points);
  EXPECT_EQ(a.path.cost.length_weight, b.path.cost.length_weight);
  EXPECT_EQ(a.path.cost.danger_weight, b.path.cost.danger_weight);
  EXPECT_EQ(a.path.cost.collision_cost, b.path.cost.collision_cost);
  EXPECT_EQ(a.path.cost.samples_per_segment, b.path.cost.samples_per_segment);
  EXPECT_EQ(a.path.vehicle.min_clearance_m, b.path.vehicle.min_clearance_m);
  EXPECT_EQ(a.path.vehicle.max_depth_m, b.path.vehicle.max_depth_m);
  EXPECT_EQ(a.path.operators.excluding, b.path.operators.excluding);
  EXPECT_EQ(a.path.operators.contracting, b.path.operators.contracting);
  EXPECT_EQ(a.path.operators.resistance, b.path.operators.resistance);
  EXPECT_EQ(a.path.operators.contracting_sweeps, b.path.operators.contracting_sweeps);
  const auto &pa = a.planner, &pb = b.planner;
  EXPECT_EQ(pa.algorithms, pb.algorithms);
  EXPECT_EQ(pa.evaluations, pb.evaluations);
  EXPECT_EQ(pa.runs, pb.runs);
  EXPECT_EQ(pa.seed, pb.seed);
  EXPECT_EQ(pa.use_improve, pb.use_improve);
  const auto &oa = pa.options, &ob = pb.options;
  EXPECT_EQ(oa.population, ob.population);
  EXPECT_EQ(oa.amfa.beta0, ob.amfa.beta0);
  EXPECT_EQ(oa.amfa.gamma_begin, ob.amfa.gamma_begin);
  EXPECT_EQ(oa.amfa.gamma_end, ob.amfa.gamma_end);
  EXPECT_EQ(oa.amfa.alpha_begin, ob.amfa.alpha_begin);
  EXPECT_EQ(oa.amfa.alpha_end, ob.amfa.alpha_end);
  EXPECT_EQ(oa.amfa.step, ob.amfa.step);
  EXPECT_EQ(oa.amfa.attraction, ob.amfa.attraction);
  EXPECT_EQ(oa.amfa.distance, ob.amfa.distance);
  EXPECT_EQ(oa.amfa.autonomous_flight, ob.amfa.autonomous_flight);
  EXPECT_EQ(oa.amfa.brightest, ob.amfa.brightest);
  EXPECT_EQ(oa.amfa.evaluation, ob.amfa.evaluation);
  EXPECT_EQ(oa.amfa.repair, ob.amfa.repair);
  EXPECT_EQ(oa.fa.beta0, ob.fa.beta0);
  EXPECT_EQ(oa.fa.gamma, ob.fa.gamma);
  EXPECT_EQ(oa.fa.alpha, ob.fa.alpha);
  EXPECT_EQ(oa.fa.distance, ob.fa.distance);
  EXPECT_EQ(oa.fa.evaluation, ob.fa.evaluation);
  EXPECT_EQ(oa.pso.inertia, ob.pso.inertia);
  EXPECT_EQ(oa.pso.cognitive, ob.pso.cognitive);
  EXPECT_EQ(oa.pso.social, ob.pso.social);
  EXPECT_EQ(oa.pso.max_velocity_fraction, ob.pso.max_velocity_fraction);
  EXPECT_EQ(oa.pso.velocity_limit, ob.pso.velocity_limit);
  EXPECT_EQ(oa.pso.repair, ob.pso.repair);
  EXPECT_EQ(oa.ga.bits_per_variable, ob.ga.bits_per_variable);
  EXPECT_EQ(oa.ga.crossover_rate, ob.ga.crossover_rate);
  EXPECT_EQ(oa.ga.mutation_rate, ob.ga.mutation_rate);
  EXPECT_EQ(oa.ga.mutation, ob.ga.mutation);
  EXPECT_EQ(oa.ga.elitism, ob.ga.elitism);
  EXPECT_EQ(oa.ga.fitness, ob.ga.fitness);
  const auto &ma = pa.ompl, &mb = pb.ompl;
  EXPECT_EQ(ma.time_limit_s, mb.time_limit_s);
  EXPECT_EQ(ma.match_time_of, mb.match_time_of);
  EXPECT_EQ(ma.max_states_checked, mb.max_states_checked);
  EXPECT_EQ(ma.simplify, mb.simplify);
  EXPECT_EQ(ma.simplify_share, mb.simplify_share);
  EXPECT_EQ(ma.motion_step_m, mb.motion_step_m);
  EXPECT_EQ(ma.safety_margin_m, mb.safety_margin_m);
  EXPECT_EQ(ma.range_m, mb.range_m);
  const auto &ra = a.render, &rb = b.render;
  EXPECT_EQ(ra.width_px, rb.width_px);
  EXPECT_EQ(ra.height_px, rb.height_px);
  EXPECT_EQ(ra.camera.azimuth_deg, rb.camera.azimuth_deg);
  EXPECT_EQ(ra.camera.elevation_deg, rb.camera.elevation_deg);
  EXPECT_EQ(ra.camera.distance, rb.camera.distance);
  EXPECT_EQ(ra.vertical_exaggeration, rb.vertical_exaggeration);
  EXPECT_EQ(ra.colormap, rb.colormap);
  EXPECT_EQ(ra.contour_interval_m, rb.contour_interval_m);
  EXPECT_EQ(ra.show_contours, rb.show_contours);
}

/// Prints, reloads from a folder where no relative path would resolve, compares.
void expect_round_trip(const Scenario& s) {
  const std::string yaml = to_yaml(s);
  const Scenario again = parse_scenario(yaml, "resolved.yaml", "/nonexistent-folder");
  expect_same(s, again);
  EXPECT_EQ(to_yaml(again), yaml);
}

std::vector<fs::path> yaml_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ScenarioLoader, MinimalScenarioTakesThePapersDefaults) {
  const Scenario s = parse_scenario(kMinimal, "dir/minimal.yaml", ".");
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.source_file, fs::path("dir/minimal.yaml"));
  EXPECT_TRUE(std::holds_alternative<terrain::Etopo5Source>(s.bathymetry));
  EXPECT_EQ(s.start.depth_m, 300.0);
  EXPECT_EQ(s.goal.lat_deg, 16.69);
  EXPECT_EQ(s.horizontal_compression, 1.0);
  EXPECT_EQ(s.path.route_points, 30);
  EXPECT_EQ(s.path.operators.resistance, 0.9553);
  EXPECT_EQ(s.planner.algorithms, std::vector<std::string>{"amfa"});
  EXPECT_EQ(s.planner.options.population, 40);
  EXPECT_EQ(s.planner.evaluations, 60000u);
  EXPECT_EQ(s.planner.runs, 1);
  EXPECT_EQ(s.planner.options.amfa.gamma_begin, 1.0);
  EXPECT_EQ(s.planner.options.amfa.gamma_end, 2.0);
  EXPECT_EQ(s.planner.options.amfa.alpha_begin, 2.0);
  EXPECT_EQ(s.planner.options.amfa.alpha_end, 0.8);
  EXPECT_EQ(s.planner.options.amfa.repair, optim::RepairMemory::kLamarckian);
  EXPECT_EQ(s.planner.options.pso.velocity_limit, optim::PsoVelocityLimit::kMagnitude);
  EXPECT_EQ(s.planner.options.ga.mutation, optim::GaMutation::kPerVariable);
  EXPECT_EQ(s.planner.ompl.time_limit_s, 1.0);
  EXPECT_EQ(s.planner.ompl.match_time_of, "");
  EXPECT_EQ(s.render.colormap, "deep");
}

TEST(ScenarioLoader, NewScenariosGetTheAzimuthalFrameAndETOPO5sTrueGrid) {
  const Scenario s = parse_scenario(kMinimal, "s.yaml", ".");
  EXPECT_EQ(s.projection, Projection::kAzimuthalEquidistant);
  EXPECT_EQ(std::get<terrain::Etopo5Source>(s.bathymetry).georeferencing,
            terrain::Etopo5Georeferencing::kTrueGrid);
  const Scenario legacy = parse_scenario(
      R"(region: {lon_min_deg: 111, lon_max_deg: 113, lat_min_deg: 15.5, lat_max_deg: 17.5}
bathymetry: {source: etopo5, georeferencing: file_axis}
start: {lon_deg: 111.1, lat_deg: 17.07, depth_m: 300}
goal: {lon_deg: 112.5, lat_deg: 16.69, depth_m: 300}
frame: {horizontal_compression: 111.12, projection: equirectangular}
)",
      "s.yaml", ".");
  EXPECT_EQ(legacy.projection, Projection::kEquirectangular);
  EXPECT_EQ(std::get<terrain::Etopo5Source>(legacy.bathymetry).georeferencing,
            terrain::Etopo5Georeferencing::kFileAxis);
  expect_same(legacy, parse_scenario(to_yaml(legacy), "again.yaml", "."));
  EXPECT_EQ(error_of(kMinimal + "frame: {projection: mercator}\n"),
            "s.yaml:5:21: error: frame.projection: unknown value 'mercator' (expected one of: "
            "azimuthal_equidistant, equirectangular)");
}

TEST(ScenarioLoader, RegionAcrossTheAntimeridianInEitherConvention) {
  const std::string across =
      R"(region: {lon_min_deg: 170, lon_max_deg: -170, lat_min_deg: -20, lat_max_deg: -10}
bathymetry: {source: etopo5}
start: {lon_deg: 175, lat_deg: -15, depth_m: 300}
goal: {lon_deg: -175, lat_deg: -12, depth_m: 300}
)";
  const Scenario a = parse_scenario(across, "s.yaml", ".");
  EXPECT_EQ(a.region.lon_min_deg, 170.0);
  EXPECT_EQ(a.region.lon_max_deg, 190.0);
  EXPECT_EQ(a.goal.lon_deg, -175.0);  // kept as written; the planner wraps it
  std::string as_0_360 = across;
  as_0_360.replace(as_0_360.find("lon_max_deg: -170"), 17, "lon_max_deg: 190");
  as_0_360.replace(as_0_360.find("lon_deg: -175"), 13, "lon_deg: 185");
  const Scenario b = parse_scenario(as_0_360, "s.yaml", ".");
  EXPECT_EQ(b.region.lon_max_deg, 190.0);
  EXPECT_EQ(b.goal.lon_deg, 185.0);
  expect_same(a, parse_scenario(to_yaml(a), "again.yaml", "."));
  std::string outside = across;
  outside.replace(outside.find("lon_deg: -175"), 13, "lon_deg: -165");
  EXPECT_EQ(error_of(outside),
            "s.yaml:4:7: error: goal: (165°W, 12°S) is outside the region 170°E to 170°W, 20°S to "
            "10°S");
}

TEST(ScenarioLoader, ARegionTooLargeForOneFrameIsRefusedWithWhatToDo) {
  const std::string pacific =
      R"(region: {lon_min_deg: 120, lon_max_deg: -70, lat_min_deg: -40, lat_max_deg: 80}
bathymetry: {source: etopo5}
start: {lon_deg: 130, lat_deg: 30, depth_m: 300}
goal: {lon_deg: -120, lat_deg: 30, depth_m: 300}
)";
  // The issue's 170° × 120° Pacific box.
  const std::string e = error_of(pacific);
  EXPECT_EQ(e.rfind("s.yaml:1:9: error: region: too large for one planning frame: the "
                    "azimuthal_equidistant planning frame's scale error reaches ",
                    0),
            0u)
      << e;
  EXPECT_NE(e.find("above the 5 % limit; split the region into smaller ones and plan each leg on "
                   "its own"),
            std::string::npos);
}

TEST(ScenarioLoader, EveryKeyIsRead) {
  const Scenario s = load_scenario("tests/data/scenarios/valid/every-key.yaml");
  EXPECT_EQ(s.name, "every key: \"quoted\"");
  EXPECT_EQ(s.description, "Two lines\nof description.\n");
  EXPECT_EQ(s.region.lon_min_deg, -158.5);
  const auto& syn = std::get<terrain::SyntheticSource>(s.bathymetry);
  EXPECT_EQ(syn.seed, 18446744073709551615u);
  EXPECT_EQ(syn.base_depth_m, 2500.5);
  EXPECT_EQ(syn.resolution, 65);
  ASSERT_EQ(syn.features.size(), 3u);
  EXPECT_EQ(syn.features[0].kind, terrain::SyntheticFeature::Kind::kSeamount);
  EXPECT_EQ(syn.features[0].u2, 0.25);  // a seamount's second end is its centre
  EXPECT_EQ(syn.features[1].kind, terrain::SyntheticFeature::Kind::kRidge);
  EXPECT_EQ(syn.features[1].v2, 0.3);
  EXPECT_EQ(syn.features[2].kind, terrain::SyntheticFeature::Kind::kCanyon);
  EXPECT_EQ(s.goal.depth_m, 1234.5678);
  EXPECT_EQ(s.horizontal_compression, 111.12);
  EXPECT_EQ(s.path.cost.samples_per_segment, 4);
  EXPECT_EQ(s.path.cost.collision_cost, 1e6);
  EXPECT_EQ(s.path.vehicle.max_depth_m, 3000.0);
  EXPECT_FALSE(s.path.operators.excluding);
  EXPECT_EQ(s.path.operators.contracting_sweeps, 3);
  EXPECT_EQ(s.path.operators.contracting_rule, planning::ContractingRule::kMidpointFraction);
  EXPECT_EQ(s.path.vehicle.max_pitch_deg, 25.0);
  EXPECT_EQ(s.path.vehicle.min_turn_radius_m, 800.0);
  EXPECT_EQ(s.path.vehicle.min_depth_m, 0.05);
  EXPECT_EQ(s.path.vehicle.speed_m_s, 1.8);
  EXPECT_EQ(s.planner.profile, planning::PlannerProfile::kRecommended);
  EXPECT_EQ(s.planner.options.amfa.update, optim::AmfaUpdate::kJacobi);
  EXPECT_EQ(s.planner.algorithms,
            (std::vector<std::string>{"ga", "pso", "fa", "amfa", "ompl-rrtstar", "ompl-bitstar"}));
  EXPECT_EQ(s.planner.evaluations, 50000u);  // 5e4
  EXPECT_EQ(s.planner.seed, 2015u);
  EXPECT_FALSE(s.planner.use_improve);
  EXPECT_EQ(s.planner.options.amfa.step, optim::AmfaStep::kRootD);
  EXPECT_EQ(s.planner.options.amfa.attraction, optim::AttractionSign::kLiteral);
  EXPECT_EQ(s.planner.options.amfa.brightest, optim::BrightestMove::kStay);
  EXPECT_EQ(s.planner.options.fa.distance, optim::DistanceMetric::kNormalized);
  EXPECT_EQ(s.planner.options.pso.social, 2.05);
  EXPECT_EQ(s.planner.options.ga.bits_per_variable, 16);
  EXPECT_FALSE(s.planner.options.ga.elitism);
  EXPECT_EQ(s.planner.options.amfa.evaluation, optim::FireflyEvaluation::kEachSweep);
  EXPECT_EQ(s.planner.options.amfa.repair, optim::RepairMemory::kBaldwinian);
  EXPECT_EQ(s.planner.options.fa.evaluation, optim::FireflyEvaluation::kEachSweep);
  EXPECT_EQ(s.planner.options.pso.velocity_limit, optim::PsoVelocityLimit::kHalfRange);
  EXPECT_EQ(s.planner.options.pso.repair, optim::RepairMemory::kBaldwinian);
  EXPECT_EQ(s.planner.options.ga.mutation, optim::GaMutation::kPerBit);
  EXPECT_EQ(s.planner.options.ga.fitness, optim::GaFitness::kInverse);
  const OmplSettings& ompl = s.planner.ompl;
  EXPECT_EQ(ompl.time_limit_s, 2.5);
  EXPECT_EQ(ompl.match_time_of, "pso");
  EXPECT_EQ(ompl.max_states_checked, 200000u);
  EXPECT_TRUE(ompl.simplify);
  EXPECT_EQ(ompl.simplify_share, 0.3);
  EXPECT_EQ(ompl.motion_step_m, 4.0);
  EXPECT_EQ(ompl.safety_margin_m, 2.0);
  EXPECT_EQ(ompl.range_m, 50.0);
  EXPECT_EQ(s.render.camera.azimuth_deg, -45.0);
  EXPECT_EQ(s.render.colormap, "viridis");
  EXPECT_FALSE(s.render.show_contours);
}

TEST(ScenarioLoader, AProfileSetsDefaultsAndTheScenariosKeysOverrideThem) {
  const Scenario paper = parse_scenario(kMinimal, "paper.yaml", ".");
  EXPECT_EQ(paper.planner.profile, planning::PlannerProfile::kPaper);
  planning::PathOptions path;
  optim::AlgorithmOptions options;
  planning::apply_profile(planning::PlannerProfile::kRecommended, path, options);
  // The recommended profile differs from the paper's defaults, or this test could not fail.
  ASSERT_NE(path.operators.contracting_sweeps, paper.path.operators.contracting_sweeps);
  ASSERT_NE(options.pso.max_velocity_fraction, paper.planner.options.pso.max_velocity_fraction);
  ASSERT_NE(options.fa.step, paper.planner.options.fa.step);
  ASSERT_NE(options.fa.alpha, paper.planner.options.fa.alpha);

  const Scenario rec =
      parse_scenario(kMinimal + "planner: {profile: recommended}\n", "rec.yaml", ".");
  EXPECT_EQ(rec.planner.profile, planning::PlannerProfile::kRecommended);
  EXPECT_EQ(rec.path.operators.contracting_sweeps, path.operators.contracting_sweeps);
  EXPECT_EQ(rec.path.operators.contracting_rule, path.operators.contracting_rule);
  EXPECT_EQ(rec.planner.options.amfa.alpha_begin, options.amfa.alpha_begin);
  EXPECT_EQ(rec.planner.options.amfa.update, options.amfa.update);
  EXPECT_EQ(rec.planner.options.pso.max_velocity_fraction, options.pso.max_velocity_fraction);
  EXPECT_EQ(rec.planner.options.fa.step, options.fa.step);
  EXPECT_EQ(rec.planner.options.fa.alpha, options.fa.alpha);
  // Limits are the vehicle's, not the profile's.
  EXPECT_FALSE(rec.path.vehicle.shapes_trajectory());

  const Scenario mixed =
      parse_scenario(kMinimal +
                         "operators: {contracting_sweeps: 2}\n"
                         "planner: {profile: recommended, pso: {inertia: 0.5}, fa: {alpha: 0.1}}\n",
                     "mixed.yaml", ".");
  EXPECT_EQ(mixed.path.operators.contracting_sweeps, 2);
  EXPECT_EQ(mixed.planner.options.fa.alpha, 0.1);
  EXPECT_EQ(mixed.planner.options.fa.step, options.fa.step);
  EXPECT_EQ(mixed.planner.options.pso.inertia, 0.5);
  EXPECT_EQ(mixed.planner.options.pso.max_velocity_fraction, options.pso.max_velocity_fraction);

  // The paper's experiments keep the paper's profile.
  for (const char* file : {"scenarios/paper-exp1.yaml", "scenarios/paper-exp2.yaml"}) {
    EXPECT_EQ(load_scenario(file).planner.profile, planning::PlannerProfile::kPaper) << file;
  }
}

TEST(ScenarioLoader, AProfileGivenToTheLoaderActsAsIfTheFileNamedIt) {
  const LoadOptions recommended{.profile = planning::PlannerProfile::kRecommended};
  const Scenario told =
      parse_scenario(kMinimal + "planner: {profile: paper}\n", "s.yaml", ".", recommended);
  const Scenario named =
      parse_scenario(kMinimal + "planner: {profile: recommended}\n", "s.yaml", ".");
  EXPECT_EQ(told.planner.profile, planning::PlannerProfile::kRecommended);
  EXPECT_EQ(to_yaml(told), to_yaml(named));
  // The file's own keys still win over the profile it is read with.
  const Scenario mixed = parse_scenario(kMinimal + "operators: {contracting_sweeps: 2}\n",
                                        "mixed.yaml", ".", recommended);
  EXPECT_EQ(mixed.path.operators.contracting_sweeps, 2);
  EXPECT_EQ(mixed.planner.options.pso.max_velocity_fraction,
            named.planner.options.pso.max_velocity_fraction);
  // The file's planner.profile is still checked.
  EXPECT_THROW(
      parse_scenario(kMinimal + "planner: {profile: best}\n", "bad.yaml", ".", recommended),
      InputError);
  // And the paper's own experiments read with the paper profile are unchanged.
  const fs::path exp1 = "scenarios/paper-exp1.yaml";
  EXPECT_EQ(to_yaml(load_scenario(exp1, {.profile = planning::PlannerProfile::kPaper})),
            to_yaml(load_scenario(exp1)));
}

TEST(ScenarioLoader, OneWeightFixesTheOtherAndScalarsAreLenient) {
  const Scenario s = load_scenario("tests/data/scenarios/valid/one-weight.yaml");
  EXPECT_EQ(s.path.cost.length_weight, 0.8);
  EXPECT_EQ(s.path.cost.danger_weight, 1.0 - 0.8);
  EXPECT_EQ(s.planner.algorithms, std::vector<std::string>{"pso"});
  EXPECT_EQ(s.planner.evaluations, 1000u);  // "1000.0"
  EXPECT_EQ(s.planner.seed, 7u);            // "+7"
}

TEST(ScenarioLoader, RelativeBathymetryPathResolvesAgainstTheScenarioFolder) {
  const Scenario s = load_scenario("tests/data/scenarios/valid/file-source.yaml");
  const auto& file = std::get<terrain::GridFileSource>(s.bathymetry);
  EXPECT_TRUE(file.path.is_absolute());
  EXPECT_EQ(file.path, fs::path(AUVPLAN_SOURCE_DIR "/tests/data/scenarios/valid/grids/tiny.asc"));
  EXPECT_EQ(file.sign, terrain::ValueSign::kDepth);
  EXPECT_EQ(file.nodata, terrain::NodataPolicy::kFill);
  EXPECT_EQ(s.name, "file source");
}

// The key the reader's "no data" error names exists, with the values it names.
TEST(ScenarioLoader, BathymetryNodataPolicyIsAKeyOfFileSources) {
  const std::string head = kMinimal.substr(0, kMinimal.find("bathymetry"));
  const std::string tail = kMinimal.substr(kMinimal.find("start"));
  const std::string path = AUVPLAN_SOURCE_DIR "/tests/data/scenarios/valid/grids/tiny.asc";
  const Scenario s = parse_scenario(
      head + "bathymetry: {source: file, path: '" + path + "'}\n" + tail, "s.yaml", ".");
  EXPECT_EQ(std::get<terrain::GridFileSource>(s.bathymetry).nodata, terrain::NodataPolicy::kReject);
  try {
    parse_scenario(head + "bathymetry: {source: file, path: '" + path + "', nodata: fil}\n" + tail,
                   "s.yaml", ".");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()),
                ::testing::HasSubstr("bathymetry.nodata: unknown value 'fil' (expected one of: "
                                     "reject, fill)"));
  }
}

TEST(ScenarioLoader, ValidFixturesAndShippedScenariosRoundTrip) {
  std::vector<fs::path> files = yaml_files("tests/data/scenarios/valid");
  const auto shipped = yaml_files("scenarios");
  files.insert(files.end(), shipped.begin(), shipped.end());
  ASSERT_GE(files.size(), 10u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    expect_round_trip(load_scenario(f));
  }
}

TEST(ScenarioLoader, DoublesRoundTripExactly) {
  Scenario s = parse_scenario(kMinimal, "s.yaml", ".");
  s.region.lon_min_deg = 111.0 + 1.0 / 3.0;
  s.start.lon_deg = std::nextafter(s.region.lon_min_deg, 200.0);
  s.start.depth_m = std::nextafter(300.0, 0.0);
  s.goal.depth_m = 0.1 + 0.2;
  s.horizontal_compression = 1852.0 * 60.0 / 1000.0;
  s.path.cost.collision_cost = 1.0e300;
  s.path.cost.length_weight = 1.0 / 7.0;
  s.path.cost.danger_weight = 1.0 - 1.0 / 7.0;
  s.planner.options.amfa.alpha_end = 5e-324;  // the smallest subnormal
  s.render.camera.distance = 2.0 / 3.0;
  const std::string yaml = to_yaml(s);
  EXPECT_NE(yaml.find("lon_min_deg: 111.33333333333333\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("depth_m: 0.30000000000000004\n"), std::string::npos) << yaml;
  expect_round_trip(s);
}

TEST(ScenarioLoader, StringsRoundTripWhateverTheyHold) {
  Scenario s = parse_scenario(kMinimal, "s.yaml", ".");
  s.name = "a \"name\" with \\ and: colon # hash";
  s.description = std::string("tab\there, newline\nthere, bell\a, del\x7f, é, ✓ and 'quotes'");
  expect_round_trip(s);
}

TEST(ScenarioLoader, MissingFileIsReportedWithItsPath) {
  try {
    load_scenario("tests/data/scenarios/no-such-file.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "tests/data/scenarios/no-such-file.yaml: error: cannot read: No such file or directory");
  }
}

TEST(ScenarioLoader, DirectoryIsReportedAsUnreadable) {
  try {
    load_scenario("tests/data/scenarios");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "tests/data/scenarios: error: cannot read: Is a directory");
  }
}

// A FIFO named as the scenario used to block `auvplan check` forever.
TEST(ScenarioLoader, AFifoIsRejectedAtOnce) {
  const fs::path path = fs::temp_directory_path() / ("auvplan-fifo-" + std::to_string(::getpid()));
  fs::remove(path);
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  try {
    load_scenario(path);
    ADD_FAILURE() << "accepted a FIFO";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": error: cannot read: not a regular file");
  }
  fs::remove(path);
}

TEST(ScenarioLoader, UnreadableFileIsReported) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their mode";
  const fs::path path =
      fs::temp_directory_path() / ("auvplan-unreadable-" + std::to_string(::getpid()));
  std::ofstream(path) << kMinimal;
  fs::permissions(path, fs::perms::none);
  try {
    load_scenario(path);
    ADD_FAILURE() << "accepted an unreadable file";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": error: cannot read: Permission denied");
  }
  fs::remove(path);
}

TEST(ScenarioLoader, OversizedFileIsRejectedBeforeParsing) {
  const fs::path path = fs::temp_directory_path() / ("auvplan-big-" + std::to_string(::getpid()));
  {
    std::ofstream out(path);
    out << kMinimal << "description: \"" << std::string(kMaxScenarioBytes, 'x') << "\"\n";
  }
  try {
    load_scenario(path);
    ADD_FAILURE() << "accepted an oversized file";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        path.string() + ": error: cannot read: larger than 1048576 bytes, not a scenario file");
  }
  fs::remove(path);
}

TEST(ScenarioLoader, BathymetryPathThatIsADirectoryIsRejected) {
  const std::string yaml = kMinimal.substr(0, kMinimal.find("bathymetry")) +
                           "bathymetry: {source: file, path: valid}\n" +
                           kMinimal.substr(kMinimal.find("start"));
  try {
    parse_scenario(yaml, "s.yaml", "tests/data/scenarios");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.yaml:2:34: error: bathymetry.path: cannot read '" AUVPLAN_SOURCE_DIR
              "/tests/data/scenarios/valid': Is a directory");
  }
}

TEST(ScenarioLoader, NoSuggestionForAFarOffKey) {
  EXPECT_EQ(
      error_of(kMinimal + "render: {zzzzzz: 1}\n"),
      "s.yaml:5:10: error: render: unknown key 'zzzzzz' (valid keys: width_px, height_px, camera, "
      "vertical_exaggeration, colormap, contour_interval_m, show_contours, featured, other_paths, "
      "width_mm, dpi, formats)");
}

TEST(ScenarioLoader, UnknownKeyIsReportedBeforeAMissingOne) {
  // "strat" is a typo for the missing "start": the typo is the useful message.
  std::string yaml = kMinimal;
  yaml.replace(yaml.find("start"), 5, "strat");
  EXPECT_EQ(error_of(yaml).substr(0, 38), "s.yaml:3:1: error: unknown key 'strat'");
}

TEST(ScenarioLoader, NestedKeyPathsAreNamedInFull) {
  EXPECT_EQ(
      error_of(kMinimal + "render: {camera: {elevation_deg: 91}}\n"),
      "s.yaml:5:34: error: render.camera.elevation_deg: expected a number in [0, 90], got 91");
}

TEST(ScenarioLoader, SeamountTakesNoSecondEnd) {
  std::string synthetic = kMinimal;
  synthetic.replace(synthetic.find("{source: etopo5}"), 16,
                    "{source: synthetic, features: [{kind: seamount, u2: 0.5}]}");
  EXPECT_EQ(
      error_of(synthetic),
      "s.yaml:2:61: error: bathymetry.features[0]: unknown key 'u2' (did you mean 'u'? valid keys "
      "for kind seamount: kind, u, v, height_m, width)");
}

TEST(ScenarioLoader, IntegerLimitsAndNotation) {
  EXPECT_EQ(error_of(kMinimal + "planner: {runs: 99999999999999999999}\n"),
            "s.yaml:5:17: error: planner.runs: expected an integer in [1, 10000], got "
            "99999999999999999999");
  EXPECT_EQ(
      error_of(kMinimal + "planner: {seed: 18446744073709551616}\n"),
      "s.yaml:5:17: error: planner.seed: expected an integer in [0, 18446744073709551615], got "
      "18446744073709551616");
  EXPECT_EQ(error_of(kMinimal + "planner: {seed: 1.5}\n"),
            "s.yaml:5:17: error: planner.seed: expected an integer in [0, 18446744073709551615], "
            "got 1.5");
  EXPECT_EQ(
      error_of(kMinimal + "planner: {population: 0x10}\n"),
      "s.yaml:5:23: error: planner.population: expected an integer in [2, 100000], got '0x10'");
  EXPECT_EQ(
      error_of(kMinimal + "frame: {horizontal_compression: 1e999}\n"),
      "s.yaml:5:33: error: frame.horizontal_compression: expected a number in (0, 1000000], got "
      "'1e999'");
}

TEST(ScenarioLoader, OmplPlannersAndTheirSettings) {
  // Only OMPL planners, no optimizer: valid; "" is how the resolved scenario says "no matching".
  const Scenario s = parse_scenario(
      kMinimal + "planner:\n  algorithms: ompl-bitstar\n  ompl: {match_time_of: \"\"}\n", "s.yaml",
      ".");
  EXPECT_EQ(s.planner.algorithms, std::vector<std::string>{"ompl-bitstar"});
  EXPECT_EQ(s.planner.ompl.match_time_of, "");
  expect_round_trip(s);
  EXPECT_EQ(error_of(kMinimal + "planner:\n  algorithms: [ompl-rrtstar]\n  ompl: {match_time_of: "
                                "ompl-rrtstar}\n"),
            "s.yaml:7:25: error: planner.ompl.match_time_of: expected \"\" or an optimizer of "
            "planner.algorithms (none listed), got 'ompl-rrtstar'");
  EXPECT_EQ(
      error_of(kMinimal + "planner:\n  ompl: {safety_margin_m: -1}\n"),
      "s.yaml:6:27: error: planner.ompl.safety_margin_m: expected a number in [0, 11000], got -1");
  // Every spelling table agrees with the printer: each value prints and reads back.
  for (const auto& [name, value] : optim::option_spellings<optim::RepairMemory>()) {
    Scenario t = s;
    t.planner.options.pso.repair = value;
    t.planner.options.amfa.repair = value;
    EXPECT_NE(to_yaml(t).find("    repair: " + name + "\n"), std::string::npos) << name;
    expect_round_trip(t);
  }
}

TEST(ScenarioLoader, MessagesQuoteControlCharactersAndLongValues) {
  const std::string yaml =
      kMinimal + "render: {colormap: \"a\\tb" + std::string(100, 'c') + "\"}\n";
  EXPECT_EQ(error_of(yaml), "s.yaml:5:20: error: render.colormap: unknown value 'a\\x09b" +
                                std::string(57, 'c') +
                                "...' (expected one of: deep, viridis, cividis, haxby, gray)");
}

TEST(ScenarioLoader, DeeplyNestedInputIsAnErrorNotACrash) {
  for (const std::string& open : {std::string("["), std::string("{a: "), std::string("- ")}) {
    std::string yaml = "region: ";
    for (int i = 0; i < 100000; ++i) yaml += open;
    EXPECT_NE(error_of(yaml).find(": error: invalid YAML: "), std::string::npos) << open;
  }
}

}  // namespace
}  // namespace auvplan::scenario
