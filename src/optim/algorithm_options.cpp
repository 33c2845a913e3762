// SPDX-License-Identifier: MIT
#include "optim/algorithm_options.h"

#include "optim/option_spellings.h"

namespace auvplan::optim {

using schema::above;
using schema::at_least;
using schema::choice;
using schema::closed;
using schema::flag;
using schema::number;

const schema::Table<AmfaOptions>& amfa_fields() {
  using O = AmfaOptions;
  static const schema::Table<O> kTable{
      "amfa",
      {number("beta0", &O::beta0, above(0), "maximum attraction β0"),
       number("gamma_begin", &O::gamma_begin, at_least(0), "γ_b of eq. (4)"),
       number("gamma_end", &O::gamma_end, at_least(0), "γ_e of eq. (4)"),
       number("alpha_begin", &O::alpha_begin, at_least(0), "α_b of eq. (4)"),
       number("alpha_end", &O::alpha_end, at_least(0), "α_e of eq. (4)"),
       choice("step", &O::step, option_spellings<AmfaStep>(), "scaling of the random step"),
       choice("attraction", &O::attraction, option_spellings<AttractionSign>(),
              "sign of the attraction term"),
       choice("distance", &O::distance, option_spellings<DistanceMetric>(),
              "distance in β = β0·exp(−γr²)"),
       flag("autonomous_flight", &O::autonomous_flight,
            "AFS: keep a move only if it improves the firefly"),
       choice("brightest", &O::brightest, option_spellings<BrightestMove>(),
              "what the brightest firefly does"),
       choice("evaluation", &O::evaluation, option_spellings<FireflyEvaluation>(),
              "when a move is evaluated"),
       choice("repair", &O::repair, option_spellings<RepairMemory>(),
              "what a firefly keeps of a repaired candidate"),
       // Added after result files that must stay as they were: written only when not the
       // default (schema::FieldInfo::sparse).
       choice("update", &O::update, option_spellings<AmfaUpdate>(),
              "update order within a generation")
           .written_when_set()}};
  return kTable;
}

const schema::Table<FaOptions>& fa_fields() {
  using O = FaOptions;
  static const schema::Table<O> kTable{
      "fa",
      {number("beta0", &O::beta0, above(0), "maximum attraction β0"),
       number("gamma", &O::gamma, at_least(0), "absorption coefficient γ"),
       number("alpha", &O::alpha, at_least(0), "random step α"),
       choice("distance", &O::distance, option_spellings<DistanceMetric>(),
              "distance in β = β0·exp(−γr²)"),
       choice("evaluation", &O::evaluation, option_spellings<FireflyEvaluation>(),
              "when a move is evaluated"),
       // Added after result files that must stay as they were (see amfa.update).
       choice("step", &O::step, option_spellings<FaStep>(), "what the random step α is measured in")
           .written_when_set()}};
  return kTable;
}

const schema::Table<PsoOptions>& pso_fields() {
  using O = PsoOptions;
  static const schema::Table<O> kTable{
      "pso",
      {number("inertia", &O::inertia, closed(0, 1), "ω"),
       number("cognitive", &O::cognitive, at_least(0), "c1"),
       number("social", &O::social, at_least(0), "c2"),
       number("max_velocity_fraction", &O::max_velocity_fraction, above(0),
              "Vmax of each coordinate as a fraction of the velocity_limit reference"),
       choice("velocity_limit", &O::velocity_limit, option_spellings<PsoVelocityLimit>(),
              "what Vmax is a fraction of"),
       choice("repair", &O::repair, option_spellings<RepairMemory>(),
              "what a particle keeps of a repaired candidate")}};
  return kTable;
}

const schema::Table<GaOptions>& ga_fields() {
  using O = GaOptions;
  static const schema::Table<O> kTable{
      "ga",
      {number("bits_per_variable", &O::bits_per_variable, closed(2, 52),
              "bits of each variable's code"),
       number("crossover_rate", &O::crossover_rate, closed(0, 1), "pc, crossover per pair"),
       number("mutation_rate", &O::mutation_rate, closed(0, 1),
              "pm, the probability mutation names; 0 = 1/n with n the dimension"),
       choice("mutation", &O::mutation, option_spellings<GaMutation>(),
              "what pm is the probability of"),
       flag("elitism", &O::elitism, "copy the best individual into the next generation"),
       choice("fitness", &O::fitness, option_spellings<GaFitness>(), "cost → roulette weight")}};
  return kTable;
}

const schema::Table<AlgorithmOptions>& algorithm_fields() {
  using O = AlgorithmOptions;
  static const schema::Table<O> kTable = [] {
    // The scenario file accepts at most 100000 (a typo guard, not a limit of the algorithms).
    std::vector<schema::Field<O>> fields = {
        number("population", &O::population, at_least(2), "fireflies / particles / individuals")
            .in_files(closed(2, 100000))};
    fields = schema::join(fields, schema::rebase(amfa_fields().fields, &O::amfa, "amfa."));
    fields = schema::join(fields, schema::rebase(fa_fields().fields, &O::fa, "fa."));
    fields = schema::join(fields, schema::rebase(pso_fields().fields, &O::pso, "pso."));
    fields = schema::join(fields, schema::rebase(ga_fields().fields, &O::ga, "ga."));
    return schema::Table<O>{"", std::move(fields)};
  }();
  return kTable;
}

void FaOptions::validate() const { schema::validate(fa_fields(), *this); }
void AmfaOptions::validate() const { schema::validate(amfa_fields(), *this); }
void PsoOptions::validate() const { schema::validate(pso_fields(), *this); }
void GaOptions::validate() const { schema::validate(ga_fields(), *this); }
void AlgorithmOptions::validate() const { schema::validate(algorithm_fields(), *this); }

}  // namespace auvplan::optim
