// SPDX-License-Identifier: MIT
#include "optim/ga.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "optim/population.h"

namespace auvplan::optim {
namespace {

// Mutated positions of one genome (bits of the string, or variables for GaMutation::kPerVariable)
// out of `length`, each independently with probability p. For the usual small p, draw the count
// from Binomial(length, p) by inversion of a table and then that many distinct positions, instead
// of one random number per position.
class Mutation {
 public:
  Mutation(std::size_t length, double p) : length_(length), p_(p) {
    const double mean = static_cast<double>(length) * p;
    use_count_ = p > 0.0 && p <= 0.25 && mean <= 32.0;
    if (!use_count_) return;
    // pmf(0) = (1 − p)^L, pmf(k+1) = pmf(k)·(L − k)/(k + 1)·p/(1 − p); stop once the tail is <
    // 2^-60.
    double pmf = std::exp(static_cast<double>(length) * std::log1p(-p));
    double cdf = 0.0;
    const double ratio = p / (1.0 - p);
    for (std::size_t k = 0; k <= length; ++k) {
      cdf += pmf;
      cdf_.push_back(cdf);
      if (1.0 - cdf < 0x1.0p-60 && static_cast<double>(k) > mean) break;
      pmf *= static_cast<double>(length - k) / static_cast<double>(k + 1) * ratio;
    }
  }

  /// Mutated positions for one genome, appended to `out` (cleared first). `seen` is scratch
  /// space of length/64 + 1 zero words, left zeroed.
  void draw(Rng& rng, std::vector<std::size_t>& out, std::vector<std::uint64_t>& seen) const {
    out.clear();
    if (p_ <= 0.0) return;
    if (!use_count_) {
      for (std::size_t k = 0; k < length_; ++k) {
        if (rng.uniform01() < p_) out.push_back(k);
      }
      return;
    }
    const double u = rng.uniform01();
    std::size_t count = 0;
    while (count + 1 < cdf_.size() && u >= cdf_[count]) ++count;
    while (out.size() < count) {
      const auto pos = static_cast<std::size_t>(rng.below(length_));
      const std::uint64_t bit = std::uint64_t{1} << (pos % 64);
      if ((seen[pos / 64] & bit) != 0) continue;  // distinct positions: a uniform k-subset
      seen[pos / 64] |= bit;
      out.push_back(pos);
    }
    for (const std::size_t pos : out) seen[pos / 64] = 0;
  }

 private:
  std::size_t length_;
  double p_;
  bool use_count_ = false;
  std::vector<double> cdf_;
};

struct Individual {
  std::vector<std::uint64_t> genes;
  double value = std::numeric_limits<double>::infinity();
};

class GaRun {
 public:
  GaRun(const GaOptions& o, const Bounds& b, Evaluator& ev, Rng& rng)
      : o_(o),
        b_(b),
        ev_(ev),
        rng_(rng),
        dim_(b.dimension()),
        bits_(static_cast<unsigned>(o.bits_per_variable)),
        max_gene_((std::uint64_t{1} << bits_) - 1),
        length_(dim_ * bits_),
        // Per bit: positions are bits of the string; per variable: positions are variables.
        mutation_(o.mutation == GaMutation::kPerBit ? length_ : dim_,
                  o.mutation_rate > 0.0 ? o.mutation_rate : 1.0 / static_cast<double>(dim_)) {
    x_.resize(dim_);
    seen_.assign(length_ / 64 + 1, 0);
  }

  void run(std::size_t m) {
    // Start from the same points as the other algorithms, quantised onto the encoding's grid.
    detail::Population init;
    detail::draw_initial(init, m, b_, rng_);
    pop_.resize(m);
    for (std::size_t i = 0; i < m; ++i) {
      pop_[i].genes.resize(dim_);
      encode(init.row(i), pop_[i].genes.data());
    }
    for (std::size_t i = 0; i < m; ++i) {
      if (ev_.exhausted()) return;
      pop_[i].value = evaluate(pop_[i].genes);
    }
    std::vector<Individual> next(m);
    for (auto& ind : next) ind.genes.resize(dim_);
    std::vector<double> weights(m), cumulative(m);
    Individual a, c;
    a.genes.resize(dim_);
    c.genes.resize(dim_);
    while (true) {
      compute_weights(weights);
      double total = 0.0;
      for (std::size_t i = 0; i < m; ++i) cumulative[i] = (total += weights[i]);
      std::size_t produced = 0;
      if (o_.elitism) {
        const auto best =
            std::min_element(pop_.begin(), pop_.end(),
                             [](const auto& l, const auto& r) { return l.value < r.value; });
        next[0] = *best;
        produced = 1;
      }
      while (produced < m) {
        const Individual& p1 = pop_[select(cumulative, total)];
        const Individual& p2 = pop_[select(cumulative, total)];
        a.genes = p1.genes;
        c.genes = p2.genes;
        if (rng_.uniform01() < o_.crossover_rate) crossover(a.genes, c.genes);
        mutate(a.genes);
        mutate(c.genes);
        for (Individual* child : {&a, &c}) {
          if (produced >= m) break;
          if (ev_.exhausted()) return;
          child->value = evaluate(child->genes);
          next[produced].genes = child->genes;
          next[produced].value = child->value;
          ++produced;
        }
      }
      pop_.swap(next);
    }
  }

