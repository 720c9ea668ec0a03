// Exporting a teaching set as questions (include/hscot/queries/QueryExport.hpp).

#include "hscot/queries/QueryExport.hpp"

#include "hscot/queries/AttentionChecks.hpp"

#include "hscot/config/CostEstimate.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/JsonInput.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/queries/QueryJson.hpp"
#include "hscot/queries/QueryPage.hpp"
#include "hscot/queries/QuestionDescriptor.hpp"
#include "hscot/report/PlotScript.hpp"
#include "hscot/results/CellInputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

namespace hscot {
namespace {

/// Numbered ids of equal width: q1..q9, or q01..q42, ...
std::string queryId(std::size_t i, std::size_t count) {
  const int width = static_cast<int>(std::to_string(std::max<std::size_t>(count, 9)).size());
  return fmt::format("q{:0{}}", i + 1, width);
}

/// The queries of one atom with their designed answers, by its question.
std::vector<QuestionDraft> atomQueries(const Atom& atom, const EnvironmentCandidates& env, int maxLength, Rng order) {
  return questionDescriptor(atom.modality()).drafts({atom, env.pool, env.environment, maxLength, order});
}

QueryEnvironment queryEnvironment(const CellResult& cell, int trainingIndex) {
  const EnvironmentCandidates& env = cell.candidates.environments[static_cast<std::size_t>(trainingIndex)];
  return {env.environment, env.familyIndex, cell.family.mdps[static_cast<std::size_t>(env.familyIndex)]};
}

/// The method must be one the cell runs (or "candidates"): checked before the cell is run.
void checkQueryMethod(const CellConfig& config, const std::string& method) {
  if (method == "candidates") return;
  if (std::find(config.methods.begin(), config.methods.end(), method) != config.methods.end()) return;
  std::string names = "candidates";
  for (const std::string& m : config.methods) names += ", " + m;
  throwInvalid("queries export: the cell has no method \"{}\" (its methods: {})", method, names);
}
}  // namespace

QueryExport exportQueries(const CellResult& cell, const std::string& method, std::size_t run,
                          const nlohmann::ordered_json& source) {
  QueryExport out;
  out.candidatePool = method == "candidates";
  std::vector<ChosenAtom> chosen;
  if (out.candidatePool) {
    for (const EnvironmentCandidates& env : cell.candidates.environments)
      for (std::size_t a = 0; a < env.atoms.size(); ++a) chosen.push_back({env.environment, static_cast<int>(a)});
  } else {
    checkQueryMethod(cell.config, method);
    const auto it = std::find_if(cell.methods.begin(), cell.methods.end(),
                                 [&](const MethodResult& m) { return m.method == method; });
    if (run >= it->runs.size())
      throwInvalid("queries export: method {} has {} run(s); --run {} is out of range", method, it->runs.size(), run);
    chosen = it->runs[run].teaching.atoms;
    out.design.teachingSetAtoms = chosen.size();
  }
  const Rng root(cell.config.base.seed);
  std::vector<QuestionDraft> drafts;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const EnvironmentCandidates& env = cell.candidates.environments[static_cast<std::size_t>(chosen[i].environment)];
    for (QuestionDraft& d : atomQueries(atomOf(cell.candidates, chosen[i]), env, cell.config.base.feedback.rolloutHorizon(),
                                     root.child("query-order", {i})))
      drafts.push_back(std::move(d));
  }
  // Attention checks (queries/AttentionChecks.hpp), each put at a place drawn from the cell's seed.
  std::vector<bool> isCheck(drafts.size(), false);
  const std::optional<StudySettings>& study = cell.config.study;
  if (study && study->attentionChecks > 0 && !out.candidatePool) {
    const std::vector<ChosenAtom> checks = attentionCheckAtoms(cell, chosen, study->attentionChecks);
    Rng places = root.child("attention-checks");
    for (std::size_t j = 0; j < checks.size(); ++j) {
      const EnvironmentCandidates& env = cell.candidates.environments[static_cast<std::size_t>(checks[j].environment)];
      std::vector<QuestionDraft> check = atomQueries(atomOf(cell.candidates, checks[j]), env,
                                                     cell.config.base.feedback.rolloutHorizon(),
                                                     root.child("attention-check-order", {j}));
      const auto at = static_cast<std::ptrdiff_t>(places.below(drafts.size() + 1));
      isCheck.insert(isCheck.begin() + at, check.size(), true);
      drafts.insert(drafts.begin() + at, std::make_move_iterator(check.begin()), std::make_move_iterator(check.end()));
    }
  }

