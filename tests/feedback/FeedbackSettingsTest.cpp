// FeedbackSettings: requested modalities and every validation error.
#include "hscot/feedback/FeedbackSettings.hpp"



#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace hscot {
namespace {

void expectInvalid(const FeedbackSettings& settings, const std::string& fragment) {
  try {
    settings.validate();
    ADD_FAILURE() << "expected std::invalid_argument mentioning " << fragment;
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

TEST(FeedbackSettings, DefaultsAreValidAndRequestOnlyDemonstrations) {
  const FeedbackSettings settings;
  EXPECT_NO_THROW(settings.validate());
  EXPECT_TRUE(settings.requested(Modality::Demonstration));
  EXPECT_FALSE(settings.requested(Modality::Comparison));
  EXPECT_FALSE(settings.requested(Modality::EStop));
  EXPECT_FALSE(settings.requested(Modality::Correction));
}

TEST(FeedbackSettings, ValidateNamesTheBadSetting) {
  const std::vector<std::pair<std::function<void(FeedbackSettings&)>, std::string>> cases = {
      {[](FeedbackSettings& s) { s.modalities.clear(); }, "modalities: empty"},
      {[](FeedbackSettings& s) {
         s.modalities = {Modality::EStop, Modality::EStop};
       },
       "\"estop\" is listed twice"},
      {[](FeedbackSettings& s) { s.modalities = {static_cast<Modality>(7)}; }, "modalities[0]"},
      {[](FeedbackSettings& s) { s.trajsPerState = 0; }, "trajsPerState: got 0"},
      {[](FeedbackSettings& s) { s.maxHorizon = -3; }, "maxHorizon: got -3"},
      {[](FeedbackSettings& s) { s.totalBudget = -1; }, "totalBudget"},
      {[](FeedbackSettings& s) { s.demoCount = 0; }, "demoCount"},
      {[](FeedbackSettings& s) { s.demoLength = 0; }, "demoLength"},
      {[](FeedbackSettings& s) { s.correctionTrials = -1; }, "correctionTrials"},
      {[](FeedbackSettings& s) { s.demoCandidates = static_cast<DemonstrationCandidates>(9); }, "demoCandidates"},
      {[](FeedbackSettings& s) { s.estopHalt = static_cast<EStopHalt>(9); }, "estopHalt"},
      {[](FeedbackSettings& s) { s.estopRule = static_cast<EStopRule>(9); }, "estopRule"},
      {[](FeedbackSettings& s) { s.teacher[Modality::EStop] = {TeacherModelKind::Boltzmann, 0.0}; }, "teacher[estop]: boltzmann: β must be in"},
      {[](FeedbackSettings& s) { s.teacher[Modality::Comparison] = TeacherModel::mistake(std::nan("")); }, "teacher[comparison]: mistake: p must be in [0, 1)"},
      {[](FeedbackSettings& s) { s.estopReferenceBeta = std::numeric_limits<double>::infinity(); },
       "estopReferenceBeta"},
  };
  for (const auto& [mutate, fragment] : cases) {
    FeedbackSettings settings;
    mutate(settings);
    expectInvalid(settings, fragment);
  }
  FeedbackSettings all;
  all.modalities = {Modality::Correction, Modality::Comparison};
  all.totalBudget = 0;
  all.correctionTrials = 0;
  EXPECT_NO_THROW(all.validate());
  EXPECT_TRUE(all.requested(Modality::Correction));
  EXPECT_FALSE(all.requested(Modality::Demonstration));
}

}  // namespace
}  // namespace hscot
