#pragma once
// FamilySpec: how to make an environment family, fully resolved (docs/environments/your-own.md). A family kind
// (env/FamilyKind.hpp) with a value for each of its parameters, a name, an optional true-reward override and, for
// families read from files, the files matched, with a digest of each file's bytes. Configs, the registry's named
// configurations and the Python module all produce one; the result file records it (familyRecordJson), and the
// config hash covers it, so a changed parameter or an edited member file is a different cell.

#include "hscot/core/Types.hpp"
#include "hscot/env/FamilyParameters.hpp"
#include "hscot/env/StateFeatures.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hscot {

/// One file of a family read from files.
struct FamilyFile {
  std::string source;          ///< the path as reported: relative to the folder the paths were given in
  std::filesystem::path path;  ///< where it is read from
  std::string digest;          ///< FNV-1a 64 of the file's bytes, 16 hex digits
  bool operator==(const FamilyFile&) const = default;
};

/// What the kind's resolve step knows of a family's size before it is made: K and bounds on every member's S, A,
/// successors per (s, a) and γ (0: not known). The cost estimate of a run reads it (config/CostEstimate.hpp).
struct FamilyShape {
  int members = 0;     ///< K
  int states = 0;      ///< the most states a member has
  int actions = 0;     ///< A
  int successors = 0;  ///< the most successors of one (s, a)
  double gamma = 0.0;  ///< the largest discount γ
};

struct FamilySpec {
  std::string name;                  ///< names the family, its members ("<name>[i]"), cells and report domains
  std::string kind;                  ///< a family kind (familyKinds()), or "mdps" for a family built in memory
  FamilyParameters parameters;       ///< every parameter of the kind, defaults filled in
  std::optional<Vector> trueReward;  ///< replaces the kind's w* (used as given, not normalised)
  FeatureKind features = FeatureKind::Family;  ///< the kind's own features, or tabular ones (env/StateFeatures.hpp)
  std::vector<FamilyFile> files;     ///< kind "files": the matched files, in member order
  int dimension = 0;                 ///< d when known before the family is made (0: not known yet)
  FamilyShape shape;                 ///< filled by the kind's resolve step (0s: not known yet)
};

/// The rule for a true reward w* however it arrives (a config's true_reward, --true-reward, Python): d finite
/// entries, not all zero. "" when w satisfies it, else the problem: "entry 2 is not a finite number", "is all zeros:
/// no reward direction".
[[nodiscard]] std::string trueRewardProblem(const Vector& w);

/// FNV-1a (64 bit) of `bytes` as 16 hex digits: the digest of member files and in-memory members.
[[nodiscard]] std::string contentDigest(std::string_view bytes);

}  // namespace hscot
