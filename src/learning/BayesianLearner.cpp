#include "hscot/learning/BayesianLearner.hpp"

#include "DegenerateFit.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/feedback/Teacher.hpp"
#include "hscot/learning/LearnerRegistry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace hscot {
namespace {

using Index = Eigen::Index;

constexpr int kTuneEvery = 50;             // burn-in steps between step-size updates
constexpr double kTargetAcceptance = 0.3;  // of the random-walk proposals
constexpr double kMinStep = 1e-4;
constexpr double kMaxStep = 2.0;
constexpr double kInitialStep = 0.2;
constexpr double kStartSpread = 0.5;       // of a chain's start around the rows' mean direction
constexpr double kCredibleMass = 0.9;

/// One likelihood factor: the rows [begin, end) of `rows`, one atom's answer, read as its modality's likelihood says
/// (feedback/Modality.hpp ModalityLikelihood); rows without sources are Bradley–Terry rows each.
struct Factor {
  Index begin = 0;
  Index end = 0;
  ModalityLikelihood likelihood = ModalityLikelihood::BradleyTerry;
};

std::vector<Factor> factorsOf(const LearnerInput& input) {
  std::vector<Factor> factors;
  const Index n = input.rows.rows();
  for (Index i = 0; i < n;) {
    Index j = i + 1;
    const bool grouped = !input.sources.empty();
    const auto atomOf = [&](Index r) { return input.sources[static_cast<std::size_t>(r)].atom; };
    if (grouped)
      while (j < n && atomOf(j) == atomOf(i)) ++j;
    const ModalityLikelihood likelihood =
        grouped ? modalityNames(input.sources[static_cast<std::size_t>(i)].modality).likelihood
                : ModalityLikelihood::BradleyTerry;
    factors.push_back({i, j, likelihood});
    i = j;
  }
  return factors;
}

/// −log(1 + Σ_{i ∈ [begin, end)} e^{−y_i}) = −logsumexp(0, −y_begin, …), from the largest exponent; y_i = prefix(i).
template <typename Prefix>
double logChoice(Index begin, Index end, const Prefix& prefix) {
  double top = 0.0;
  for (Index i = begin; i < end; ++i) top = std::max(top, -prefix(i));
  double sum = std::exp(-top);
  for (Index i = begin; i < end; ++i) sum += std::exp(-prefix(i) - top);
  return -(top + std::log(sum));
}

/// ℓ(w) = Σ over factors of the log-likelihood (header comment), with x_i = β w·v_i precomputed in `scores` and the
/// mistake rate ε: a choice's probability P becomes ε/m + (1 − ε)·P over its m answers (a Bradley–Terry row: m = 2;
/// a demonstration with m − 1 rows: m actions; each stage of a Plackett–Luce order: the options still unplaced).
double logLikelihood(const std::vector<Factor>& factors, const Vector& scores, double mistakeRate) {
  double total = 0.0;
  const auto mixed = [&](double logP, double answers) {
    if (mistakeRate == 0.0) return logP;
    // log(ε/m + (1 − ε) e^{logP}), from the larger term.
    const double a = std::log(mistakeRate / answers);
    const double b = std::log1p(-mistakeRate) + logP;
    const double top = std::max(a, b);
    return top + std::log(std::exp(a - top) + std::exp(b - top));
  };
  for (const Factor& f : factors) {
    switch (f.likelihood) {
      case ModalityLikelihood::BradleyTerry:
        for (Index i = f.begin; i < f.end; ++i) total += mixed(logLogistic(scores(i)), 2.0);
        break;
      case ModalityLikelihood::Softmax:
        total += mixed(logChoice(f.begin, f.end, [&](Index i) { return scores(i); }),
                       static_cast<double>(f.end - f.begin + 1));
        break;
      case ModalityLikelihood::PlackettLuce:
        // Stage i places option i against options i+1..m+1: their gaps are the partial sums x_i + … + x_{j−1}
        // (summed again in the second pass, so that the sampler's inner loop allocates nothing).
        for (Index i = f.begin; i < f.end; ++i) {
          double top = 0.0, gap = 0.0;
          for (Index j = i; j < f.end; ++j) top = std::max(top, -(gap += scores(j)));
          double sum = std::exp(-top);
          gap = 0.0;
          for (Index j = i; j < f.end; ++j) sum += std::exp(-(gap += scores(j)) - top);
          total += mixed(-(top + std::log(sum)), static_cast<double>(f.end - i + 1));
        }
        break;
    }
  }
  return total;
}

Vector unitDirection(const Vector& v) {
  const double norm = v.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) {
    Vector e = Vector::Zero(v.size());
    e(0) = 1.0;
    return e;
  }
  return v / norm;
}

Vector gaussian(Index d, Rng& rng) {
  Vector e(d);
  for (Index j = 0; j < d; ++j) e(j) = rng.normal();
  return e;
}

struct Chain {
  std::vector<Vector> samples;
  std::vector<double> logLikelihoods;
  std::size_t accepted = 0;
};

