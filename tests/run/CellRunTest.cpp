// One experiment cell end to end: invariants of every method's result, byte-identical JSON at 1 and 2 threads, and
// the two-MDP example's reading of the paper's Fig. 4 (teaching from MDP 1 alone generalises to MDP 2, not back).
#include "hscot/run/CellRun.hpp"

#include "hscot/constraints/Universe.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/env/TwoMdpExample.hpp"
#include "hscot/feedback/Rollout.hpp"
#include "hscot/lp/LpBackends.hpp"
#include "hscot/results/CellResultJson.hpp"
#include "hscot/teaching/Hscot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace hscot {
namespace {

constexpr const char* kSmallCell = R"(
[environment]
family = "%s"
count = 12
heldout_fraction = 0.25
[feedback]
modalities = ["demonstration", "comparison", "estop", "correction"]
trajs_per_state = 8
max_horizon = 40
total_budget = 240
[teaching]
methods = ["hscot", "hscot-implication", "uniform", "scot-largest", "scot-random"]
uniform_trials = 3
)";

CellConfig smallCellConfig(const std::string& family, unsigned threads) {
  std::string text(kSmallCell);
  text.replace(text.find("%s"), 2, family);
  CellConfig config = parseCellConfig(text, "small.toml");
  config.base.threads = threads;
  return config;
}

TEST(CellRun, EveryMethodsResultHoldsItsInvariants) {
  for (const char* family : {"gridworld", "lavaworld"}) {
    SCOPED_TRACE(family);
    const CellResult result = runCell(smallCellConfig(family, 2));
    ASSERT_EQ(result.family.size(), 12U);
    ASSERT_EQ(result.split.training.size(), 9U);
    ASSERT_EQ(result.methods.size(), 5U);
    ASSERT_GT(result.universe.size(), 0U);
    const std::set<int> training(result.split.training.begin(), result.split.training.end());
    const MethodRun& hscot = result.methods[0].runs.front();
    EXPECT_EQ(hscot.coverage.exactFraction, 1.0);  // by construction
    EXPECT_TRUE(hscot.teaching.complete);
    EXPECT_EQ(hscot.learned.status, LearnerStatus::Separated);
    EXPECT_GT(hscot.learned.margin, 0.0);  // ŵ satisfies every row of D with margin t > 0
    EXPECT_EQ(hscot.learned.violatedRows, 0U);
    for (const MethodResult& method : result.methods) {
      SCOPED_TRACE(method.method);
      EXPECT_EQ(method.repeated, method.method == "uniform");
      if (method.method == "uniform") {
        ASSERT_EQ(method.runs.size(), 3U);
        for (const MethodRun& run : method.runs) EXPECT_EQ(run.teaching.size(), hscot.teaching.size());
      }
      for (const MethodRun& run : method.runs) {
        EXPECT_LE(run.coverage.exactFraction, run.coverage.impliedFraction);
        EXPECT_EQ(run.train.regrets.size(), 9U);
        EXPECT_EQ(run.heldOut.regrets.size(), 3U);
        for (const double r : run.train.regrets) EXPECT_GE(r, 0.0);
        for (std::size_t i = 0; i < run.heldOut.regrets.size(); ++i) {
          EXPECT_GE(run.heldOut.regrets[i], 0.0);
          EXPECT_GE(run.heldOut.worstTieRegrets[i], run.heldOut.regrets[i] - 1e-12);
        }
        for (const int k : environmentsUsed(run.teaching)) {
          EXPECT_TRUE(training.count(result.split.training[static_cast<std::size_t>(k)]));
        }
        if (run.learned.consistent()) {
          EXPECT_EQ(run.learned.violatedRows, 0U);
        }
      }
    }
    const MethodRun& implication = result.methods[1].runs.front();
    EXPECT_EQ(implication.coverage.impliedFraction, 1.0);
    EXPECT_LE(implication.teaching.size(), hscot.teaching.size());
    EXPECT_EQ(result.methods[1].method, "hscot-implication");
    EXPECT_TRUE(implication.teacherFacts.contains("atoms_before_pruning"));
    const MethodRun& scot = result.methods[3].runs.front();
    ASSERT_EQ(environmentsUsed(scot.teaching).size(), 1U);
    ASSERT_TRUE(scot.teacherFacts.contains("scot_environment"));  // the family index of the one environment used
    EXPECT_EQ(scot.teacherFacts["scot_environment"].get<int>(),
              result.split.training[static_cast<std::size_t>(environmentsUsed(scot.teaching).front())]);
  }
}

TEST(CellRun, SameSeedGivesByteIdenticalJsonAtOneAndTwoThreads) {
  const std::string one = toJson(runCell(smallCellConfig("gridworld", 1))).dump();
  const std::string two = toJson(runCell(smallCellConfig("gridworld", 2))).dump();
  EXPECT_EQ(one, two);
  CellConfig other = smallCellConfig("gridworld", 2);
  other.base.seed = 1338;
  EXPECT_NE(toJson(runCell(other)).dump(), two);
}

