#include "hscot/experiment/ResultJson.hpp"

#include <cmath>
#include <variant>

namespace hscot {

using Json = nlohmann::ordered_json;

Json vectorJson(const Eigen::Ref<const Vector>& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

Json betaJson(double beta) { return std::isinf(beta) ? Json(nullptr) : Json(beta); }

Json trajectoryJson(std::span<const StateId> states, std::span<const ActionId> actions) {
  Json out;
  out["states"] = std::vector<StateId>(states.begin(), states.end());
  out["actions"] = std::vector<ActionId>(actions.begin(), actions.end());
  return out;
}

Json payloadJson(const AtomPayload& payload, std::set<int>& referenced) {
  Json out;
  if (const auto* demo = std::get_if<DemonstrationAtom>(&payload)) {
    out["states"] = demo->states;
    out["actions"] = demo->actions;
  } else if (const auto* comparison = std::get_if<ComparisonAtom>(&payload)) {
    out["preferred"] = comparison->preferred;
    out["other"] = comparison->other;
    referenced.insert({comparison->preferred, comparison->other});
  } else if (const auto* estop = std::get_if<EStopAtom>(&payload)) {
    out["rollout"] = estop->rollout;
    out["halt_time"] = estop->haltTime;
    out["halt"] = estop->halt == EStopHalt::Stay ? "stay" : "truncate";
    referenced.insert(estop->rollout);
  } else if (const auto* correction = std::get_if<CorrectionAtom>(&payload)) {
    out["rollout"] = correction->rollout;
    referenced.insert(correction->rollout);
    if (correction->correctedPoolIndex >= 0) {
      out["corrected_pool_index"] = correction->correctedPoolIndex;
      referenced.insert(correction->correctedPoolIndex);
    } else {
      out["corrected"] = trajectoryJson(correction->corrected.states(), correction->corrected.actions());
    }
  }
  return out;
}

Json countsJson(const UniverseCounts& c) {
  Json out;
  out["raw_rows"] = c.rawRows;
  out["zero_rows"] = c.zeroRows;
  out["distinct_rows"] = c.distinctRows;
  out["non_redundant_rows"] = c.nonRedundantRows;
  out["universe_elements"] = c.universeElements;
  return out;
}

}  // namespace hscot
