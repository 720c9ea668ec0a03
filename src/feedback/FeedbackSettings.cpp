#include "hscot/feedback/FeedbackSettings.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/feedback/ModalityTable.hpp"

#include <algorithm>
#include <cmath>

namespace hscot {

bool FeedbackSettings::requested(Modality m) const {
  if (m == Modality::Demonstration && alwaysAddDemonstrations) return true;
  return std::find(modalities.begin(), modalities.end(), m) != modalities.end();
}

namespace {
const ModalityOption* declaredOption(Modality m, std::string_view name) {
  for (const ModalityOption& option : modalityDescriptor(m).options)
    if (option.name == name) return &option;
  return nullptr;
}
}  // namespace

int FeedbackSettings::modalityOption(Modality m, std::string_view name) const {
  const ModalityOption* option = declaredOption(m, name);
  if (option == nullptr) throwInvalid("FeedbackSettings: the {} modality has no option \"{}\"", toString(m), name);
  const auto it = modalityOptions.find(std::string(toString(m)) + "." + std::string(name));
  return it == modalityOptions.end() ? option->defaultValue : it->second;
}

void FeedbackSettings::validate() const {
  if (modalities.empty()) throwInvalid("FeedbackSettings.modalities: empty, expected at least one modality");
  for (std::size_t i = 0; i < modalities.size(); ++i) {
    const std::size_t m = modalityIndex(modalities[i]);
    if (m >= kModalityCount)
      throwInvalid("FeedbackSettings.modalities[{}]: value {} is not a modality, expected 0..{}", i, m,
                   kModalityCount - 1);
    for (std::size_t j = 0; j < i; ++j)
      if (modalities[j] == modalities[i])
        throwInvalid("FeedbackSettings.modalities: \"{}\" is listed twice (entries {} and {})", toString(modalities[i]),
                     j, i);
  }
  auto requireAtLeast = [](int value, int least, std::string_view name) {
    if (value < least) throwInvalid("FeedbackSettings.{}: got {}, expected ≥ {}", name, value, least);
  };
  requireAtLeast(trajsPerState, 1, "trajsPerState");
  requireAtLeast(maxHorizon, 1, "maxHorizon");
  requireAtLeast(totalBudget, 0, "totalBudget");
  requireAtLeast(segmentLength, 0, "segmentLength");
  if (segmentLength > maxHorizon)
    throwInvalid("FeedbackSettings.segmentLength: got {}, expected ≤ maxHorizon = {} (a segment is part of a rollout)",
                 segmentLength, maxHorizon);
  requireAtLeast(demoCount, 1, "demoCount");
  requireAtLeast(demoLength, 1, "demoLength");
  requireAtLeast(correctionTrials, 0, "correctionTrials");
  switch (demoCandidates) {
    case DemonstrationCandidates::EveryState:
    case DemonstrationCandidates::SampledStates:
    case DemonstrationCandidates::Trajectories:
      break;
    default:
      throwInvalid("FeedbackSettings.demoCandidates: value {} is not a choice, expected 0..2",
                   static_cast<int>(demoCandidates));
  }
  if (estopHalt != EStopHalt::Stay && estopHalt != EStopHalt::Truncate)
    throwInvalid("FeedbackSettings.estopHalt: value {} is not a choice, expected 0..1", static_cast<int>(estopHalt));
  if (estopRule != EStopRule::BestHaltedReturn && estopRule != EStopRule::Reference)
    throwInvalid("FeedbackSettings.estopRule: value {} is not a choice, expected 0..1", static_cast<int>(estopRule));
  for (const Modality m : kAllModalities) {
    try {
      validateTeacherModel(teacher[m]);
    } catch (const std::invalid_argument& error) {
      throwInvalid("FeedbackSettings.teacher[{}]: {}", toString(m), error.what());
    }
  }
  for (const auto& [key, value] : modalityOptions) {
    const std::size_t dot = key.find('.');
    const auto m = modalityFromString(std::string_view(key).substr(0, dot));
    const ModalityOption* option =
        m && dot != std::string::npos ? declaredOption(*m, std::string_view(key).substr(dot + 1)) : nullptr;
    if (option == nullptr) throwInvalid("FeedbackSettings.modalityOptions: \"{}\" is not a modality's option", key);
    if (value < option->minimum || value > option->maximum)
      throwInvalid("FeedbackSettings.modalityOptions[{}]: got {}, expected {}..{}", key, value, option->minimum,
                   option->maximum);
  }
  const TeacherModelKind estopTeacher = teacher[Modality::EStop].kind;
  if (estopRule == EStopRule::Reference && estopTeacher != TeacherModelKind::Rational &&
      estopTeacher != TeacherModelKind::Boltzmann)
    throwInvalid("FeedbackSettings.teacher[estop]: \"{}\" cannot answer under feedback.estop.rule = \"reference\" (the "
                 "authors' rule has its own β, reference_beta)",
                 toString(teacher[Modality::EStop]));
  if (equalAnswers != EqualAnswers::Pair && equalAnswers != EqualAnswers::None)
    throwInvalid("FeedbackSettings.equalAnswers: value {} is not a choice, expected 0..1",
                 static_cast<int>(equalAnswers));
  if (!(estopReferenceBeta > 0.0) || !(estopReferenceBeta <= kMaxFiniteBeta))
    throwInvalid("FeedbackSettings.estopReferenceBeta: got {:.6g}, expected 0 < β ≤ {:g}", estopReferenceBeta,
                 kMaxFiniteBeta);
}

}  // namespace hscot