// The cell's teachers share one LP solver, and every reload restores CLP's random stream and perturbation setting
// (lp/ClpSolver.cpp "Determinism"), so a method learns the same bits whichever methods ran before it. (Without that,
// 3 of these 4 runs differed in ŵ, by up to 2e-9.)
TEST(CellRun, AMethodsResultDoesNotDependOnTheOtherMethodsOfTheCell) {
  const std::string cell = R"(
[environment]
family = "lavaworld"
count = 8
heldout_fraction = 0.25
seed = 5
[feedback]
modalities = ["%m"]
trajs_per_state = 6
max_horizon = 60
total_budget = 80
[teaching]
methods = [%t]
uniform_trials = 3
)";
  const auto config = [&](const std::string& modality, const std::string& methods) {
    std::string text = cell;
    text.replace(text.find("%m"), 2, modality);
    text.replace(text.find("%t"), 2, methods);
    return parseCellConfig(text, "cell.toml");
  };
  for (const char* modality : {"correction", "estop"}) {
    SCOPED_TRACE(modality);
    const CellResult all =
        runCell(config(modality, R"("hscot", "uniform", "hscot-implication", "scot-largest", "scot-random")"));
    for (const char* method : {"scot-largest", "scot-random"}) {
      SCOPED_TRACE(method);
      const CellResult alone = runCell(config(modality, std::string("\"") + method + "\""));
      ASSERT_EQ(alone.methods.size(), 1U);
      const auto inAll = std::find_if(all.methods.begin(), all.methods.end(),
                                      [&](const MethodResult& m) { return m.method == method; });
      ASSERT_NE(inAll, all.methods.end());
      const MethodRun& a = alone.methods.front().runs.front();
      const MethodRun& b = inAll->runs.front();
      ASSERT_EQ(a.teaching.size(), b.teaching.size());
      ASSERT_EQ(a.learned.weights.size(), b.learned.weights.size());
      for (Eigen::Index k = 0; k < a.learned.weights.size(); ++k)
        EXPECT_EQ(a.learned.weights(k), b.learned.weights(k)) << "weight " << k;  // bit for bit
      EXPECT_EQ(a.learned.margin, b.learned.margin);
      EXPECT_EQ(a.heldOut.regrets, b.heldOut.regrets);
    }
  }
}

TEST(CellRun, ResultFileStoresEachTrajectoryOnceAndItsSeedRedrawsIt) {
  const CellResult result = runCell(smallCellConfig("gridworld", 2));
  const nlohmann::ordered_json full = toJson(result);
  const nlohmann::ordered_json seeds = toJson(result, {TrajectoryRecord::Seeds});
  EXPECT_EQ(full.at("trajectory_record"), "once");
  EXPECT_EQ(seeds.at("trajectory_record"), "seeds");
  const auto& table = full.at("trajectories");
  ASSERT_EQ(table.size(), seeds.at("trajectories").size());
  ASSERT_GT(table.size(), 0U);
  std::map<int, int> trainingPosition;  // family index → position among the training environments
  for (std::size_t k = 0; k < result.split.training.size(); ++k)
    trainingPosition[result.split.training[k]] = static_cast<int>(k);
  std::set<std::pair<int, int>> stored;
  for (std::size_t id = 0; id < table.size(); ++id) {
    const auto& entry = table[id];
    const int environment = entry.at("environment").get<int>();
    const int poolIndex = entry.at("pool_index").get<int>();
    EXPECT_TRUE(stored.insert({environment, poolIndex}).second) << "trajectory " << id << " stored twice";
    const TrajectoryPool& pool =
        result.candidates.environments[static_cast<std::size_t>(trainingPosition.at(environment))].pool;
    // The seed redraws exactly the stored states and actions; the seeds-only file has the same entry without them.
    const std::uint64_t seed = entry.at("seed").get<std::uint64_t>();
    EXPECT_EQ(seed, pool.rolloutSeed(poolIndex));
    Rng rng(seed);
    const Trajectory redrawn = randomRollout(pool.mdp(), pool.start(poolIndex), pool.options().maxHorizon, rng);
    EXPECT_EQ(entry.at("states").get<std::vector<StateId>>(), redrawn.states()) << "trajectory " << id;
    EXPECT_EQ(entry.at("actions").get<std::vector<ActionId>>(), redrawn.actions()) << "trajectory " << id;
    const auto& lean = seeds.at("trajectories")[id];
    EXPECT_EQ(lean.at("seed"), entry.at("seed"));
    EXPECT_FALSE(lean.contains("states"));
  }
  // Every atom's ids name trajectories of its own environment, and every stored one is named by some atom.
  std::set<std::size_t> named;
  for (const auto& [name, method] : full.at("methods").items()) {
    const std::vector<nlohmann::ordered_json> runs =
        method.contains("trials") ? method.at("trials").get<std::vector<nlohmann::ordered_json>>()
                                  : std::vector<nlohmann::ordered_json>{method.at("result")};
    for (const auto& run : runs)
      for (const auto& atom : run.at("atoms")) {
        EXPECT_FALSE(atom.contains("trajectories")) << name;
        for (const auto& id : atom.value("trajectory_ids", nlohmann::ordered_json::array())) {
          const auto i = id.get<std::size_t>();
          ASSERT_LT(i, table.size()) << name;
          EXPECT_EQ(table[i].at("environment"), atom.at("environment")) << name;
          named.insert(i);
        }
      }
  }
  EXPECT_EQ(named.size(), table.size());
}

