#include "hscot/feedback/ModalityTable.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/feedback/Comparison.hpp"
#include "hscot/feedback/Correction.hpp"
#include "hscot/feedback/Demonstration.hpp"
#include "hscot/feedback/EStop.hpp"

#include <nlohmann/json.hpp>

#include <array>

namespace hscot {
namespace {

/// One descriptor per modality, in Modality's order (each defined in its modality's source file).
constexpr std::array kDescriptors{&demonstrationModality, &comparisonModality, &estopModality, &correctionModality};
static_assert(kDescriptors.size() == kModalityCount, "every modality needs its descriptor in kDescriptors");

}  // namespace

const ModalityDescriptor& modalityDescriptor(Modality modality) {
  const std::size_t i = modalityIndex(modality);
  if (i >= kDescriptors.size()) throwInvalid("modality {} is not in the modality table", i);
  const ModalityDescriptor& descriptor = kDescriptors[i]();
  if (descriptor.modality != modality)
    throwInvalid("the modality table lists {} at the place of {}", toString(descriptor.modality), toString(modality));
  return descriptor;
}

nlohmann::ordered_json payloadJson(const AtomPayload& payload, std::set<int>& referenced) {
  return modalityDescriptor(modalityOf(payload)).payloadToJson(payload, referenced);
}

AtomPayload payloadFromJson(Modality modality, const nlohmann::json& json, const PayloadSource& source) {
  return modalityDescriptor(modality).payloadFromJson(json, source);
}

nlohmann::ordered_json trajectoryJson(std::span<const StateId> states, std::span<const ActionId> actions) {
  nlohmann::ordered_json out;
  out["states"] = std::vector<StateId>(states.begin(), states.end());
  out["actions"] = std::vector<ActionId>(actions.begin(), actions.end());
  return out;
}

}  // namespace hscot