Chain runChain(const Matrix& scaledRows, const std::vector<Factor>& factors, const Vector& centre,
               const LearnerOptions& options, Rng rng) {
  const Index d = scaledRows.cols();
  Vector w = unitDirection(centre + kStartSpread * gaussian(d, rng));
  double current = logLikelihood(factors, scaledRows * w, options.bayesMistakeRate);
  double step = kInitialStep;
  Chain chain;
  chain.samples.reserve(static_cast<std::size_t>(options.bayesSamples));
  int tuneAccepted = 0;
  const int total = options.bayesBurnIn + options.bayesSamples;
  for (int k = 0; k < total; ++k) {
    const Vector proposal = unitDirection(w + step * gaussian(d, rng));
    const double proposed = logLikelihood(factors, scaledRows * proposal, options.bayesMistakeRate);
    // Accept with probability min(1, e^{proposed − current}); one uniform per step.
    const bool accept = std::log(rng.uniform()) < proposed - current;
    if (accept) {
      w = proposal;
      current = proposed;
    }
    if (k < options.bayesBurnIn) {
      tuneAccepted += accept ? 1 : 0;
      if ((k + 1) % kTuneEvery == 0) {
        const double rate = static_cast<double>(tuneAccepted) / kTuneEvery;
        step = std::clamp(step * std::exp(rate - kTargetAcceptance), kMinStep, kMaxStep);
        tuneAccepted = 0;
      }
      continue;
    }
    chain.accepted += accept ? 1 : 0;
    chain.samples.push_back(w);
    chain.logLikelihoods.push_back(current);
  }
  return chain;
}

void validate(const LearnerInput& input, const LearnerOptions& options) {
  if (input.rows.cols() == 0)
    throwInvalid("learnBayesian: the rows have 0 columns, expected the feature dimension d ≥ 1");
  if (!input.rows.allFinite()) throwInvalid("learnBayesian: the rows have a non-finite entry");
  if (!input.sources.empty() && input.sources.size() != static_cast<std::size_t>(input.rows.rows()))
    throwInvalid("learnBayesian: {} row sources for {} rows, expected one per row (or none)", input.sources.size(),
                 input.rows.rows());
  if (!(std::isfinite(options.bayesBeta) && options.bayesBeta > 0.0 && options.bayesBeta <= kMaxBayesBeta))
    throwInvalid("learnBayesian: beta is {}, expected 0 < β ≤ {:g}", options.bayesBeta, kMaxBayesBeta);
  if (!(options.bayesMistakeRate >= 0.0 && options.bayesMistakeRate < 1.0))
    throwInvalid("learnBayesian: mistake rate is {}, expected 0 ≤ ε < 1", options.bayesMistakeRate);
  if (options.bayesChains < 1 || options.bayesChains > kMaxBayesChains)
    throwInvalid("learnBayesian: chains is {}, expected 1..{}", options.bayesChains, kMaxBayesChains);
  if (options.bayesSamples < 1 || options.bayesBurnIn < 0 ||
      static_cast<long long>(options.bayesSamples) * options.bayesChains > kMaxBayesDraws ||
      options.bayesBurnIn > kMaxBayesDraws)
    throwInvalid("learnBayesian: samples {} × chains {} and burn-in {}: expected samples ≥ 1, burn-in ≥ 0, and at most "
                 "{} of each",
                 options.bayesSamples, options.bayesChains, options.bayesBurnIn, kMaxBayesDraws);
}

}  // namespace