  QuerySet& set = out.queries;
  set.title = study && !study->title.empty()
                  ? study->title
                  : fmt::format("{} seed {}: {}", cellName(cell.config), cell.config.base.seed, method);
  if (study) set.study = QueryStudy{study->instructions, study->consent, study->shuffle};
  set.source = source;
  set.source["cell"] = cellName(cell.config);
  set.source["seed"] = cell.config.base.seed;
  set.source["method"] = method;
  if (!out.candidatePool) set.source["run"] = run;
  set.family = familyRecordJson(cell.family.spec, cell.family.seed, cell.config.base.given.get());
  set.settings = {cell.config.base.feedback.estopHalt, cell.config.base.feedback.equalAnswers,
                  cell.config.base.feedback.demoTieRows};
  set.featureNames = cell.family.mdps.front().featureNames();
  if (set.featureNames.empty())
    for (int k = 0; k < cell.family.mdps.front().featureDim(); ++k) set.featureNames.push_back(fmt::format("f{}", k));
  std::map<int, bool> used;
  for (const QuestionDraft& d : drafts) used[d.query.environment] = true;
  for (const auto& [environment, unused] : used) {
    (void)unused;
    set.environments.push_back(queryEnvironment(cell, environment));
    if (!set.environments.back().mdp.hasLabels())
      throwInvalid("queries export: environment {} ({}) has no state labels (x, y), so it cannot be drawn",
                   environment, set.environments.back().mdp.name());
  }
  for (std::size_t i = 0; i < drafts.size(); ++i) {
    drafts[i].query.id = queryId(i, drafts.size());
    drafts[i].designed.id = drafts[i].query.id;
    set.queries.push_back(drafts[i].query);
    out.design.answers.push_back(drafts[i].designed);
    if (isCheck[i]) out.design.attentionChecks.push_back(drafts[i].query.id);
  }
  set.exportId = queriesExportId(set);

  out.design.exportId = set.exportId;
  out.design.method = method;
  out.design.trueReward = cell.family.trueReward;
  for (const int k : cell.split.heldOut)
    out.design.heldOut.push_back({-1, k, cell.family.mdps[static_cast<std::size_t>(k)]});
  for (std::size_t i = 0; i < set.queries.size(); ++i)
    validateAnswer(out.design.answers[i], set.queries[i], set, "design");
  return out;
}

QuerySet readQuerySet(const std::filesystem::path& file) {
  return querySetFromJson(parseJsonDocument(readTextFile(file), file.string()), file.string());
}

namespace {
std::string picturesLine(const std::filesystem::path& folder, const QueryFolderOptions& options, std::size_t count) {
  if (!options.pictures || count == 0) return "pictures: not drawn";
  std::error_code ignored;
  std::filesystem::remove_all(folder / "pictures", ignored);
  const PlotScriptResult drawn = runPlotScript("queries", {folder.string()});
  return drawn.message;
}

nlohmann::ordered_json emptyBatch(const QuerySet& pool) {
  QuerySet batch = pool;
  batch.queries.clear();
  batch.environments.clear();
  batch.exportId = queriesExportId(batch);
  return queriesJson(batch);
}
}  // namespace

namespace {
/// An output folder must be new, empty or an earlier export (not a question pool with answers, for a teaching set).
void checkQueryFolder(const std::filesystem::path& folder, bool candidatePool) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(folder, error)) return;
  if (!fs::is_directory(folder, error))
    throwInvalid("queries export: {} exists and is not a folder", folder.string());
  if (!fs::exists(folder / "queries.json", error) && !fs::is_empty(folder, error))
    throwInvalid("queries export: {} is not empty and holds no earlier export (no queries.json); choose another "
                 "output folder", folder.string());
  if (!candidatePool && fs::exists(folder / "answered.json", error))
    throwInvalid("queries export: {} holds answers collected by `hscot queries next` (answered.json); choose "
                 "another output folder", folder.string());
}

}  // namespace

