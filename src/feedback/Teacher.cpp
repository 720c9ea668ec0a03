#include "hscot/feedback/Teacher.hpp"

#include "hscot/core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace hscot {
namespace {

void requireBeta(double beta, std::string_view where) {
  if (!(beta >= 0.0)) throwInvalid("{}: β is {}, expected ≥ 0 or +inf", where, beta);
}

}  // namespace

bool isRationalTeacher(double beta) { return beta == std::numeric_limits<double>::infinity(); }

double logistic(double x) {
  // For x ≥ 0, 1 / (1 + e^{−x}); for x < 0, e^{x} / (1 + e^{x}). Both use an exponential ≤ 1.
  if (x >= 0.0) return 1.0 / (1.0 + std::exp(-x));
  const double e = std::exp(x);
  return e / (1.0 + e);
}

double logLogistic(double x) { return x >= 0.0 ? -std::log1p(std::exp(-x)) : x - std::log1p(std::exp(x)); }

double preferenceProbability(double beta, double gain) {
  requireBeta(beta, "preferenceProbability");
  if (std::isnan(gain)) throwInvalid("preferenceProbability: the return gap is NaN, expected a number");
  if (gain == 0.0) return 0.5;  // also avoids ∞·0 for the rational teacher
  if (isRationalTeacher(beta)) return gain > 0.0 ? 1.0 : 0.0;
  return logistic(beta * gain);
}

std::vector<double> boltzmannProbabilities(double beta, std::span<const double> values) {
  requireBeta(beta, "boltzmannProbabilities");
  if (values.empty()) throwInvalid("boltzmannProbabilities: no values, expected at least one");
  for (const double v : values)
    if (!std::isfinite(v)) throwInvalid("boltzmannProbabilities: value {} is not finite", v);
  const double best = *std::max_element(values.begin(), values.end());
  std::vector<double> p(values.size());
  double total = 0.0;
  for (std::size_t a = 0; a < values.size(); ++a) {
    // exp(β (v_a − max)) ∈ (0, 1]; the maximum contributes exactly 1, so total ≥ 1.
    const double gap = values[a] - best;
    p[a] = isRationalTeacher(beta) ? (gap == 0.0 ? 1.0 : 0.0) : std::exp(beta * gap);
    total += p[a];
  }
  for (double& x : p) x /= total;
  return p;
}

BinaryChoice sampleBinaryChoice(double beta, double gain, Rng& rng) {
  requireBeta(beta, "sampleBinaryChoice");
  if (std::isnan(gain)) throwInvalid("sampleBinaryChoice: the return gap is NaN, expected a number");
  if (isRationalTeacher(beta)) {
    if (gain > 0.0) return BinaryChoice::First;
    if (gain < 0.0) return BinaryChoice::Second;
    return BinaryChoice::Indifferent;
  }
  return rng.uniform() < preferenceProbability(beta, gain) ? BinaryChoice::First : BinaryChoice::Second;
}

ActionId sampleDemonstratorAction(double beta, std::span<const double> q, std::span<const ActionId> optimal, Rng& rng) {
  requireBeta(beta, "sampleDemonstratorAction");
  if (isRationalTeacher(beta)) {
    if (optimal.empty()) throwInvalid("sampleDemonstratorAction: no optimal action, expected at least one");
    if (optimal.size() == 1) return optimal.front();
    return optimal[static_cast<std::size_t>(rng.below(optimal.size()))];
  }
  const std::vector<double> p = boltzmannProbabilities(beta, q);
  return static_cast<ActionId>(rng.categorical(p));
}

std::vector<int> samplePlackettLuceOrder(double beta, std::span<const double> values, Rng& rng) {
  std::vector<int> left(values.size());
  std::iota(left.begin(), left.end(), 0);
  std::vector<double> remaining(values.begin(), values.end());
  std::vector<int> order;
  while (!left.empty()) {
    const std::size_t c = rng.categorical(boltzmannProbabilities(beta, remaining));
    order.push_back(left[c]);
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(c));
    remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(c));
  }
  return order;
}

}  // namespace hscot
