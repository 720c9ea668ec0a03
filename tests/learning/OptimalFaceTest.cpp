// The centre of the max-margin optimal face (src/learning/OptimalFace.hpp): the evidence that shortens step 1's
// rounds must leave the face as the straightforward rounds find it, bit for bit (its last round, from a fresh load,
// is the same LP when the tight rows are the same).
#include "learning/OptimalFace.hpp"

#include "TestSeed.hpp"
#include "lp/GlpkSolver.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hscot {
namespace {
namespace optimal_face_test {  // named: a unity batch may hold other tests' helpers of the same names

using detail::FaceCentre;
using detail::TightRowSearch;

struct FaceProblem {
  std::string what;
  Matrix unit;                   ///< unit rows
  std::vector<char> inequality;  ///< 1: a margin row (I), 0: an equality row (E)
};

Vector gaussian(Rng& rng, Eigen::Index d) {
  Vector v(d);
  for (Eigen::Index j = 0; j < d; ++j) v(j) = rng.normal();
  return v;
}

/// Random problems with t* > 0 whose faces are more than a point: wide Gaussian rows (the relaxed face P is then a
/// sliver many rows wide, freed one per round by the plain rounds), a cone with a repeated feature (an exact edge),
/// and a cone with an equality row orthogonal to its centre.
std::vector<FaceProblem> faceProblems(Rng& rng) {
  std::vector<FaceProblem> problems;
  for (const Eigen::Index n : {6, 20, 40}) {
    FaceProblem p{"gaussian " + std::to_string(n) + " x " + std::to_string(2 * n), Matrix(n, 2 * n), {}};
    for (Eigen::Index i = 0; i < n; ++i) p.unit.row(i) = gaussian(rng, 2 * n).normalized().transpose();
    p.inequality.assign(static_cast<std::size_t>(n), 1);
    problems.push_back(std::move(p));
  }
  for (const Eigen::Index d : {3, 5}) {
    const Vector centre = gaussian(rng, d).normalized();
    const Eigen::Index n = 4 * d;
    FaceProblem repeated{"cone with a repeated feature, d = " + std::to_string(d + 1), Matrix(n, d + 1), {}};
    FaceProblem pinned{"cone with an equality row, d = " + std::to_string(d), Matrix(n + 1, d), {}};
    for (Eigen::Index i = 0; i < n; ++i) {
      Vector v = gaussian(rng, d).normalized();
      if (v.dot(centre) < 0.0) v = -v;
      Vector twin(d + 1);
      twin << v, v(d - 1);  // features d − 1 and d are interchangeable: w_{d−1} + w_d is what counts
      repeated.unit.row(i) = twin.normalized().transpose();
      pinned.unit.row(i) = v.transpose();
    }
    Vector u = gaussian(rng, d);
    u -= u.dot(centre) * centre;
    pinned.unit.row(n) = u.normalized().transpose();
    repeated.inequality.assign(static_cast<std::size_t>(n), 1);
    pinned.inequality.assign(static_cast<std::size_t>(n + 1), 1);
    pinned.inequality.back() = 0;
    problems.push_back(std::move(repeated));
    problems.push_back(std::move(pinned));
  }
  return problems;
}

/// Forwards to another solver and counts step 1's rounds: the LPs with a ξ column bounded by [0, 1].
class RoundCounter final : public LpSolver {
 public:
  explicit RoundCounter(LpSolver& inner) : inner_(inner) {}
  [[nodiscard]] LpResult solve(const LpProblem& problem) override {
    for (Eigen::Index j = 0; j < problem.numVariables(); ++j) {
      if (problem.columnLower(j) == 0.0 && problem.columnUpper(j) == 1.0) {
        ++rounds_;
        break;
      }
    }
    return inner_.solve(problem);
  }
  void reset() override { inner_.reset(); }
  [[nodiscard]] int rounds() const { return rounds_; }

 private:
  LpSolver& inner_;
  int rounds_ = 0;
};

struct Backend {
  std::string name;
  std::function<std::unique_ptr<LpSolver>()> make;
};

TEST(OptimalFace, TheShortcutsFindTheFaceTheStraightforwardRoundsFind) {
  const std::vector<Backend> backends{{"clp", [] { return makeDefaultLpSolver(); }},
                                      {"glpk", [] { return testing::makeGlpkSolver(); }}};
  for (const Backend& backend : backends) {
    SCOPED_TRACE(backend.name);
    const auto solver = backend.make();  // one object for both searches: each round is loaded afresh
    int shortened = 0;
    const auto seeds = testing::testSeeds();
    for (const auto seed : seeds) {
      SCOPED_TRACE(testing::seedTrace(seed));
      Rng rng = Rng(seed).child("optimal-face");
      for (const FaceProblem& problem : faceProblems(rng)) {
        SCOPED_TRACE(problem.what);
        RoundCounter fast(*solver);
        const FaceCentre shortcut = detail::optimalFaceCentre(problem.unit, problem.inequality, fast);
        RoundCounter plain(*solver);
        const FaceCentre reference =
            detail::optimalFaceCentre(problem.unit, problem.inequality, plain, TightRowSearch::RoundsOnly);
        ASSERT_TRUE(reference.centre.has_value());
        ASSERT_TRUE(shortcut.centre.has_value());
        EXPECT_EQ(shortcut.dimension, reference.dimension);
        ASSERT_EQ(shortcut.centre->size(), reference.centre->size());
        for (Eigen::Index j = 0; j < reference.centre->size(); ++j)
          EXPECT_EQ((*shortcut.centre)(j), (*reference.centre)(j)) << "coordinate " << j;  // bit for bit
        shortened += fast.rounds() + 2 <= plain.rounds() ? 1 : 0;
      }
    }
    // The sample has faces whose plain rounds free rows one by one (6 of the 5 seeds' 35 on each backend).
    EXPECT_GE(shortened, static_cast<int>(seeds.size()));
  }
}

}  // namespace optimal_face_test
}  // namespace
}  // namespace hscot