std::vector<std::string> writeQueryFolder(const QueryExport& exported, const std::filesystem::path& folder,
                                          const QueryFolderOptions& options) {
  namespace fs = std::filesystem;
  checkQueryFolder(folder, exported.candidatePool);
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) throwInvalid("queries export: cannot create {}: {}", folder.string(), error.message());
  const nlohmann::ordered_json queries = exported.candidatePool ? emptyBatch(exported.queries)
                                                                : queriesJson(exported.queries);
  std::vector<std::pair<fs::path, std::string>> files;
  files.emplace_back(folder / "queries.json", queries.dump(1) + "\n");
  if (exported.candidatePool)
    files.emplace_back(folder / "candidates.json", queriesJson(exported.queries).dump(1) + "\n");
  files.emplace_back(folder / "design.json", designJson(exported.design).dump(1) + "\n");
  files.emplace_back(folder / "index.html", queryPageHtml(queries));
  if (exported.candidatePool) fs::remove(folder / "answered.json", error);
  writeFilesAtomically(files);
  std::vector<std::string> lines;
  lines.push_back(fmt::format("wrote {} queries ({}) to {}", exported.queries.queries.size(),
                              exported.candidatePool ? "candidates.json: the question pool" : "queries.json",
                              folder.string()));
  lines.push_back(picturesLine(folder, options, exported.candidatePool ? 0 : exported.queries.queries.size()));
  return lines;
}

std::vector<std::string> writeQueryPage(const QuerySet& set, const std::filesystem::path& folder,
                                        const QueryFolderOptions& options) {
  const nlohmann::ordered_json queries = queriesJson(set);
  writeFilesAtomically({{folder / "queries.json", queries.dump(1) + "\n"},
                        {folder / "index.html", queryPageHtml(queries)}});
  return {fmt::format("wrote {} queries to {}", set.queries.size(), (folder / "queries.json").string()),
          picturesLine(folder, options, set.queries.size())};
}

std::vector<std::string> exportQueryFolder(const QueryExportRequest& o) {
  const std::filesystem::path input(o.input);
  const bool result = input.extension() == ".json";
  CellResult cell = [&] {
    if (result) {
      if (!o.cell.empty() || o.seed)
        throwInvalid("queries export: a cell name and seed select a cell of a config, not of a result file");
      const nlohmann::json file = parseJsonDocument(readTextFile(input), input.string());
      checkQueryFolder(o.out, o.method == "candidates");
      return rerunResultCell(file, input.string(), o.threads, o.limits);
    }
    std::vector<CellConfig> cells = selectConfigCells(input, o.cell, o.seed ? std::vector{*o.seed}
                                                                              : std::vector<std::uint64_t>{},
                                                      "queries export");
    if (cells.size() > 1)
      throwInvalid("queries export: {} has {} cells; choose one by its name and seed", input.string(),
                   cells.size());
    checkQueryMethod(cells.front(), o.method);
    cells.front().base.threads = o.threads;
    cells.front().base.limits = o.limits;
    requireAffordable(cells.front());
    checkQueryFolder(o.out, o.method == "candidates");
    return runCell(cells.front());
  }();
  const nlohmann::ordered_json source = {{"kind", result ? "result" : "config"},
                                         {"file", input.filename().string()}};
  return writeQueryFolder(exportQueries(cell, o.method, o.run, source), o.out, {o.pictures});
}

std::vector<std::string> exportQueryFolder(const CellConfig& config, const std::string& method, std::size_t run,
                                           const std::filesystem::path& out, bool pictures) {
  checkQueryMethod(config, method);
  requireAffordable(config);
  checkQueryFolder(out, method == "candidates");
  const CellResult cell = runCell(config);
  return writeQueryFolder(exportQueries(cell, method, run, {{"kind", "config"}, {"file", nullptr}}), out,
                          {pictures});
}

}  // namespace hscot
