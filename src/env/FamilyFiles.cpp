#include "hscot/env/FamilyFiles.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/InputFile.hpp"
#include "hscot/core/JsonInput.hpp"
#include "hscot/env/FamilyPack.hpp"
#include "hscot/env/LayoutMdp.hpp"
#include "hscot/env/MdpJson.hpp"

#include <glob.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace hscot {
namespace {

namespace fs = std::filesystem;

constexpr double kRewardAgreement = 1e-9;

/// Two carried true rewards are the same one: equal length, entries within kRewardAgreement.
bool sameReward(const Vector& a, const Vector& b) {
  return a.size() == b.size() && (a - b).cwiseAbs().maxCoeff() <= kRewardAgreement;
}

bool isPattern(const std::string& path) { return path.find_first_of("*?[") != std::string::npos; }

bool isMemberFileName(const fs::path& path) {
  const std::string name = path.filename().string();
  if (name.empty() || name.front() == '.') return false;
  const std::string extension = path.extension().string();
  return extension == ".json" || extension == ".txt" || extension == ".layout";
}

/// The path as reported: relative to `folder` when it was given relative.
std::string sourceOf(const fs::path& found, const fs::path& folder, bool givenRelative) {
  if (!givenRelative || folder.empty()) return found.generic_string();
  return found.lexically_relative(folder).generic_string();
}

std::vector<fs::path> globMatches(const fs::path& pattern) {
  glob_t result{};
  const int status = ::glob(pattern.c_str(), 0, nullptr, &result);
  std::vector<fs::path> matches;
  if (status == 0)
    for (std::size_t i = 0; i < result.gl_pathc; ++i) matches.emplace_back(result.gl_pathv[i]);
  ::globfree(&result);
  std::sort(matches.begin(), matches.end(), [](const fs::path& a, const fs::path& b) { return a.string() < b.string(); });
  return matches;
}

std::vector<fs::path> folderFiles(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file() && isMemberFileName(entry.path())) files.push_back(entry.path());
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) { return a.string() < b.string(); });
  return files;
}

/// One environment read from a file, with what it carries.
struct MemberDocument {
  MdpDocument document;
  std::string source;
};

LayoutMdpOptions layoutOptions(const FamilyParameters& parameters) {
  LayoutMdpOptions options;
  options.format = *layoutFormatFromString(parameters.text("layout_format"));
  options.rules = *layoutRulesFromString(parameters.text("layout_rules"));
  options.colors = parameters.integer("colors");
  options.gamma = parameters.number("gamma");
  options.slip = parameters.number("slip");
  options.featureNames = parameters.texts("feature_names");
  return options;
}

/// The members of one file. Errors are prefixed with the file's source.
std::vector<MemberDocument> readMembers(const FamilyFile& file, const LayoutMdpOptions& options, bool checkDigest) {
  const std::string bytes = readTextFile(file.path);
  if (checkDigest && contentDigest(bytes) != file.digest)
    throwInvalid("{}: the file changed since the family was resolved (digest {}, now {})", file.source, file.digest,
                 contentDigest(bytes));
  std::vector<MemberDocument> members;
  try {
    if (file.path.extension() == ".json") {
      const nlohmann::json json = parseJsonDocument(bytes, "");  // the catch below adds the file
      if (isFamilyPackJson(json)) {
        FamilyPack pack = familyPackFromJson(json);
        for (std::size_t i = 0; i < pack.members.size(); ++i) {
          MdpDocument& member = pack.members[i];
          if (pack.trueReward && member.trueReward && !sameReward(*member.trueReward, *pack.trueReward))
            throwInvalid("members[{}]: true_reward differs from the family file's", i);
          if (!member.trueReward) member.trueReward = pack.trueReward;
          members.push_back({std::move(member), fmt::format("{} members[{}]", file.source, i)});
        }
      } else {
        members.push_back({mdpDocumentFromJson(json), file.source});
      }
    } else {
      LayoutMdpOptions named = options;
      named.name = file.path.stem().string();
      LayoutMdp built = mdpFromLayoutText(bytes, named);
      members.push_back({MdpDocument{std::move(built.mdp), std::move(built.trueReward), std::nullopt, std::nullopt,
                                     std::nullopt, std::move(built.layout)},
                         file.source});
    }
  } catch (const std::invalid_argument& error) {
    throwInvalid("{}: {}", file.source, error.what());
  }
  return members;
}

