#include "hscot/env/FamilyPack.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"

namespace hscot {
namespace {

constexpr const char* kFamilyPackFormat = "hscot-family";
constexpr int kFamilyPackVersion = 1;

}  // namespace

bool isFamilyPackJson(const nlohmann::json& json) {
  return json.is_object() && json.contains("format") && json["format"] == kFamilyPackFormat;
}

nlohmann::ordered_json toJson(const FamilyPack& pack) {
  nlohmann::ordered_json out;
  out["format"] = kFamilyPackFormat;
  out["version"] = kFamilyPackVersion;
  out["name"] = pack.name;
  if (pack.trueReward) {
    nlohmann::ordered_json w = nlohmann::ordered_json::array();
    for (Eigen::Index i = 0; i < pack.trueReward->size(); ++i) w.push_back((*pack.trueReward)(i));
    out["true_reward"] = std::move(w);
  }
  nlohmann::ordered_json members = nlohmann::ordered_json::array();
  for (const MdpDocument& member : pack.members) members.push_back(toJson(member));
  out["members"] = std::move(members);
  return out;
}

FamilyPack familyPackFromJson(const nlohmann::json& json) {
  if (!isFamilyPackJson(json)) throwInvalid("format: expected \"{}\"", kFamilyPackFormat);
  const auto version = json.find("version");
  if (version == json.end() || !version->is_number_integer() || version->get<std::int64_t>() != kFamilyPackVersion)
    throwInvalid("version: expected {}", kFamilyPackVersion);
  for (const auto& [key, value] : json.items())
    if (key != "format" && key != "version" && key != "name" && key != "true_reward" && key != "members")
      throwInvalid("unknown field \"{}\" (known: format, version, name, true_reward, members)", key);
  FamilyPack pack;
  if (json.contains("name")) {
    if (!json["name"].is_string()) throwInvalid("name: expected a string");
    pack.name = json["name"].get<std::string>();
  }
  if (json.contains("true_reward")) {
    const nlohmann::json& w = json["true_reward"];
    if (!w.is_array() || w.empty()) throwInvalid("true_reward: expected a non-empty array of numbers");
    Vector v(static_cast<Eigen::Index>(w.size()));
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (!w[i].is_number()) throwInvalid("true_reward[{}]: expected a number", i);
      v(static_cast<Eigen::Index>(i)) = w[i].get<double>();
    }
    pack.trueReward = v;
  }
  const auto members = json.find("members");
  if (members == json.end() || !members->is_array() || members->empty())
    throwInvalid("members: expected a non-empty array of MDP JSON documents");
  for (std::size_t i = 0; i < members->size(); ++i) {
    try {
      pack.members.push_back(mdpDocumentFromJson((*members)[i]));
    } catch (const std::invalid_argument& error) {
      throwInvalid("members[{}]: {}", i, error.what());
    }
  }
  return pack;
}

FamilyPack packFamily(const EnvironmentFamily& family) {
  FamilyPack pack;
  pack.name = family.name;
  pack.trueReward = family.trueReward;
  for (std::size_t i = 0; i < family.size(); ++i) {
    MdpDocument member{family.mdps[i], std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
    if (i < family.layouts.size() && family.layouts[i].width > 0) member.layout = family.layouts[i];
    pack.members.push_back(std::move(member));
  }
  return pack;
}

void writeFamilyPack(const FamilyPack& pack, const std::filesystem::path& path) {
  writeFileAtomically(path, toJson(pack).dump(1) + "\n");
}

}  // namespace hscot
