// The question table (include/hscot/queries/QuestionDescriptor.hpp): one descriptor per alternative of AtomPayload.

#include "hscot/queries/QuestionDescriptor.hpp"

#include "hscot/core/Cancellation.hpp"
#include "hscot/core/Error.hpp"

#include <array>
#include <utility>
#include <variant>

namespace hscot {
namespace {

template <std::size_t... I>
constexpr std::array<const QuestionDescriptor& (*)(), sizeof...(I)> questionTable(std::index_sequence<I...>) {
  return {&questionDescriptorOf<std::variant_alternative_t<I, AtomPayload>>...};
}

/// In Modality's order, as AtomPayload's alternatives are.
constexpr auto kQuestions = questionTable(std::make_index_sequence<std::variant_size_v<AtomPayload>>{});

}  // namespace

const QuestionDescriptor& questionDescriptor(Modality modality) {
  const std::size_t i = modalityIndex(modality);
  if (i >= kQuestions.size()) throwInvalid("modality {} has no question", i);
  const QuestionDescriptor& question = kQuestions[i]();
  if (question.modality != modality)
    throwInvalid("the question table lists {} at the place of {}", toString(question.modality), toString(modality));
  return question;
}

std::vector<std::string> trajectoryLabels(Modality modality, std::size_t count) {
  const QuestionDescriptor& question = questionDescriptor(modality);
  if (count < question.minTrajectories || count > question.maxTrajectories) {
    if (question.minTrajectories == question.maxTrajectories)
      throwInvalid("a {} query shows {} trajectories", toString(modality), question.minTrajectories);
    throwInvalid("a {} query shows {} to {} trajectories", toString(modality), question.minTrajectories,
                 question.maxTrajectories);
  }
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < count; ++i)
    labels.push_back(question.letteredTrajectories ? std::string(1, static_cast<char>('A' + i)) : "rollout");
  return labels;
}

nlohmann::ordered_json questionKindsJson() {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const Modality m : kAllModalities) {
    const QuestionDescriptor& q = questionDescriptor(m);
    out[std::string(toString(m))] = {{"label", modalityLabel(m)},
                                     {"title", q.title},
                                     {"instructions", q.instructions},
                                     {"answer", q.answerKind}};
  }
  return out;
}

Query emptyQuery(Modality modality, int environment) {
  Query q;
  q.modality = modality;
  q.environment = environment;
  q.prompt = std::string(questionDescriptor(modality).prompt);
  return q;
}

void addPreferenceRow(std::vector<Vector>& rows, const Vector& preferred, const Vector& other) {
  Vector v = preferred - other;
  if (!isCancellation(v.norm(), std::max(preferred.norm(), other.norm()))) rows.push_back(std::move(v));
}

}  // namespace hscot