std::string formatWeights(const Vector& w) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < w.size(); ++i) out += fmt::format("{}{:.6g}", i ? ", " : "", w(i));
  return out + "]";
}

/// Every member of the spec's files, checked for a common d and γ, and the family's w*.
EnvironmentFamily assembleFamily(const FamilySpec& spec, bool checkDigests, bool requireTrueReward) {
  const LayoutMdpOptions options = layoutOptions(spec.parameters);
  std::vector<MemberDocument> members;
  for (const FamilyFile& file : spec.files)
    for (MemberDocument& member : readMembers(file, options, checkDigests)) members.push_back(std::move(member));
  if (members.empty()) throwInvalid("paths: no environments");

  const MemberDocument& first = members.front();
  EnvironmentFamily family;
  family.name = spec.name;
  bool anyLayout = false;
  for (const MemberDocument& member : members) {
    const Mdp& mdp = member.document.mdp;
    if (mdp.featureDim() != first.document.mdp.featureDim())
      throwInvalid("{}: d = {} features, expected {} like {}", member.source, mdp.featureDim(),
                   first.document.mdp.featureDim(), first.source);
    if (mdp.gamma() != first.document.mdp.gamma())
      throwInvalid("{}: gamma = {}, expected {} like {}", member.source, mdp.gamma(), first.document.mdp.gamma(),
                   first.source);
    anyLayout = anyLayout || member.document.layout.has_value();
  }
  if (spec.trueReward) {
    if (spec.trueReward->size() != first.document.mdp.featureDim())
      throwInvalid("true_reward: {} entries, expected d = {} like {}", spec.trueReward->size(),
                   first.document.mdp.featureDim(), first.source);
    family.trueReward = *spec.trueReward;
  } else if (!requireTrueReward) {
    // Looked at, not taught: the members' common w* when they carry one, else none.
    const bool agree = std::all_of(members.begin(), members.end(), [&](const MemberDocument& member) {
      return member.document.trueReward && first.document.trueReward &&
             sameReward(*member.document.trueReward, *first.document.trueReward);
    });
    if (agree) family.trueReward = *first.document.trueReward;
  } else {
    for (const MemberDocument& member : members) {
      if (!member.document.trueReward)
        throwInvalid("{}: carries no true_reward; set environment.true_reward, or add one to every file", member.source);
      const Vector& w = *member.document.trueReward;
      const Vector& w0 = *first.document.trueReward;
      if (!sameReward(w, w0))
        throwInvalid("{}: true_reward {} differs from {} of {}; set environment.true_reward to choose one",
                     member.source, formatWeights(w), formatWeights(w0), first.source);
    }
    family.trueReward = *first.document.trueReward;
  }
  for (MemberDocument& member : members) {
    if (anyLayout) family.layouts.push_back(member.document.layout.value_or(GridLayout{}));
    family.mdps.push_back(std::move(member.document.mdp));
  }
  return family;
}

}  // namespace