TEST(CellRun, NoisyTeachersEveryLearnerAndSingleFlipsAreThreadIndependent) {
  // A mistaken comparison teacher, k-fold HSCOT and its uniform baseline, the Bayesian learner, single flips: the
  // same bytes at one and two threads, and the flips measured for every atom.
  const auto configWith = [](unsigned threads, const std::string& learner) {
    CellConfig config = smallCellConfig("gridworld", threads);
    config.base.feedback.modalities = {Modality::Comparison};
    config.base.feedback.teacher[Modality::Comparison] = TeacherModel::mistake(0.2);
    config.methods = {"hscot", "hscot-kfold", "uniform-kfold"};
    config.learnerName = learner;
    config.learner.bayesSamples = 200;
    config.learner.bayesBurnIn = 200;
    config.singleFlips = true;
    return config;
  };
  for (const std::string learner : {"bayesian", "soft-margin", "max-margin"}) {
    SCOPED_TRACE(learner);
    const CellResult result = runCell(configWith(2, learner));
    EXPECT_EQ(toJson(result).dump(), toJson(runCell(configWith(1, learner))).dump());
    const MethodRun& hscot = result.methods[0].runs.front();
    const MethodRun& kfold = result.methods[1].runs.front();
    EXPECT_GE(kfold.teaching.size(), hscot.teaching.size());
    EXPECT_EQ(kfold.teacherFacts["cover_multiplicity"], 3);
    for (const MethodResult& method : result.methods)
      for (const MethodRun& run : method.runs) {
        ASSERT_TRUE(run.singleFlips.computed);
        EXPECT_EQ(run.singleFlips.atoms, run.teaching.size());
        EXPECT_EQ(run.singleFlips.heldOutRegret.size(), run.teaching.size());
        EXPECT_LE(run.singleFlips.raisesRegret, run.singleFlips.atoms);
        if (learner == "bayesian") {
          EXPECT_EQ(run.learned.status, LearnerStatus::Posterior);
        }
      }
  }
}

TEST(CellRun, ConfiguredCountLargerThanTheFamilyIsAnError) {
  CellConfig config = smallCellConfig("gridworld", 1);
  config.base.environments = 51;
  EXPECT_THROW((void)runCell(config), std::invalid_argument);
}

/// Everything that can be taught from demonstrations in one MDP of the two-MDP example, learned by max-margin, and
/// the regret of the learned reward in the other MDP.
double regretInOtherMdp(int teachIn) {
  const EnvironmentFamily family = makeTwoMdpExample();
  const std::vector<SolvedEnvironment> solved = solveFamily(family, 1);
  FeedbackSettings settings;  // demonstrations at every non-terminal state, the rational teacher
  const CandidateAtoms candidates = generateCandidateAtoms(family, solved, {teachIn}, settings, 1337, 1);
  const auto solver = makeDefaultLpSolver();
  const ConstraintUniverse universe = buildConstraintUniverse(candidates, 2, *solver);
  const HscotResult taught = teachHscot(candidates, universe);
  EXPECT_TRUE(taught.teaching.complete);
  const LearnerResult learned = learnReward(teachingRows(taught.teaching, candidates, 2), *solver);
  EXPECT_TRUE(learned.consistent());
  const int other = 1 - teachIn;
  return evaluateRegrets(family, solved, {other}, learned.weights).meanRegret;
}

TEST(CellRun, TwoMdpExampleTeachingFromMdp1GeneralisesToMdp2ButNotBack) {
  // Fig. 4: gBEC(MDP 1) ⊂ gBEC(MDP 2), so every reward consistent with MDP 1's demonstrations is optimal in MDP 2,
  // while MDP 2's larger gBEC admits rewards that act wrongly in MDP 1.
  EXPECT_NEAR(regretInOtherMdp(0), 0.0, 1e-9);
  EXPECT_GT(regretInOtherMdp(1), 1e-3);
}

}  // namespace
}  // namespace hscot
