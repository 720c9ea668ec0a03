#include "hscot/feedback/ModalityTable.hpp"

#include "hscot/core/Error.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <utility>
#include <variant>

namespace hscot {
namespace {

template <std::size_t... I>
constexpr std::array<const ModalityDescriptor& (*)(), sizeof...(I)> descriptorTable(std::index_sequence<I...>) {
  return {&modalityDescriptorOf<std::variant_alternative_t<I, AtomPayload>>...};
}

/// One descriptor per modality, in Modality's order as AtomPayload's alternatives are (each defined in its modality's
/// source file: a modality without one does not link).
constexpr auto kDescriptors = descriptorTable(std::make_index_sequence<std::variant_size_v<AtomPayload>>{});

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

nlohmann::ordered_json modalityListingJson() {
  constexpr std::array kLikelihoodNames{"bradley-terry", "softmax", "plackett-luce"};
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const ModalityNames& m : kModalityNames)
    out.push_back({{"name", m.name},
                   {"label", m.label},
                   {"column", m.column},
                   {"likelihood", kLikelihoodNames[static_cast<std::size_t>(m.likelihood)]},
                   {"always_listed", m.listedAlways}});
  return out;
}

nlohmann::ordered_json trajectoryJson(std::span<const StateId> states, std::span<const ActionId> actions) {
  nlohmann::ordered_json out;
  out["states"] = std::vector<StateId>(states.begin(), states.end());
  out["actions"] = std::vector<ActionId>(actions.begin(), actions.end());
  return out;
}

}  // namespace hscot
