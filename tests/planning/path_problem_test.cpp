// SPDX-License-Identifier: MIT
#include "planning/path_problem.h"
#include "planning/path_geo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/rng.h"
#include "test_terrains.h"

namespace auvplan::planning {
namespace {

using testing::bumpy_terrain;
using testing::flat_terrain;
using testing::ridge_terrain;

PathOptions small_options(int n, int m, double clearance = 10.0) {
  PathOptions o;
  o.route_points = n;
  o.cost.samples_per_segment = m;
  o.vehicle.min_clearance_m = clearance;
  return o;
}

std::string validate_message(const PathOptions& o) {
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PathOptions, DefaultsAreValid) { EXPECT_EQ(validate_message(PathOptions{}), ""); }

TEST(PathOptions, ValidateNamesFieldRuleAndValue) {
  PathOptions o;
  o.route_points = 0;
  EXPECT_EQ(validate_message(o), "route_points must be in [1, 10000], got 0");
  o = {};
  o.cost.length_weight = 0.7;
  EXPECT_EQ(validate_message(o),
            "cost.length_weight + cost.danger_weight must be 1 (eq. 6), got 0.7 + 0.5 = 1.2");
  o = {};
  o.cost.length_weight = 1.0;
  o.cost.danger_weight = 0.0;
  EXPECT_EQ(validate_message(o), "cost.danger_weight must be in (0, 1], got 0");
  o = {};
  o.cost.samples_per_segment = 0;
  EXPECT_EQ(validate_message(o), "cost.samples_per_segment must be in [1, 10000], got 0");
  o = {};
  o.cost.collision_cost = -1.0;
  EXPECT_EQ(validate_message(o), "cost.collision_cost must be >= 0 (0 = automatic), got -1");
  o = {};
  o.vehicle.min_clearance_m = -3.0;
  EXPECT_EQ(validate_message(o), "vehicle.min_clearance_m must be >= 0, got -3");
  o = {};
  o.vehicle.max_depth_m = -1.5;
  EXPECT_EQ(validate_message(o), "vehicle.max_depth_m must be >= 0 (0 = no limit), got -1.5");
  o = {};
  o.operators.resistance = 1.0;
  EXPECT_EQ(validate_message(o), "operators.resistance must be in (0, 1), got 1");
  o = {};
  o.operators.contracting_sweeps = 0;
  EXPECT_EQ(validate_message(o), "operators.contracting_sweeps must be in [1, 1000], got 0");
  o = {};
  o.vehicle.max_pitch_deg = 90.0;
  EXPECT_EQ(validate_message(o), "vehicle.max_pitch_deg must be in [0, 90) (0 = no limit), got 90");
  o = {};
  o.vehicle.min_turn_radius_m = -1.0;
  EXPECT_EQ(validate_message(o), "vehicle.min_turn_radius_m must be >= 0 (0 = no limit), got -1");
  o = {};
  o.vehicle.max_depth_m = 300.0;
  o.vehicle.min_depth_m = 300.0;
  EXPECT_EQ(validate_message(o),
            "vehicle.min_depth_m must be < vehicle.max_depth_m (300), got 300");
  o = {};
  o.vehicle.speed_m_s = -2.0;
  EXPECT_EQ(validate_message(o), "vehicle.speed_m_s must be >= 0 (0 = unknown), got -2");
}

TEST(PathProblem, BoundsAreRegionBoxAndDepthRange) {
  const auto terrain = flat_terrain(800.0);
  const PathProblem p(terrain, {-4000, 0, -300}, {4000, 0, -300}, small_options(3, 4));
  const auto& b = p.bounds();
  ASSERT_EQ(b.dimension(), 9u);
  const terrain::Rect region = terrain.region();
  EXPECT_DOUBLE_EQ(b.lower[0], region.x_min);
  EXPECT_DOUBLE_EQ(b.upper[0], region.x_max);
  EXPECT_DOUBLE_EQ(b.lower[4], region.y_min);
  EXPECT_DOUBLE_EQ(b.upper[4], region.y_max);
  EXPECT_DOUBLE_EQ(b.lower[8], -800.0);
  EXPECT_DOUBLE_EQ(b.upper[8], 0.0);

  PathOptions limited = small_options(3, 4);
  limited.vehicle.max_depth_m = 500.0;
  const PathProblem q(terrain, {-4000, 0, -300}, {4000, 0, -300}, limited);
  EXPECT_DOUBLE_EQ(q.bounds().lower[2], -500.0);
}

// Worked by hand: flat seabed at −100 m, clearance 10 m, one route point P1 = (1000, 0, −200) below
// the seabed, m = 1 evaluating point per segment (the segment midpoints).
//   S = (0, 0, −50), P1 = (1000, 0, −200), G = (2000, 0, −50).
//   E_L = 2·√(1000² + 150²) = 2022.375…; k1 = 1 (P1); midpoints (500, 0, −125) and (1500, 0, −125)
//   are both below −90: k2 = 2. With C = 1000 and ω1 = ω2 = 0.5: E = 0.5·E_L + 0.5·3000.
TEST(PathProblem, CostTermsMatchHandComputation) {
  const auto terrain = flat_terrain(100.0);
  PathOptions o = small_options(1, 1);
  o.cost.collision_cost = 1000.0;
  const PathProblem p(terrain, {0, 0, -50}, {2000, 0, -50}, o);
  const std::vector<double> x = {1000, 0, -200};
  const CostTerms t = p.cost_terms(x);
  const double length = 2.0 * std::sqrt(1000.0 * 1000.0 + 150.0 * 150.0);
  EXPECT_DOUBLE_EQ(t.length, length);
  EXPECT_EQ(t.route_points_inside, 1);
  EXPECT_EQ(t.evaluating_points_inside, 2);
  EXPECT_DOUBLE_EQ(t.danger, 3000.0);
  EXPECT_DOUBLE_EQ(t.total, 0.5 * length + 0.5 * 3000.0);
  EXPECT_DOUBLE_EQ(p.evaluate(x), t.total);
  EXPECT_DOUBLE_EQ(p.length(x), length);

  // Lift P1 to −80 (10 m clearance from −100 is −90): P1 is clear, and so are the midpoints at
  // z = −65. Unequal weights: E = 0.3·E_L.
  o.cost.length_weight = 0.3;
  o.cost.danger_weight = 0.7;
  const PathProblem q(terrain, {0, 0, -50}, {2000, 0, -50}, o);
  const std::vector<double> y = {1000, 0, -80};
  const CostTerms u = q.cost_terms(y);
  EXPECT_EQ(u.route_points_inside, 0);
  EXPECT_EQ(u.evaluating_points_inside, 0);
  EXPECT_DOUBLE_EQ(u.total, 0.3 * 2.0 * std::sqrt(1000.0 * 1000.0 + 30.0 * 30.0));
}

TEST(PathProblem, EvaluatingPointsAreInteriorAndEvenlySpaced) {
  // Seabed far below; only a 520 m depth limit can be hit. S and G at −400, P1 at −650 (too deep:
  // k1 = 1). With m = 4 the evaluating points sit at t = 0.2, 0.4, 0.6, 0.8 of each segment, at
  // z = −450, −500, −550, −600 on the way down and the same on the way up: two per segment are
  // deeper than the limit, k2 = 4.
  const auto terrain = flat_terrain(1000.0);
  PathOptions o = small_options(1, 4);
  o.vehicle.max_depth_m = 520.0;
  o.cost.collision_cost = 1.0;
  const PathProblem p(terrain, {0, 0, -400}, {2000, 0, -400}, o);
  const CostTerms t = p.cost_terms(std::vector<double>{1000, 0, -650});
  EXPECT_EQ(t.route_points_inside, 1);
  EXPECT_EQ(t.evaluating_points_inside, 4);
}

TEST(PathProblem, AutomaticCollisionCostExceedsAnyDetour) {
  const auto terrain = ridge_terrain();
  const PathOptions o = small_options(6, 5);
  const PathProblem p(terrain, {-4000, 0, -300}, {4000, 0, -300}, o);
  const auto& b = p.bounds();
  const double dx = b.upper[0] - b.lower[0], dy = b.upper[1] - b.lower[1],
               dz = b.upper[2] - b.lower[2];
  const double longest = 7.0 * std::sqrt(dx * dx + dy * dy + dz * dz);
  EXPECT_GT(o.cost.danger_weight * p.collision_cost(), o.cost.length_weight * longest);

  // Empirically: the worst collision-free zig-zag corner to corner costs less than a straight line
  // with one evaluating point in the ridge.
  std::vector<double> zigzag;
  for (int i = 0; i < 6; ++i) {
    zigzag.push_back(i % 2 ? b.upper[0] : b.lower[0]);
    zigzag.push_back(i % 2 ? b.upper[1] : b.lower[1]);
    zigzag.push_back(-5.0);
  }
  const CostTerms clear = p.cost_terms(zigzag);
  ASSERT_EQ(clear.route_points_inside + clear.evaluating_points_inside, 0);
  const CostTerms straight = p.cost_terms(p.straight_line());
  ASSERT_GT(straight.route_points_inside + straight.evaluating_points_inside, 0);
  EXPECT_GT(straight.total, clear.total);
}

TEST(PathProblem, DecodeAddsEndpointsAndStraightLineIsEven) {
  const auto terrain = flat_terrain();
  const PathProblem p(terrain, {-3000, -300, -100}, {3000, 300, -400}, small_options(2, 3));
  const auto x = p.straight_line();
  const auto path = p.decode(x);
  ASSERT_EQ(path.size(), 4u);
  EXPECT_DOUBLE_EQ(path[0].x, -3000);
  EXPECT_DOUBLE_EQ(path[1].x, -1000);
  EXPECT_DOUBLE_EQ(path[2].y, 100);
  EXPECT_DOUBLE_EQ(path[2].z, -300);
  EXPECT_DOUBLE_EQ(path[3].z, -400);
  EXPECT_NEAR(planning_length(path), std::sqrt(6000.0 * 6000 + 600 * 600 + 300 * 300), 1e-9);
  EXPECT_THROW((void)p.decode(std::vector<double>(5)), std::invalid_argument);
}

TEST(PathLength, FrameLengthUndoesHorizontalCompressionOnly) {
  const std::vector<LocalPoint> path = {{0, 0, 0}, {30, 40, 0}, {30, 40, -120}};
  EXPECT_DOUBLE_EQ(planning_length(path), 50.0 + 120.0);
  // Horizontal 50 planning units × 100 = 5000 m, vertical 120 m unchanged.
  EXPECT_DOUBLE_EQ(frame_length_km(path, 100.0), (5000.0 + 120.0) / 1000.0);
}

// The cost skips the bicubic lookup above a per-cell upper bound of the seabed: the bound must hold
// everywhere, including outside the grid (where the terrain clamps), and be reasonably tight.
TEST(Obstacles, CellBoundIsAnUpperBoundOfTheSeabed) {
  for (const auto& terrain : {bumpy_terrain(), ridge_terrain(100.0)}) {
    const Obstacles obstacles(terrain, VehicleLimits{});
    const auto& g = terrain.grid();
    Rng rng(3);
    double worst_gap = 0.0;
    for (int k = 0; k < 200000; ++k) {
      const double x = rng.uniform(g.x0 - 500.0, g.x_max() + 500.0);
      const double y = rng.uniform(g.y0 - 500.0, g.y_max() + 500.0);
      const double z = terrain.elevation(x, y);
      const double bound = obstacles.cell_max_elevation(x, y);
      ASSERT_LE(z, bound) << x << " " << y;
      worst_gap = std::max(worst_gap, bound - z);
    }
    // Tight: the bound of a cell is within a fraction of the relief, not the whole range.
    EXPECT_LT(obstacles.cell_max_elevation(0.0, 0.0) - terrain.elevation(0.0, 0.0), 300.0);
    // And the skip never changes the obstacle test: compare with the plain definition.
    const double clearance = 20.0;
    VehicleLimits v;
    v.min_clearance_m = clearance;
    const Obstacles with_clearance(terrain, v);
    for (int k = 0; k < 200000; ++k) {
      const double x = rng.uniform(g.x0, g.x_max()), y = rng.uniform(g.y0, g.y_max());
      const double z = rng.uniform(terrain.min_elevation() - 10.0, 10.0);
      const bool plain = z > 0.0 || z < terrain.elevation(x, y) + clearance;
      ASSERT_EQ(with_clearance.inside(x, y, z), plain) << x << " " << y << " " << z;
    }
  }
}

// An obstacle test made from another one of the same seabed (what the OMPL peers do to add their
// margin) shares its seabed bounds and answers exactly as one built from the terrain.
TEST(Obstacles, SharingTheSeabedBoundsAnswersAsBuildingThem) {
  const auto terrain = bumpy_terrain();
  VehicleLimits base;
  base.min_clearance_m = 10.0;
  VehicleLimits other;
  other.min_clearance_m = 31.0;
  other.min_depth_m = 40.0;
  other.max_depth_m = 1400.0;
  const Obstacles first(terrain, base);
  const Obstacles shared(first, other);
  const Obstacles built(terrain, other);
  const auto& g = terrain.grid();
  Rng rng(41);
  int inside = 0;
  for (int k = 0; k < 100000; ++k) {
    const double x = rng.uniform(g.x0 - 200.0, g.x_max() + 200.0);
    const double y = rng.uniform(g.y0 - 200.0, g.y_max() + 200.0);
    const double z = rng.uniform(-1600.0, 0.0);
    ASSERT_EQ(shared.inside(x, y, z), built.inside(x, y, z)) << x << " " << y << " " << z;
    inside += built.inside(x, y, z) ? 1 : 0;
  }
  // Both answers occur, so the comparison could have failed either way.
  EXPECT_GT(inside, 10000);
  EXPECT_LT(inside, 90000);
  EXPECT_EQ(shared.clearance(), 31.0);
  EXPECT_EQ(shared.z_ceiling(), -40.0);
}

// Excluding operator: randomised property test on a curved seabed, with the points drawn inside the
// seabed or the clearance band, and some clear of it.
TEST(ExcludingOperator, MovesEveryInsidePointOutAndLeavesOutsidePointsAlone) {
  const auto terrain = bumpy_terrain();
  const PathOptions o = small_options(1, 1, 25.0);
  ASSERT_LT(terrain.max_elevation() + 25.0, 0.0) << "the fixture must leave water above everything";
  const PathProblem p(terrain, {-4000, -4000, -1400}, {4000, 4000, -1400}, o);
  const auto& b = p.bounds();
  Rng rng(7);
  int inside = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    double x = rng.uniform(b.lower[0], b.upper[0]);
    double y = rng.uniform(b.lower[1], b.upper[1]);
    const double seabed = terrain.elevation(x, y);
    double z = std::max(b.lower[2], seabed + rng.uniform(-400.0, 60.0));
    const double x0 = x, y0 = y, z0 = z;
    const bool was_inside = p.obstacles().inside(x, y, z);
    inside += was_inside;
    EXPECT_TRUE(p.exclude_point(x, y, z)) << x0 << " " << y0 << " " << z0;
    EXPECT_FALSE(p.obstacles().inside(x, y, z)) << x0 << " " << y0 << " " << z0;
    EXPECT_GE(x, b.lower[0]);
    EXPECT_LE(x, b.upper[0]);
    EXPECT_GE(y, b.lower[1]);
    EXPECT_LE(y, b.upper[1]);
    EXPECT_GE(z, b.lower[2]);
    EXPECT_LE(z, b.upper[2]);
    if (!was_inside) {
      EXPECT_EQ(x, x0);
      EXPECT_EQ(y, y0);
      EXPECT_EQ(z, z0);
    }
  }
  EXPECT_GT(inside, 2000);  // the test exercised the operator, not only the no-op
}

TEST(ExcludingOperator, MovesAlongTheNormalOnAPlane) {
  // A plane z = −500 + 0.2·x: the normal is (−0.2, 0, 1)/√1.04. A point 104 m below the clearance
  // surface (clearance 0) moves 104·n_z along n and lands on the plane (exactly, as it is planar).
  const auto terrain = testing::make_terrain([](double x, double) { return -500.0 + 0.2 * x; });
  PathOptions o = small_options(1, 1, 0.0);
  const PathProblem p(terrain, {-4000, 0, -1300}, {4000, 0, -300}, o);
  double x = 0.0, y = 100.0, z = -604.0;
  ASSERT_TRUE(p.exclude_point(x, y, z));
  const double nz = 1.0 / std::sqrt(1.04);
  EXPECT_NEAR(x, -0.2 * 104.0 * nz * nz, 1e-6);
  EXPECT_NEAR(y, 100.0, 1e-9);
  EXPECT_NEAR(z, -604.0 + 104.0 * nz * nz, 1e-6);
  EXPECT_NEAR(z, terrain.elevation(x, y), 1e-5);
}

TEST(ExcludingOperator, DepthLimitPushesUp) {
  const auto terrain = flat_terrain(2000.0);
  PathOptions o = small_options(1, 1);
  o.vehicle.max_depth_m = 600.0;
  const PathProblem p(terrain, {-4000, 0, -300}, {4000, 0, -300}, o);
  double x = 10, y = 20, z = -600.5;
  ASSERT_TRUE(p.obstacles().inside(x, y, z));
  EXPECT_TRUE(p.exclude_point(x, y, z));
  EXPECT_GE(z, -600.0);
  EXPECT_LT(z, -599.99);
}

double total_length(const PathProblem& p, const std::vector<double>& x) { return p.length(x); }

// Contracting operator: randomised property test. Random paths over a ridge (many points inside
// it): contracting never lengthens the path, and a point either stays where it was or ends outside
// every obstacle, so no point is moved into one.
TEST(ContractingOperator, NeverLengthensAndNeverMovesAPointIntoAnObstacle) {
  const auto terrain = ridge_terrain(150.0);
  Rng rng(11);
  // 30 option sets × 10 random paths (building a problem costs more than contracting a path).
  for (int set = 0; set < 30; ++set) {
    PathOptions o = small_options(1 + static_cast<int>(rng.below(40)), 3, 20.0);
    o.operators.resistance = rng.uniform(0.01, 0.99);
    o.operators.contracting_sweeps = 1 + static_cast<int>(rng.below(3));
    if (set % 2 == 1) o.operators.contracting_rule = ContractingRule::kMidpointFraction;
    const PathProblem p(terrain, {-5000, -2000, -400}, {5000, 2500, -200}, o);
    const auto& b = p.bounds();
    for (int trial = 0; trial < 10; ++trial) {
      std::vector<double> x(b.dimension());
      for (std::size_t d = 0; d < x.size(); ++d) x[d] = rng.uniform(b.lower[d], b.upper[d]);
      const std::vector<double> before = x;
      const double before_length = total_length(p, x);
      p.contract(x);
      EXPECT_LE(total_length(p, x), before_length * (1.0 + 1e-12) + 1e-9) << set << "/" << trial;
      for (std::size_t i = 0; i < x.size(); i += 3) {
        const bool moved =
            x[i] != before[i] || x[i + 1] != before[i + 1] || x[i + 2] != before[i + 2];
        if (moved) {
          EXPECT_FALSE(p.obstacles().inside(x[i], x[i + 1], x[i + 2])) << set << "/" << trial;
        }
        for (std::size_t d = i; d < i + 3; ++d) {
          EXPECT_GE(x[d], b.lower[d]);
          EXPECT_LE(x[d], b.upper[d]);
        }
      }
    }
  }
}

TEST(ContractingOperator, ManySweepsPerCallEqualOneSweepPerCallBitForBit) {
  // operators.contracting_sweeps: S is S sequential sweeps, each starting from the route the last
  // one left, bit for bit, including the moves an obstacle halves or refuses (a ridge across the
  // line and random paths make both happen); any reordering of the sweeps must keep this.
  const auto terrain = ridge_terrain(150.0);
  Rng rng(29);
  for (const int points : {1, 2, 3, 7, 30}) {
    for (const int sweeps : {2, 3, 10, 41}) {
      PathOptions many = small_options(points, 3, 20.0);
      many.operators.contracting_sweeps = sweeps;
      PathOptions one = many;
      one.operators.contracting_sweeps = 1;
      const PathProblem p_many(terrain, {-5000, -2000, -400}, {5000, 2500, -200}, many);
      const PathProblem p_one(terrain, {-5000, -2000, -400}, {5000, 2500, -200}, one);
      const auto& b = p_one.bounds();
      for (int trial = 0; trial < 20; ++trial) {
        std::vector<double> x(b.dimension());
        for (std::size_t d = 0; d < x.size(); ++d) x[d] = rng.uniform(b.lower[d], b.upper[d]);
        std::vector<double> y = x;
        p_many.contract(x);
        for (int s = 0; s < sweeps; ++s) p_one.contract(y);
        ASSERT_EQ(x, y) << points << " points, " << sweeps << " sweeps, trial " << trial;
      }
    }
  }
}

TEST(ContractingOperator, SequentialSweepStraightensAZigZag) {
  const auto terrain = flat_terrain(2000.0);
  PathOptions o = small_options(9, 3);
  o.operators.resistance = 0.9553;
  const PathProblem p(terrain, {-4000, 0, -500}, {4000, 0, -500}, o);
  std::vector<double> x;
  for (int i = 0; i < 9; ++i) {
    x.push_back(-4000.0 + 800.0 * (i + 1));
    x.push_back(i % 2 ? 1500.0 : -1500.0);
    x.push_back(i % 2 ? -200.0 : -900.0);
  }
  double length = p.length(x);
  for (int sweep = 0; sweep < 200; ++sweep) {
    p.contract(x);
    const double next = p.length(x);
    EXPECT_LE(next, length + 1e-9);
    length = next;
  }
  // Converges to the straight line (slowly: k = 0.9553 over-relaxes, each sweep shrinks the
  // deviation by about 0.91).
  EXPECT_NEAR(length, 8000.0, 1e-3);
}

// The two readings of k (docs/algorithms.md): one sweep of eq. (10) as printed at the paper's
// k = 0.9553 moves each point to M − 0.91·(P − M) (M the neighbours' midpoint), so a random
// zig-zag comes out larger; the fraction-to-midpoint reading removes most of it in one sweep.
TEST(ContractingOperator, OneSweepAsPrintedGrowsARandomZigZagTheMidpointReadingShrinksIt) {
  const auto terrain = flat_terrain(2000.0);
  auto rms_offset = [](const std::vector<double>& x) {
    double s = 0.0;
    for (std::size_t i = 1; i < x.size(); i += 3) s += x[i] * x[i];
    return std::sqrt(s / static_cast<double>(x.size() / 3));
  };
  // Mean over 50 random zig-zags of the RMS offset from the straight line after one sweep over the
  // RMS offset before (scripts/contracting_sweeps.py: 1.08 and 0.56).
  double ratio[2] = {0.0, 0.0};
  Rng rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> zigzag;
    for (int i = 0; i < 30; ++i) {
      zigzag.push_back(-4000.0 + 8000.0 * (i + 1) / 31.0);
      zigzag.push_back(rng.uniform(-300.0, 300.0));
      zigzag.push_back(-500.0);
    }
    for (const ContractingRule rule :
         {ContractingRule::kPairSum, ContractingRule::kMidpointFraction}) {
      PathOptions o = small_options(30, 3);
      o.operators.resistance = 0.9553;
      o.operators.contracting_rule = rule;
      const PathProblem p(terrain, {-4000, 0, -500}, {4000, 0, -500}, o);
      std::vector<double> x = zigzag;
      p.contract(x);
      ratio[rule == ContractingRule::kPairSum ? 0 : 1] += rms_offset(x) / rms_offset(zigzag) / 50.0;
    }
  }
  EXPECT_GT(ratio[0], 1.0);  // eq. (10) as printed: larger
  EXPECT_LT(ratio[1], 0.7);  // the midpoint reading: most of it gone
}

