// SPDX-License-Identifier: MIT
#include "optim/experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>
#include <stdexcept>

#include "core/parallel.h"
#include "core/rng.h"
#include "optim/seeding.h"

namespace auvplan::optim {

std::vector<RunRecord> run_experiment(const ExperimentSpec& spec,
                                      const ExperimentProgress& progress) {
  if (spec.algorithms.empty())
    throw std::invalid_argument("experiment.algorithms must not be empty");
  if (spec.problems.empty()) throw std::invalid_argument("experiment.problems must not be empty");
  if (spec.runs < 1)
    throw std::invalid_argument(fmt::format("experiment.runs must be >= 1, got {}", spec.runs));
  if (spec.settings.max_evaluations == 0) {
    throw std::invalid_argument("experiment.max_evaluations must be >= 1, got 0");
  }
  if (!std::is_sorted(spec.checkpoints.begin(), spec.checkpoints.end())) {
    throw std::invalid_argument("experiment.checkpoints must be ascending");
  }
  std::set<std::string> labels;
  std::vector<std::unique_ptr<Optimizer>> optimizers;
  for (const auto& a : spec.algorithms) {
    if (!labels.insert(a.label).second) {
      throw std::invalid_argument(
          fmt::format("experiment.algorithms: duplicate label '{}'", a.label));
    }
    optimizers.push_back(make_optimizer(a.id, a.options));
  }
  for (const auto& p : spec.problems) {
    if (!p.problem)
      throw std::invalid_argument(fmt::format("experiment.problems: '{}' is null", p.key));
  }

  const std::size_t runs = static_cast<std::size_t>(spec.runs);
  const std::size_t total = spec.algorithms.size() * spec.problems.size() * runs;
  std::vector<RunRecord> records(total);
  std::mutex progress_mutex;
  std::size_t done = 0;
  parallel_for(total, spec.threads, [&](std::size_t job) {
    RunRecord& rec = records[job];
    rec.algorithm = job / (spec.problems.size() * runs);
    rec.problem = (job / runs) % spec.problems.size();
    rec.run = static_cast<int>(job % runs);
    rec.seed =
        stream_seed(spec.seed, spec.problems[rec.problem].key, static_cast<std::uint64_t>(rec.run));
    Rng rng(rec.seed);
    RunResult result = optimizers[rec.algorithm]->minimize(*spec.problems[rec.problem].problem,
                                                           spec.settings, rng);
    rec.best_value = result.best_value;
    rec.evaluations = result.evaluations;
    rec.trace = sample_trace(result.improvements, spec.checkpoints);
    if (spec.keep_best_points) rec.best_point = std::move(result.best_point);
    if (spec.keep_improvements) rec.improvements = std::move(result.improvements);
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(rec, ++done, total);
    }
  });
  return records;
}

std::vector<std::uint64_t> trace_checkpoints(std::uint64_t budget, int per_decade, int linear) {
  std::set<std::uint64_t> points;
  if (budget == 0) return {};
  if (per_decade > 0) {
    const double top = std::log10(static_cast<double>(budget));
    for (int k = 0;; ++k) {
      const double e = static_cast<double>(k) / per_decade;
      if (e > top + 1e-12) break;
      const auto c = static_cast<std::uint64_t>(std::llround(std::pow(10.0, e)));
      points.insert(std::clamp<std::uint64_t>(c, 1, budget));
    }
  }
  for (int k = 1; k <= linear; ++k) {
    points.insert(std::max<std::uint64_t>(
        1, budget * static_cast<std::uint64_t>(k) / static_cast<std::uint64_t>(linear)));
  }
  points.insert(budget);
  return {points.begin(), points.end()};
}

RunStatistics summarize(std::span<const double> values, double threshold) {
  if (values.empty()) throw std::invalid_argument("summarize: no values");
  RunStatistics s;
  s.runs = values.size();
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  s.best = sorted.front();
  s.worst = sorted.back();
  const std::size_t n = sorted.size();
  s.median = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(n);
  if (n > 1) {
    double ss = 0.0;
    for (const double v : values) ss += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(ss / static_cast<double>(n - 1));
  }
  for (const double v : values) {
    if (v == 0.0) ++s.exact_zeros;
    if (v < threshold) ++s.below_threshold;
  }
  return s;
}

std::vector<AlgorithmEntry> amfa_ablation_variants(const AlgorithmOptions& base) {
  std::vector<AlgorithmEntry> out;
  auto add = [&](const std::string& label, auto edit) {
    AlgorithmOptions o = base;
    edit(o.amfa);
    out.push_back({label, "amfa", o});
  };
  add("amfa", [](AmfaOptions&) {});
  add("amfa-no-afs", [](AmfaOptions& a) { a.autonomous_flight = false; });
  add("amfa-literal-sign", [](AmfaOptions& a) { a.attraction = AttractionSign::kLiteral; });
  add("amfa-fixed-step", [](AmfaOptions& a) { a.step = AmfaStep::kFixed; });
  add("amfa-literal-step", [](AmfaOptions& a) { a.step = AmfaStep::kLiteral; });
  add("amfa-root-d-step", [](AmfaOptions& a) { a.step = AmfaStep::kRootD; });
  add("amfa-normalized-distance", [](AmfaOptions& a) { a.distance = DistanceMetric::kNormalized; });
  add("amfa-brightest-stay", [](AmfaOptions& a) { a.brightest = BrightestMove::kStay; });
  add("amfa-each-sweep", [](AmfaOptions& a) { a.evaluation = FireflyEvaluation::kEachSweep; });
  // Added after the list above was published: new variants go at the end, so earlier tables keep
  // their rows.
  add("amfa-jacobi", [](AmfaOptions& a) { a.update = AmfaUpdate::kJacobi; });
  return out;
}

}  // namespace auvplan::optim