std::vector<FamilyFile> resolveFamilyPaths(const std::vector<std::string>& paths, const fs::path& folder) {
  if (paths.empty())
    throwInvalid("paths: is empty: list MDP JSON files, family files, layout texts, folders or glob patterns");
  std::vector<FamilyFile> files;
  std::set<fs::path> seen;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::string& given = paths[i];
    const std::string where = fmt::format("paths[{}] \"{}\"", i, given);
    if (given.empty()) throwInvalid("{}: empty path", where);
    const fs::path givenPath(given);
    const bool relative = givenPath.is_relative();
    const fs::path full = relative && !folder.empty() ? folder / givenPath : givenPath;
    std::vector<fs::path> found;
    std::error_code error;
    if (isPattern(given)) {
      for (const fs::path& match : globMatches(full)) {
        if (fs::is_directory(match, error)) {
          for (const fs::path& inner : folderFiles(match)) found.push_back(inner);
        } else {
          found.push_back(match);
        }
      }
      if (found.empty()) throwInvalid("{}: matches no file", where);
    } else if (fs::is_directory(full, error)) {
      found = folderFiles(full);
      if (found.empty()) throwInvalid("{}: the folder holds no .json, .txt or .layout file", where);
    } else if (fs::is_regular_file(full, error)) {
      found.push_back(full);
    } else if (fs::symlink_status(full, error).type() == fs::file_type::not_found) {
      throwInvalid("{}: no such file or folder", where);
    } else {
      try {  // something that is neither (a FIFO, a device, a symlink loop): the true reason
        (void)requireInputFile(full);
      } catch (const std::invalid_argument& e) {
        throwInvalid("{}: {}", where, e.what());
      }
      found.push_back(full);
    }
    for (const fs::path& path : found) {
      const fs::path canonical = fs::weakly_canonical(path, error);
      if (!seen.insert(error ? path : canonical).second)
        throwInvalid("{}: {} is already a member (a file may be listed once)", where, path.generic_string());
      files.push_back({sourceOf(path, folder, relative), path, contentDigest(readTextFile(path))});
    }
  }
  return files;
}

EnvironmentFamily readFamilyFiles(const FamilySpec& spec, std::uint64_t seed, bool requireTrueReward) {
  EnvironmentFamily family = assembleFamily(spec, true, requireTrueReward);
  family.seed = seed;
  return family;
}

FamilyKind filesFamilyKind() {
  FamilyKind kind;
  kind.name = "files";
  kind.seeded = false;
  kind.description = "your own environments: MDP JSON files, family files and layout texts, one environment each";
  const LayoutMdpOptions defaults;
  kind.parameters = {
      {"paths", std::vector<std::string>{},
       "files, folders and glob patterns of MDP JSON files, family files and layout texts", 0, 0, {}},
      {"layout_format", std::string("auto"), "layout texts: \"ascii\", \"minigrid\" (pprint_grid) or \"auto\"", 0, 0,
       {"auto", "ascii", "minigrid"}},
      {"layout_rules", std::string("auto"),
       "layout texts: the cell rules, \"gridworld\", \"lavaworld\", \"minigrid-lava\" or \"auto\"", 0, 0,
       {"auto", "gridworld", "lavaworld", "minigrid-lava"}},
      {"colors", std::int64_t{defaults.colors}, "layout texts under gridworld rules: the number of colours d", 1, 64, {}},
      {"gamma", defaults.gamma, "layout texts: discount γ (MDP JSON files carry their own)", 0, 1, {}, true},
      {"slip", defaults.slip, "layout texts under gridworld and lavaworld rules: perpendicular-move probability", 0,
       0.5, {}, true},
      {"feature_names", std::vector<std::string>{},
       "layout texts: a name per feature (d names, e.g. what each colour means; empty: the rules' names)", 0, 0, {}},
  };
  kind.resolve = [](FamilySpec& spec, const fs::path& folder) {
    spec.files = resolveFamilyPaths(spec.parameters.texts("paths"), folder);
    // Every file is checked now, not mid-sweep; an override's length is checked by resolveFamilySpec.
    FamilySpec members = spec;
    members.trueReward.reset();
    try {
      const EnvironmentFamily family = assembleFamily(members, false, !spec.trueReward.has_value());
      spec.dimension = family.mdps.front().featureDim();
      spec.shape = familyShapeOf(family);
    } catch (const std::invalid_argument& error) {
      throwInvalid("paths: {}", error.what());
    }
  };
  // Every member, whatever `members` asks: they are all read and checked against each other at resolve already.
  kind.make = [](const FamilySpec& spec, std::uint64_t seed, int) { return readFamilyFiles(spec, seed); };
  return kind;
}

}  // namespace hscot
