#include "hscot/env/TwoMdpExample.hpp"

#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/FourMoveGrid.hpp"
#include "hscot/env/LayoutText.hpp"

namespace hscot {
namespace {

constexpr int kRed = 0;

Mdp buildExampleMdp(const GridLayout& layout, std::string name) {
  Matrix cellFeatures = Matrix::Zero(static_cast<Eigen::Index>(layout.cells.size()), 2);
  for (std::size_t cell = 0; cell < layout.cells.size(); ++cell)
    cellFeatures(static_cast<Eigen::Index>(cell), layout.colors[cell] == kRed ? 0 : 1) = 1.0;
  FourMoveGridOptions options;
  options.gamma = 0.99;
  options.name = std::move(name);
  options.featureNames = {"red", "blue"};
  return buildFourMoveGridMdp(layout, cellFeatures, options);
}

}  // namespace

EnvironmentFamily makeTwoMdpExample(std::uint64_t seed) {
  EnvironmentFamily family;
  family.name = "two-mdp";
  family.seed = seed;
  family.trueReward = Vector(2);
  family.trueReward << -0.9701425, -0.24253563;
  // Colour 0 = red, 1 = blue; a letter marks the terminal cell (ASCII layout format).
  family.layouts.push_back(parseAsciiLayout("10B\n111\n"));
  family.layouts.push_back(parseAsciiLayout("B11\n110\n"));
  family.mdps.push_back(buildExampleMdp(family.layouts[0], "two-mdp[0]"));
  family.mdps.push_back(buildExampleMdp(family.layouts[1], "two-mdp[1]"));
  return family;
}

FamilyKind twoMdpFamilyKind() {
  FamilyKind kind;
  kind.name = "two-mdp";
  kind.seeded = false;
  kind.description = "the paper's Fig. 4 example: two 2×3 GridWorlds with red and blue cells (no parameters)";
  kind.resolve = [](FamilySpec& spec, const std::filesystem::path&) {
    spec.dimension = 2;
    spec.shape = familyShapeOf(makeTwoMdpExample(0));
  };
  kind.make = [](const FamilySpec&, std::uint64_t seed, int) { return makeTwoMdpExample(seed); };  // both members
  return kind;
}

}  // namespace hscot
