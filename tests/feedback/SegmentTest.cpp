// Segments (feedback.segment_length = L): every comparison, E-stop, correction and ranking candidate's paths have at
// most L steps and its row is the discounted feature-sum difference of the segments from their own starts; a
// demonstrated walk has at most L steps; a segment is the opening window of the rollout drawn without segments; the
// setting off (or L = max_horizon) changes nothing; bad values are one-line errors naming the file and the key.
#include "FeedbackFixtures.hpp"

#include "hscot/config/CostEstimate.hpp"
#include "hscot/config/FeedbackConfig.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/feedback/EStop.hpp"
#include "hscot/feedback/TrajectoryPool.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <variant>

namespace hscot {
namespace {

constexpr int kSegment = 7;

/// ‖a − b‖ within 1e-12 of the larger norm: the row is the difference of the two feature sums up to summation order.
void expectSameRow(const Vector& row, const Vector& expected, const std::string& what) {
  const double scale = std::max({1.0, row.norm(), expected.norm()});
  EXPECT_LE((row - expected).norm(), 1e-12 * scale) << what;
}

FeedbackSettings segmentSettings(int segmentLength) {
  FeedbackSettings settings = testing::smallSettings(400);
  settings.segmentLength = segmentLength;
  settings.demoCandidates = DemonstrationCandidates::Trajectories;
  settings.demoCount = 40;
  settings.demoLength = 30;
  return settings;
}

void expectSegmentsOfAtMost(const testing::SolvedFixture& fixture, int segmentLength) {
  const FeedbackSettings settings = segmentSettings(segmentLength);
  const CandidateAtoms candidates =
      generateCandidateAtoms(fixture.family, fixture.solved, fixture.allEnvironments, settings, 11, 2);
  for (const Modality m : kAllModalities) EXPECT_GT(candidates.atoms[m], 0U) << toString(m);
  std::size_t checked = 0;
  for (const EnvironmentCandidates& env : candidates.environments) {
    const Mdp& mdp = fixture.family.mdps[static_cast<std::size_t>(env.familyIndex)];
    const TrajectoryPool& pool = env.pool;
    ASSERT_EQ(pool.options().maxHorizon, segmentLength);
    auto segment = [&](int i) {
      const Trajectory t = pool.trajectory(i);
      EXPECT_LE(t.length(), segmentLength) << "pool trajectory " << i;
      return t;
    };
    auto phi = [&](const Trajectory& t) { return discountedFeatureCount(mdp, t); };
    for (const Atom& atom : env.atoms) {
      ++checked;
      if (const auto* demo = std::get_if<DemonstrationAtom>(&atom.payload)) {
        EXPECT_LE(demo->states.size(), static_cast<std::size_t>(segmentLength));
      } else if (const auto* c = std::get_if<ComparisonAtom>(&atom.payload)) {
        ASSERT_EQ(atom.rows.size(), 1U);
        expectSameRow(atom.rows[0], phi(segment(c->preferred)) - phi(segment(c->other)), "comparison");
      } else if (const auto* e = std::get_if<EStopAtom>(&atom.payload)) {
        const Trajectory rollout = segment(e->rollout);
        ASSERT_LT(e->haltTime, rollout.length());
        ASSERT_EQ(atom.rows.size(), 1U);
        expectSameRow(atom.rows[0], haltedFeatureCount(mdp, rollout.states(), e->haltTime, e->halt) - phi(rollout),
                      "estop");
      } else if (const auto* k = std::get_if<CorrectionAtom>(&atom.payload)) {
        const Trajectory rollout = segment(k->rollout);
        EXPECT_LE(k->corrected.length(), segmentLength);
        EXPECT_EQ(k->corrected.start(), rollout.start());
        ASSERT_EQ(atom.rows.size(), 1U);
        expectSameRow(atom.rows[0], phi(k->corrected) - phi(rollout), "correction");
      } else if (const auto* r = std::get_if<RankingAtom>(&atom.payload)) {
        ASSERT_EQ(atom.rows.size() + 1, r->order.size());
        for (std::size_t i = 0; i + 1 < r->order.size(); ++i)
          expectSameRow(atom.rows[i], phi(segment(r->order[i])) - phi(segment(r->order[i + 1])), "ranking");
      }
    }
  }
  EXPECT_GT(checked, 1'000U);
}

TEST(Segments, EveryCandidatePathHasAtMostLStepsAndItsRowIsTheSegmentsFeatureSumDifferenceOnGridWorld) {
  expectSegmentsOfAtMost(testing::registryFixture("gridworld"), kSegment);
}

TEST(Segments, EveryCandidatePathHasAtMostLStepsAndItsRowIsTheSegmentsFeatureSumDifferenceOnLavaWorld) {
  expectSegmentsOfAtMost(testing::registryFixture("lavaworld"), kSegment);
}

TEST(Segments, ASegmentIsTheOpeningWindowOfTheRolloutDrawnWithoutSegments) {
  const testing::SolvedFixture& fixture = testing::registryFixture("gridworld");
  const Mdp& mdp = fixture.family.mdps[3];
  const Rng stream = Rng(5).child("pool", {3});
  const TrajectoryPool whole = TrajectoryPool::build(mdp, fixture.family.trueReward, {20, 60}, stream);
  const TrajectoryPool segments = TrajectoryPool::build(mdp, fixture.family.trueReward, {20, kSegment}, stream);
  ASSERT_EQ(whole.size(), segments.size());
  int longer = 0;
  for (int i = 0; i < whole.size(); ++i) {
    const Trajectory w = whole.trajectory(i);
    const Trajectory s = segments.trajectory(i);
    ASSERT_EQ(s.length(), std::min(w.length(), kSegment)) << i;
    longer += w.length() > kSegment ? 1 : 0;
    for (int t = 0; t <= s.length(); ++t) ASSERT_EQ(s.states()[static_cast<std::size_t>(t)], w.states()[static_cast<std::size_t>(t)]);
    expectSameRow(Vector(segments.feature(i).transpose()), discountedFeatureCount(mdp, s), "pool Φ");
  }
  EXPECT_GT(longer, whole.size() / 2);
}

void expectSameAtoms(const CandidateAtoms& a, const CandidateAtoms& b) {
  ASSERT_EQ(a.environments.size(), b.environments.size());
  for (std::size_t e = 0; e < a.environments.size(); ++e) {
    const std::vector<Atom>& x = a.environments[e].atoms;
    const std::vector<Atom>& y = b.environments[e].atoms;
    ASSERT_EQ(x.size(), y.size()) << "environment " << e;
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_TRUE(x[i].payload == y[i].payload) << "environment " << e << " atom " << i;
      ASSERT_EQ(x[i].rows.size(), y[i].rows.size());
      for (std::size_t r = 0; r < x[i].rows.size(); ++r) EXPECT_EQ(x[i].rows[r], y[i].rows[r]);
    }
  }
}

TEST(Segments, OffOrAsLongAsTheHorizonChangesNothing) {
  const testing::SolvedFixture& fixture = testing::registryFixture("gridworld");
  const std::vector<int> training{0, 4, 9};
  FeedbackSettings off = segmentSettings(0);
  FeedbackSettings horizon = off;
  horizon.segmentLength = off.maxHorizon;
  horizon.demoLength = off.demoLength;  // 30 < 60: capped by neither
  EXPECT_EQ(off.rolloutHorizon(), off.maxHorizon);
  EXPECT_EQ(off.segmentCap(30), 30);
  EXPECT_EQ(segmentSettings(kSegment).segmentCap(30), kSegment);
  expectSameAtoms(generateCandidateAtoms(fixture.family, fixture.solved, training, off, 3, 2),
                  generateCandidateAtoms(fixture.family, fixture.solved, training, horizon, 3, 2));
  // The echo of a config without segments has no such key (its config hash is unchanged); with them it has.
  EXPECT_FALSE(feedbackTableJson(off).contains("segment_length"));
  EXPECT_EQ(feedbackTableJson(segmentSettings(kSegment)).at("segment_length"), kSegment);
}

TEST(Segments, TheConfigKeyIsReadAndBadValuesNameTheFileAndTheKey) {
  EXPECT_EQ(parseFeedbackConfig("", "people.toml").feedback.segmentLength, 0);
  EXPECT_EQ(parseFeedbackConfig("[feedback]\nsegment_length = 15\n", "people.toml").feedback.segmentLength, 15);
  for (const std::string value : {"0", "-3", "2.5", "\"15\"", "1000", "99999999999"}) {
    SCOPED_TRACE(value);
    try {
      (void)parseFeedbackConfig("[feedback]\nsegment_length = " + value + "\n", "people.toml");
      ADD_FAILURE() << "accepted";
    } catch (const std::invalid_argument& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind("people.toml: feedback.segment_length: ", 0), 0U) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  FeedbackSettings settings;
  settings.segmentLength = -1;
  EXPECT_THROW(settings.validate(), std::invalid_argument);
  settings.segmentLength = settings.maxHorizon + 1;
  EXPECT_THROW(settings.validate(), std::invalid_argument);
  settings.segmentLength = settings.maxHorizon;
  EXPECT_NO_THROW(settings.validate());
}

TEST(Segments, EnterTheCostEstimate) {
  const std::string paper = "[feedback]\nmodalities = [\"comparison\", \"estop\", \"correction\"]\n"
                            "trajs_per_state = 500\nmax_horizon = 150\n";
  const CostEstimate whole = estimateFeedbackCost(parseFeedbackConfig(paper, "paper.toml"));
  const CostEstimate segments =
      estimateFeedbackCost(parseFeedbackConfig(paper + "segment_length = 15\n", "people.toml"));
  EXPECT_LT(segments.workSteps(), 0.5 * whole.workSteps());
  const CostEstimate same = estimateFeedbackCost(parseFeedbackConfig(paper + "segment_length = 150\n", "same.toml"));
  EXPECT_EQ(same.workSteps(), whole.workSteps());
  EXPECT_EQ(same.memoryBytes(), whole.memoryBytes());
}

}  // namespace
}  // namespace hscot
