#pragma once
// Reading atom payloads back from JSON (private to the library): the checks every modality's payloadFromJson shares.
// Each throws std::invalid_argument naming source.where and the key.

#include "hscot/core/Error.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/feedback/Trajectory.hpp"

#include <nlohmann/json.hpp>

#include <string_view>
#include <vector>

namespace hscot::payload {

/// The member `key` of an object.
inline const nlohmann::json& member(const nlohmann::json& json, std::string_view key, const PayloadSource& source) {
  if (!json.is_object()) throwInvalid("{}: expected an object", source.where);
  const auto it = json.find(key);
  if (it == json.end()) throwInvalid("{}: missing \"{}\"", source.where, key);
  return *it;
}

/// An integer in [0, limit) (limit < 0: no upper bound).
inline int index(const nlohmann::json& value, std::string_view key, long long limit, const PayloadSource& source) {
  if (!value.is_number_integer()) throwInvalid("{}.{}: expected an integer", source.where, key);
  const auto v = value.get<long long>();
  if (v < 0 || (limit >= 0 && v >= limit))
    throwInvalid("{}.{}: {} is out of range [0, {})", source.where, key, v, limit >= 0 ? std::to_string(limit) : "∞");
  return static_cast<int>(v);
}

inline int memberIndex(const nlohmann::json& json, std::string_view key, long long limit, const PayloadSource& source) {
  return index(member(json, key, source), key, limit, source);
}

/// An array of integers in [0, limit).
inline std::vector<int> indices(const nlohmann::json& json, std::string_view key, long long limit,
                                const PayloadSource& source) {
  const nlohmann::json& list = member(json, key, source);
  if (!list.is_array()) throwInvalid("{}.{}: expected an array", source.where, key);
  std::vector<int> out;
  out.reserve(list.size());
  for (const nlohmann::json& item : list) out.push_back(index(item, key, limit, source));
  return out;
}

/// A pool trajectory the file carries.
inline const Trajectory& poolTrajectory(int poolIndex, std::string_view key, const PayloadSource& source) {
  const Trajectory* t = source.poolTrajectory ? source.poolTrajectory(poolIndex) : nullptr;
  if (t == nullptr) throwInvalid("{}.{}: pool trajectory {} is not in the file", source.where, key, poolIndex);
  return *t;
}

/// {"states", "actions"}: a trajectory of source.mdp (every step possible).
inline Trajectory trajectory(const nlohmann::json& json, std::string_view key, const PayloadSource& source) {
  const int s = source.mdp.numStates();
  const int a = source.mdp.numActions();
  std::vector<StateId> states;
  std::vector<ActionId> actions;
  for (const int v : indices(json, "states", s, source)) states.push_back(v);
  for (const int v : indices(json, "actions", a, source)) actions.push_back(v);
  if (states.empty() || states.size() != actions.size() + 1)
    throwInvalid("{}.{}: {} states and {} actions, expected one state more than actions", source.where, key,
                 states.size(), actions.size());
  const bool terminal = source.mdp.isTerminal(states.back());
  Trajectory t(std::move(states), std::move(actions), terminal);
  t.validate(source.mdp);
  return t;
}

}  // namespace hscot::payload