LearnerResult learnBayesian(const LearnerInput& input, const LearnerOptions& options) {
  validate(input, options);
  const Matrix& rows = input.rows;
  const Index d = rows.cols();
  LearnerResult result;
  result.inputRows = static_cast<std::size_t>(rows.rows());
  result.weights = Vector::Zero(d);
  // Zero rows constrain nothing (every factor of them is constant in w); unit rows for margin and violations.
  Matrix unit(rows.rows(), d);
  Index used = 0;
  for (Index i = 0; i < rows.rows(); ++i) {
    const double norm = rows.row(i).norm();
    if (norm >= tolerance::kZeroRow) unit.row(used++) = rows.row(i) / norm;
  }
  unit.conservativeResize(used, d);
  result.usedRows = static_cast<std::size_t>(used);
  result.zeroRows = result.inputRows - result.usedRows;
  if (used == 0) {
    result.status = LearnerStatus::EmptyInput;
    return result;
  }

  const std::vector<Factor> factors = factorsOf(input);
  const Matrix scaledRows = options.bayesBeta * rows;
  const Vector centre = unitDirection(unit.colwise().sum().transpose());
  const Rng root(input.seed);
  std::vector<Chain> chains(static_cast<std::size_t>(options.bayesChains));
  parallelFor(chains.size(), std::max(1U, input.threads), [&](std::size_t c) {
    chains[c] = runChain(scaledRows, factors, centre, options, root.child("chain", {c}));
  });

  PosteriorSummary posterior;
  posterior.seed = input.seed;
  posterior.mean = Vector::Zero(d);
  double bestLikelihood = -std::numeric_limits<double>::infinity();
  std::size_t accepted = 0;
  for (const Chain& chain : chains) {
    accepted += chain.accepted;
    for (std::size_t k = 0; k < chain.samples.size(); ++k) {
      posterior.mean += chain.samples[k];
      if (chain.logLikelihoods[k] > bestLikelihood) {
        bestLikelihood = chain.logLikelihoods[k];
        posterior.map = chain.samples[k];
      }
    }
    posterior.samples += chain.samples.size();
  }
  posterior.mean /= static_cast<double>(posterior.samples);
  posterior.meanResultantLength = posterior.mean.norm();
  posterior.acceptanceRate = static_cast<double>(accepted) / static_cast<double>(posterior.samples);
  const Vector direction = posterior.meanResultantLength > tolerance::kUnitScaleZero ? unitDirection(posterior.mean)
                                                                             : posterior.map;
  std::vector<double> angles;
  angles.reserve(posterior.samples);
  for (const Chain& chain : chains)
    for (const Vector& w : chain.samples)
      angles.push_back(std::acos(std::clamp(w.dot(direction), -1.0, 1.0)) * 180.0 / std::numbers::pi);
  const auto q = static_cast<std::size_t>(std::ceil(kCredibleMass * static_cast<double>(angles.size()))) - 1;
  std::nth_element(angles.begin(), angles.begin() + static_cast<std::ptrdiff_t>(q), angles.end());
  posterior.credibleAngleDegrees = angles[q];

  result.weights = direction / direction.lpNorm<1>();
  result.status = LearnerStatus::Posterior;
  const Vector margins = unit * result.weights;
  result.margin = margins.minCoeff();
  for (Index i = 0; i < margins.size(); ++i)
    if (margins(i) < -options.violationTolerance) ++result.violatedRows;
  detail::markDegenerate(result, margins, options.violationTolerance * result.weights.lpNorm<1>());
  result.posterior = std::move(posterior);
  return result;
}

namespace {

/// The chain settings are bounded so that a config cannot ask for unbounded memory; samples × chains ≤ kMaxBayesDraws
/// is checked beside (config/CellConfig.cpp, and learnBayesian).
constexpr std::array<LearnerOption, 5> kBayesianOptions{{
    {.name = "beta",
     .field = &LearnerOptions::bayesBeta,
     .doc = "the rationality assumed of a teacher whose reward has ‖w‖₂ = 1",
     .min = exclusive(0.0),
     .max = inclusive(kMaxBayesBeta),
     .echo = OptionEcho::Always},
    {.name = "mistake_rate",
     .field = &LearnerOptions::bayesMistakeRate,
     .doc = "ε, the chance that an answer is a uniform mistake (B-Pref's mistake teacher)",
     .min = inclusive(0.0),
     .max = exclusive(1.0),
     .echo = OptionEcho::Always},
    {.name = "samples",
     .field = &LearnerOptions::bayesSamples,
     .doc = "kept steps per chain; the draws kept in all, samples × chains, have the same upper bound",
     .min = inclusive(1.0),
     .max = inclusive(static_cast<double>(kMaxBayesDraws)),
     .echo = OptionEcho::Always},
    {.name = "burn_in",
     .field = &LearnerOptions::bayesBurnIn,
     .doc = "burn-in steps per chain",
     .min = inclusive(0.0),
     .max = inclusive(static_cast<double>(kMaxBayesDraws)),
     .echo = OptionEcho::Always},
    {.name = "chains",
     .field = &LearnerOptions::bayesChains,
     .doc = "Metropolis chains, run in parallel (the same samples at any thread count)",
     .min = inclusive(1.0),
     .max = inclusive(kMaxBayesChains),
     .echo = OptionEcho::Always},
}};

LearnerResult bayesianFromInput(const LearnerInput& input, LpSolver& /*solver*/, const LearnerOptions& options) {
  return learnBayesian(input, options);
}

}  // namespace

double bayesianLogLikelihood(const LearnerInput& input, const Vector& w, const LearnerOptions& options) {
  if (w.size() != input.rows.cols() || !w.allFinite() || w.norm() == 0.0)
    throwInvalid("bayesianLogLikelihood: w must be a finite non-zero {}-vector", input.rows.cols());
  if (!input.sources.empty() && input.sources.size() != static_cast<std::size_t>(input.rows.rows()))
    throwInvalid("bayesianLogLikelihood: {} sources for {} rows", input.sources.size(), input.rows.rows());
  return logLikelihood(factorsOf(input), options.bayesBeta * (input.rows * (w / w.norm())),
                       options.bayesMistakeRate);
}

LearnerEntry bayesianLearner() {
  return {.name = "bayesian",
          .description = "posterior mean direction under a Boltzmann teacher, by Metropolis on the sphere",
          .atomRows = true,
          .options = kBayesianOptions,
          .learn = &bayesianFromInput};
}

}  // namespace hscot