TEST(ContractingOperator, KeepsAPointOnTheSafeSideOfARidge) {
  // Start and goal low on both flanks, P1 above the crest (−100 m, clearance 20): the full step
  // (to z = −268) and its halves (−144, −82) would end in the clearance band; the eighth (−51) is
  // safe and is taken. Repeating never pulls the point into the rock.
  const auto terrain = ridge_terrain(100.0);
  PathOptions o = small_options(1, 3, 20.0);
  const PathProblem p(terrain, {-3000, 0, -150}, {3000, 0, -150}, o);
  std::vector<double> x = {0.0, 0.0, -20.0};
  p.contract(x);
  EXPECT_NEAR(x[2], -20.0 - 0.9553 * 260.0 / 8.0, 1e-9);
  for (int i = 0; i < 20; ++i) {
    p.contract(x);
    EXPECT_FALSE(p.obstacles().inside(x[0], x[1], x[2]));
  }
  EXPECT_LT(x[2], -60.0);
}

TEST(PathProblem, ImproveAppliesEnabledOperatorsOnly) {
  const auto terrain = flat_terrain(500.0);
  PathOptions o = small_options(3, 3);
  o.operators.excluding = false;
  o.operators.contracting = false;
  const PathProblem none(terrain, {-4000, 0, -100}, {4000, 0, -100}, o);
  EXPECT_FALSE(none.has_improve());
  std::vector<double> x = {-2000, 0, -495, 0, 500, -300, 2000, 0, -499};
  std::vector<double> y = x;
  none.improve(y);
  EXPECT_EQ(x, y);

  o.operators.excluding = true;
  const PathProblem exclude_only(terrain, {-4000, 0, -100}, {4000, 0, -100}, o);
  EXPECT_TRUE(exclude_only.has_improve());
  y = x;
  exclude_only.improve(y);
  EXPECT_GE(y[2], -490.0);
  EXPECT_EQ(y[3], 0.0);  // the middle point was clear: untouched
  EXPECT_EQ(y[4], 500.0);
  EXPECT_GE(y[8], -490.0);
}

}  // namespace
}  // namespace auvplan::planning