 private:
  void encode(const double* x, std::uint64_t* genes) const {
    for (std::size_t d = 0; d < dim_; ++d) {
      const double w = b_.upper[d] - b_.lower[d];
      const double u = w > 0.0 ? (x[d] - b_.lower[d]) / w : 0.0;
      const double g = std::nearbyint(std::clamp(u, 0.0, 1.0) * static_cast<double>(max_gene_));
      genes[d] = static_cast<std::uint64_t>(g);
    }
  }

  // Decodes, evaluates (the evaluator may repair the point) and re-encodes a repaired point.
  double evaluate(std::vector<std::uint64_t>& genes) {
    const double inv = 1.0 / static_cast<double>(max_gene_);
    for (std::size_t d = 0; d < dim_; ++d) {
      const double w = b_.upper[d] - b_.lower[d];
      x_[d] = std::clamp(b_.lower[d] + w * (static_cast<double>(genes[d]) * inv), b_.lower[d],
                         b_.upper[d]);
    }
    const double f = ev_.evaluate(std::span<double>(x_.data(), dim_));
    if (ev_.improves()) encode(x_.data(), genes.data());
    return f;
  }

  // Roulette weights: larger for lower cost; infinite costs get weight 0.
  void compute_weights(std::vector<double>& w) const {
    double best = std::numeric_limits<double>::infinity(), worst = -best;
    for (const auto& ind : pop_) {
      if (!std::isfinite(ind.value)) continue;
      best = std::min(best, ind.value);
      worst = std::max(worst, ind.value);
    }
    for (std::size_t i = 0; i < pop_.size(); ++i) {
      const double f = pop_[i].value;
      if (!std::isfinite(f)) {
        w[i] = 0.0;
      } else if (o_.fitness == GaFitness::kWindowing) {
        w[i] = worst - f;
      } else {
        w[i] = 1.0 / (1.0 + (f - best));
      }
    }
  }

  // Roulette wheel; uniform when every weight is 0 (all costs equal).
  std::size_t select(const std::vector<double>& cumulative, double total) {
    const std::size_t m = cumulative.size();
    if (!(total > 0.0) || !std::isfinite(total)) return static_cast<std::size_t>(rng_.below(m));
    const double u = rng_.uniform01() * total;
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), u);
    return std::min(static_cast<std::size_t>(it - cumulative.begin()), m - 1);
  }

  // Single-point crossover at bit c in [1, L − 1] of the string gene 0 (MSB first) … gene D−1.
  void crossover(std::vector<std::uint64_t>& a, std::vector<std::uint64_t>& c) {
    const std::size_t cut = 1 + static_cast<std::size_t>(rng_.below(length_ - 1));
    const std::size_t gene = cut / bits_;
    const std::size_t offset = cut % bits_;
    for (std::size_t d = gene + 1; d < dim_; ++d) std::swap(a[d], c[d]);
    if (gene < dim_) {
      // The low (bits − offset) bits of the cut gene come after the cut.
      const std::uint64_t low = (std::uint64_t{1} << (bits_ - offset)) - 1;
      const std::uint64_t ga = a[gene], gc = c[gene];
      a[gene] = (ga & ~low) | (gc & low);
      c[gene] = (gc & ~low) | (ga & low);
    }
  }

  void mutate(std::vector<std::uint64_t>& genes) {
    mutation_.draw(rng_, flips_, seen_);
    if (o_.mutation == GaMutation::kPerVariable) {
      // Each drawn variable flips one of its bits, uniformly chosen (~D·pm flips per child).
      for (const std::size_t d : flips_) genes[d] ^= std::uint64_t{1} << rng_.below(bits_);
      return;
    }
    for (const std::size_t pos : flips_) {
      genes[pos / bits_] ^= std::uint64_t{1} << (bits_ - 1 - pos % bits_);
    }
  }

  const GaOptions& o_;
  const Bounds& b_;
  Evaluator& ev_;
  Rng& rng_;
  std::size_t dim_;
  unsigned bits_;
  std::uint64_t max_gene_;
  std::size_t length_;
  Mutation mutation_;
  std::vector<Individual> pop_;
  std::vector<double> x_;
  std::vector<std::size_t> flips_;
  std::vector<std::uint64_t> seen_;
};

}  // namespace

RunResult GaOptimizer::minimize(const Problem& problem, const RunSettings& settings,
                                Rng& rng) const {
  detail::check_settings(settings);
  Evaluator ev(problem, settings.max_evaluations, settings.use_improve);
  GaRun run(options_, problem.bounds(), ev, rng);
  run.run(static_cast<std::size_t>(population_));
  return detail::make_result(ev);
}

}  // namespace auvplan::optim
