#include "MdpSource.hpp"

#include "hscot/core/Error.hpp"

namespace hscot::cli {

bool looksLikeFile(const std::string& argument) {
  return argument.ends_with(".json") || argument.find('/') != std::string::npos;
}

void addMdpArgument(CLI::App& command, MdpArgument& argument, const char* what) {
  command.add_option("NAME", argument.name, what)->required();
  command.add_option("--seed", argument.seed, "root seed of the family")->capture_default_str();
  command.add_option("--index", argument.index, "which member of the family")->capture_default_str();
}

MdpDocument loadMdp(const MdpArgument& argument) {
  if (looksLikeFile(argument.name)) return readMdpDocument(argument.name);
  EnvironmentFamily family = makeEnvironmentFamily(argument.name, argument.seed);
  const int index = argument.index;
  if (index < 0 || static_cast<std::size_t>(index) >= family.size())
    throwInvalid("--index {} is out of range: {} has {} members (0..{})", index, argument.name, family.size(),
                 family.size() - 1);
  const auto i = static_cast<std::size_t>(index);
  MdpDocument document{family.mdps[i], family.trueReward, argument.seed, family.name, index, std::nullopt};
  if (i < family.layouts.size()) document.layout = family.layouts[i];
  return document;
}

}  // namespace hscot::cli
