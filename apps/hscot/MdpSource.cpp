#include "MdpSource.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/Registry.hpp"

namespace hscot::cli {

bool looksLikeFile(const std::string& argument) {
  return argument.ends_with(".json") || argument.find('/') != std::string::npos;
}

MdpDocument loadMdp(const std::string& argument, std::uint64_t seed, int index) {
  if (looksLikeFile(argument)) return readMdpDocument(argument);
  EnvironmentFamily family = makeEnvironmentFamily(argument, seed);
  if (index < 0 || static_cast<std::size_t>(index) >= family.size())
    throwInvalid("--index {} is out of range: {} has {} members (0..{})", index, argument, family.size(),
                 family.size() - 1);
  const auto i = static_cast<std::size_t>(index);
  MdpDocument document{family.mdps[i], family.trueReward, seed, family.name, index, std::nullopt};
  if (i < family.layouts.size()) document.layout = family.layouts[i];
  return document;
}

}  // namespace hscot::cli
