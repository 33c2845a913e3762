// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

#include "core/schema.h"

namespace auvplan::optim {

// Options of every optimizer, with the paper's values (Liu et al. 2015, section 5.1) as defaults.
// Each struct's field table (below) states every field's key, range and meaning once; validate()
// walks it and throws std::invalid_argument with "<algo>.<field> must be …, got …". The scenario
// loader, the result files and the docs test walk the same tables.

/// Scaling of AMFA's random step α(t)·s·ε_i (eq. 3; see docs/algorithms.md for measurements).
enum class AmfaStep {
  kLiteral,        // s = r_ij, ε_i,d uniform in [-0.5, 0.5]: eq. (3) read literally
  kPerCoordinate,  // s_d = |x_i,d - x_j,d| per dimension
  kRootD,          // s = r_ij / sqrt(D)
  kFixed,          // s = 1 (the basic FA step, i.e. AMFA without the distance-scaled step)
};

/// Sign of the attraction term.
enum class AttractionSign {
  kTowards,  // β·(x_j - x_i): move towards the brighter firefly (eq. 1, and what the text means)
  kLiteral,  // β·(x_i - x_j): eq. (3) as printed, which pushes away
};

/// Distance used in β = β0·exp(-γ r²).
enum class DistanceMetric {
  kRaw,         // Euclidean distance on raw coordinates (the paper's definition)
  kNormalized,  // Euclidean distance with each coordinate divided by its range, divided by sqrt(D)
};

/// What the brightest firefly does (it has nobody to follow).
enum class BrightestMove {
  kRandomWalk,  // α(t)·(mean distance to the swarm)·ε, accepted under AFS like any other move
  kStay,        // does not move
};

/// When a firefly's new position is evaluated (the paper does not say; see docs/algorithms.md).
enum class FireflyEvaluation {
  kEachMove,   // every move towards one brighter firefly is a candidate, evaluated on its own
  kEachSweep,  // the moves towards all brighter fireflies are chained, then evaluated once
               // (Yang's reference code; m evaluations per generation)
};

/// Scale of basic FA's random step α·ε_d, ε_d uniform in [−0.5, 0.5] (eq. 1).
enum class FaStep {
  kFixed,  // α·ε_d: α in the coordinates' own units (the paper's FA; ±0.5 m at α = 1)
  kRange,  // α·(upper_d − lower_d)·ε_d: α as a fraction of each coordinate's range, so the step
           // means the same on a 5 km ridge and a 5,000 km transit (Yang 2010, "α·ε·L")
};

/// Which positions and costs a firefly is attracted to within one generation (the paper does not
/// say; DESIGN item 16, measured in docs/algorithms.md).
enum class AmfaUpdate {
  kGaussSeidel,  // sorted brightest-first, each firefly sees the others as already moved in this
                 // generation (the brighter ones have moved before it)
  kJacobi,       // synchronous: every firefly is attracted to the others' positions and costs at
                 // the start of the generation (its own position still changes under AFS)
};

/// Fitness transform that turns costs into roulette-wheel weights (roulette needs "bigger is
/// better").
enum class GaFitness {
  kWindowing,  // w_i = f_worst - f_i over the current population (scale-free; worst gets 0)
  kInverse,    // w_i = 1 / (1 + f_i - f_best)
};

/// What pm of the GA is the probability of (section 5.1: "p_m = 1/n, and n was the dimension of the
/// optimization function"; both readings are measured in docs/algorithms.md).
enum class GaMutation {
  kPerBit,       // every bit flips independently with probability pm (~bits·D·pm flips per child)
  kPerVariable,  // every variable mutates with probability pm: one uniformly chosen bit of it flips
};

/// What Vmax_d of PSO is a fraction of (section 5.1: "V_max = X_max", stated for ranges symmetric
/// about 0, where the two readings agree).
enum class PsoVelocityLimit {
  kMagnitude,  // max(|lower_d|, |upper_d|): the bound's largest magnitude
  kHalfRange,  // (upper_d − lower_d) / 2: half the range, independent of where 0 lies
};

/// What an optimizer keeps when the problem's improve() hook repairs a candidate (path planning's
/// excluding and contracting operators, eqs. 9–10).
enum class RepairMemory {
  kLamarckian,  // the repaired point replaces the candidate (position and memories)
  kBaldwinian,  // the candidate keeps its own coordinates and takes the repaired point's cost; the
                // run's best point is still the repaired one (the Evaluator records it)
};

struct FaOptions {
  double beta0 = 1.0;  // maximum attraction β0, > 0
  double gamma = 1.0;  // absorption coefficient γ, >= 0
  double alpha = 1.0;  // random step α, >= 0; the step is α·(rand − 0.5) per dimension (eq. 1)
  DistanceMetric distance = DistanceMetric::kRaw;
  FireflyEvaluation evaluation = FireflyEvaluation::kEachMove;  // when a move is evaluated
  FaStep step = FaStep::kFixed;                                 // what α is measured in
  void validate() const;
};

struct AmfaOptions {
  double beta0 = 1.0;        // maximum attraction β0, > 0
  double gamma_begin = 1.0;  // γ_b of eq. (4), >= 0
  double gamma_end = 2.0;    // γ_e of eq. (4), >= 0
  double alpha_begin = 2.0;  // α_b of eq. (4), >= 0
  double alpha_end = 0.8;    // α_e of eq. (4), >= 0
  AmfaStep step = AmfaStep::kPerCoordinate;
  AttractionSign attraction = AttractionSign::kTowards;
  DistanceMetric distance = DistanceMetric::kRaw;
  bool autonomous_flight = true;  // AFS: keep a move only if it improves the firefly's cost
  BrightestMove brightest = BrightestMove::kRandomWalk;
  FireflyEvaluation evaluation = FireflyEvaluation::kEachMove;  // when a move is evaluated
  RepairMemory repair = RepairMemory::kLamarckian;  // what a firefly keeps of a repaired candidate
  AmfaUpdate update = AmfaUpdate::kGaussSeidel;     // update order within a generation
  void validate() const;
};

struct PsoOptions {
  double inertia = 0.729;    // ω, in [0, 1]
  double cognitive = 1.494;  // c1, >= 0
  double social = 1.494;     // c2, >= 0
  // Vmax per dimension as a fraction of velocity_limit's reference, by default max(|lower|,
  // |upper|) (= the paper's Vmax = Xmax on its symmetric ranges; the max keeps Vmax > 0 for a range
  // like depth [-3000, 0]), > 0. Path planning needs far less (docs/algorithms.md, "Path problem")
  double max_velocity_fraction = 1.0;
  PsoVelocityLimit velocity_limit = PsoVelocityLimit::kMagnitude;  // what Vmax is a fraction of
  RepairMemory repair = RepairMemory::kLamarckian;  // what a particle keeps of a repaired candidate
  void validate() const;
};

struct GaOptions {
  int bits_per_variable = 20;   // binary encoding resolution, in [2, 52]
  double crossover_rate = 0.6;  // pc, single-point crossover, in [0, 1]
  double mutation_rate = 0.0;   // pm per bit or per variable (see mutation); 0 means 1/n, n = D
  GaMutation mutation = GaMutation::kPerVariable;  // what pm is the probability of (see docs)
  bool elitism = true;  // keep the best individual (the paper does not say; see docs)
  GaFitness fitness = GaFitness::kWindowing;  // cost → roulette weight (see docs/algorithms.md)
  void validate() const;
};

/// Everything an optimizer needs besides the problem and the budget.
struct AlgorithmOptions {
  int population = 40;  // fireflies / particles / individuals, >= 2
  AmfaOptions amfa;
  FaOptions fa;
  PsoOptions pso;
  GaOptions ga;
  void validate() const;
};

// Field tables: key (as in scenario files, under planner.), member, range, meaning; the member's
// initialiser is the default. Enumerations are spelled as in optim/option_spellings.h.

/// The fields of AmfaOptions, named "amfa".
const schema::Table<AmfaOptions>& amfa_fields();
/// The fields of FaOptions, named "fa".
const schema::Table<FaOptions>& fa_fields();
/// The fields of PsoOptions, named "pso".
const schema::Table<PsoOptions>& pso_fields();
/// The fields of GaOptions, named "ga".
const schema::Table<GaOptions>& ga_fields();
/// Every field of AlgorithmOptions: population, then amfa.*, fa.*, pso.*, ga.* (the per-algorithm
/// tables nested under their ids); unnamed, so messages read "population …", "pso.inertia …".
const schema::Table<AlgorithmOptions>& algorithm_fields();

}  // namespace auvplan::optim
