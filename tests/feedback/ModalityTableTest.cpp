// The modality table: one descriptor per modality in Modality's order; the table's generators are the modalities'
// own; every payload survives its JSON writer and reader; the readers reject bad payloads naming the place.
#include "FeedbackFixtures.hpp"

#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/feedback/TeacherModel.hpp"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace hscot {
namespace {

TEST(ModalityTable, HasOneDescriptorPerModalityInOrder) {
  for (const Modality m : kAllModalities) {
    const ModalityDescriptor& d = modalityDescriptor(m);
    EXPECT_EQ(d.modality, m) << toString(m);
    EXPECT_NE(d.generate, nullptr) << toString(m);
    EXPECT_NE(d.payloadToJson, nullptr) << toString(m);
    EXPECT_NE(d.payloadFromJson, nullptr) << toString(m);
    EXPECT_NE(d.cost, nullptr) << toString(m);
    EXPECT_EQ(modalityFromString(toString(m)), m);
  }
  // Demonstrations need no pool and are not budgeted; the three pool modalities are both.
  EXPECT_FALSE(modalityDescriptor(Modality::Demonstration).usesPool);
  EXPECT_FALSE(modalityDescriptor(Modality::Demonstration).budgeted);
  for (const Modality m : {Modality::Comparison, Modality::EStop, Modality::Correction}) {
    EXPECT_TRUE(modalityDescriptor(m).usesPool) << toString(m);
    EXPECT_TRUE(modalityDescriptor(m).budgeted) << toString(m);
  }
  EXPECT_EQ(modalityLabel(Modality::EStop), "E-stop");
}

TEST(ModalityTable, EveryPayloadRoundTripsThroughItsJson) {
  const testing::SolvedFixture& fixture = testing::registryFixture("lavaworld");
  FeedbackSettings settings = testing::smallSettings(400);
  const CandidateAtoms candidates =
      generateCandidateAtoms(fixture.family, fixture.solved, {0, 1, 2, 3}, settings, 11, 2);
  PerModality<int> seen{};
  for (const EnvironmentCandidates& env : candidates.environments) {
    const Mdp& mdp = fixture.family.mdps[static_cast<std::size_t>(env.familyIndex)];
    for (std::size_t i = 0; i < env.atoms.size(); ++i) {
      const Atom& atom = env.atoms[i];
      std::set<int> referenced;
      const std::string text = payloadJson(atom.payload, referenced).dump();
      std::map<int, Trajectory> carried;  // the pool trajectories a result file carries beside the atom
      for (const int index : referenced) carried.emplace(index, env.pool.trajectory(index));
      const std::string where = "atoms[" + std::to_string(i) + "].payload";
      const PayloadSource source{mdp,
                                 [&carried](int index) -> const Trajectory* {
                                   const auto it = carried.find(index);
                                   return it == carried.end() ? nullptr : &it->second;
                                 },
                                 where};
      const AtomPayload read = payloadFromJson(atom.modality(), nlohmann::json::parse(text), source);
      EXPECT_EQ(read, atom.payload) << toString(atom.modality()) << " " << text;
      ++seen[atom.modality()];
    }
  }
  for (const Modality m : kAllModalities) EXPECT_GT(seen[m], 0) << toString(m);
}

// The cost a descriptor declares bounds what its generator makes: no more atoms, no atom with more rows.
TEST(ModalityTable, EveryCostBoundsWhatItsGeneratorMakes) {
  const testing::SolvedFixture& fixture = testing::registryFixture("lavaworld");
  for (const char* teacher : {"rational", "equal:0.5", "boltzmann:2"}) {
    FeedbackSettings settings = testing::smallSettings(400);
    for (const Modality m : kAllModalities) settings.teacher[m] = parseTeacherModel(teacher);
    const CandidateAtoms candidates =
        generateCandidateAtoms(fixture.family, fixture.solved, {0, 1, 2, 3}, settings, 11, 2);
    for (const EnvironmentCandidates& env : candidates.environments) {
      const Mdp& mdp = fixture.family.mdps[static_cast<std::size_t>(env.familyIndex)];
      for (const Modality m : kAllModalities) {
        const ModalityDescriptor& d = modalityDescriptor(m);
        const ModalityCost cost = d.cost(ModalityCostInput{
            .states = static_cast<double>(mdp.numNonTerminal()),
            .actions = static_cast<double>(mdp.numActions()),
            .features = static_cast<double>(mdp.featureDim()),
            .pool = d.usesPool ? static_cast<double>(mdp.numNonTerminal()) * settings.trajsPerState : 0.0,
            .queries = static_cast<double>(env.queries[m]),
            .settings = settings});
        const std::span<const Atom> atoms = env.atomsOf(m);
        EXPECT_LE(static_cast<double>(atoms.size()), cost.atoms) << toString(m) << " " << teacher;
        for (const Atom& atom : atoms)
          EXPECT_LE(static_cast<double>(atom.rows.size()), cost.rowsPerAtom) << toString(m) << " " << teacher;
        EXPECT_GE(cost.steps, 0.0) << toString(m);
      }
    }
  }
}

std::string readError(Modality modality, const std::string& text, const Mdp& mdp) {
  const PayloadSource source{mdp, {}, "atoms[7].payload"};
  try {
    (void)payloadFromJson(modality, nlohmann::json::parse(text), source);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ModalityTable, ReadersRejectBadPayloadsNamingThePlace) {
  const Mdp mdp = testing::oneHotGridMdp(3, 3, 2, 2);  // 9 states, 4 actions
  const auto expectError = [&](Modality m, const std::string& text, const std::string& part) {
    const std::string error = readError(m, text, mdp);
    EXPECT_NE(error.find("atoms[7].payload"), std::string::npos) << text << " → " << error;
    EXPECT_NE(error.find(part), std::string::npos) << text << " → " << error;
  };
  expectError(Modality::Demonstration, R"({"states": [9], "actions": [0]})", "out of range");
  expectError(Modality::Demonstration, R"({"states": [1, 2], "actions": [0]})", "as many of each");
  expectError(Modality::Demonstration, R"({"states": [1], "actions": [4]})", "out of range");
  expectError(Modality::Demonstration, R"({"states": [1]})", "missing \"actions\"");
  expectError(Modality::Comparison, R"({"preferred": 3, "other": 3})", "two trajectories");
  expectError(Modality::Comparison, R"({"preferred": -1, "other": 3})", "out of range");
  expectError(Modality::Comparison, R"({"preferred": 1, "other": 3})", "not in the file");
  expectError(Modality::EStop, R"({"rollout": 1.5, "halt_time": 0, "halt": "stay"})", "expected an integer");
  expectError(Modality::Correction, R"([1, 2])", "expected an object");
}

}  // namespace
}  // namespace hscot
