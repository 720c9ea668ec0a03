// The files of a queries folder (include/hscot/queries/QueryJson.hpp, docs/queries.md).

#include "hscot/queries/QueryJson.hpp"

#include "hscot/core/EnumNames.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/JsonInput.hpp"
#include "hscot/env/FamilySpec.hpp"
#include "hscot/env/MdpJson.hpp"
#include "hscot/queries/QuestionDescriptor.hpp"
#include "hscot/results/ResultJson.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace hscot {
namespace {

constexpr std::array kChoiceNames{EnumName<ComparisonChoice>{ComparisonChoice::A, "A"},
                                  EnumName<ComparisonChoice>{ComparisonChoice::B, "B"},
                                  EnumName<ComparisonChoice>{ComparisonChoice::Equal, "equal"}};

nlohmann::ordered_json trajectoryJson(const Trajectory& t) {
  return {{"states", t.states()}, {"actions", t.actions()}};
}

/// A path {"states", "actions"} of `mdp`, checked against its dynamics.
Trajectory trajectoryFromJson(const nlohmann::json& json, const Mdp& mdp, const std::string& where) {
  if (!json.is_object()) throwInvalid("{}: expected an object {{\"states\": [...], \"actions\": [...]}}", where);
  requireKnownKeys(json, {"states", "actions", "label"}, where);
  std::vector<StateId> states;
  std::vector<ActionId> actions;
  for (const char* key : {"states", "actions"}) {
    const auto it = json.find(key);
    if (it == json.end() || !it->is_array()) throwInvalid("{}: \"{}\" must be an array of integers", where, key);
    const std::int64_t limit = std::string_view(key) == "states" ? mdp.numStates() - 1 : mdp.numActions() - 1;
    std::vector<int>& out = std::string_view(key) == "states" ? states : actions;
    if (it->size() > 1'000'000) throwInvalid("{}.{}: more than 1,000,000 entries", where, key);
    for (std::size_t i = 0; i < it->size(); ++i)
      out.push_back(static_cast<int>(jsonInteger((*it)[i], fmt::format("{}.{}[{}]", where, key, i), 0, limit)));
  }
  if (states.empty() || states.size() != actions.size() + 1)
    throwInvalid("{}: a path has one state more than actions (got {} states, {} actions)", where, states.size(),
                 actions.size());
  const bool ended = mdp.isTerminal(states.back());
  Trajectory t(std::move(states), std::move(actions), ended);
  try {
    t.validate(mdp);
  } catch (const std::invalid_argument& error) {
    throwInvalid("{}: the path breaks the dynamics: {}", where, error.what());
  }
  return t;
}

const nlohmann::json& member(const nlohmann::json& json, std::string_view key, std::string_view where) {
  const auto it = json.find(key);
  if (it == json.end()) throwInvalid("{}: missing \"{}\"", where, key);
  return *it;
}

std::string stringMember(const nlohmann::json& json, std::string_view key, std::string_view where) {
  const nlohmann::json& value = member(json, key, where);
  if (!value.is_string()) throwInvalid("{}.{}: expected a string", where, key);
  return value.get<std::string>();
}

void requireFormat(const nlohmann::json& json, std::string_view format, std::string_view source) {
  if (!json.is_object()) throwInvalid("{}: expected a JSON object", source);
  const auto f = json.find("format");
  if (f == json.end() || !f->is_string() || f->get<std::string>() != format)
    throwInvalid("{}: not an {} file (\"format\" must be \"{}\")", source, format, format);
  const auto v = json.find("version");
  if (v == json.end() || !v->is_number_integer() || v->get<std::int64_t>() != kQueriesVersion)
    throwInvalid("{}: unsupported {} version {} (this hscot reads version {})", source, format,
                 v == json.end() ? "(none)" : v->dump(), kQueriesVersion);
}

bool validId(std::string_view id) {
  return !id.empty() && id.size() <= 64 && std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
}

/// The kind a picture draws state s as: the MDP's own kind when it says one, else "terminal" (an end of unknown
/// meaning, never drawn as a goal) or "floor".
std::string_view drawnKind(const Mdp& mdp, StateId s) {
  const StateKind kind = mdp.kind(s);
  if (kind != StateKind::Unspecified) return toString(kind);
  return mdp.isTerminal(s) ? "terminal" : "floor";
}

/// The picture block of an environment: where each state is drawn, the walls, each action's likely successor.
/// The drawn grid is the labels' bounding box with one ring of walls around it, so that every boundary the robot can
/// bump into is drawn: state (x, y) is drawn at (x − min x + 1, y − min y + 1).
nlohmann::ordered_json pictureJson(const QueryEnvironment& env) {
  const Mdp& mdp = env.mdp;
  if (!mdp.hasLabels())
    throwInvalid("queries: environment {} ({}) has no state labels (x, y), so its queries cannot be drawn",
                 env.environment, mdp.name());
  int minX = kMaxLabelCoordinate, minY = kMaxLabelCoordinate, maxX = 0, maxY = 0;
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    minX = std::min(minX, mdp.label(s).x), maxX = std::max(maxX, mdp.label(s).x);
    minY = std::min(minY, mdp.label(s).y), maxY = std::max(maxY, mdp.label(s).y);
  }
  const int width = maxX - minX + 3, height = maxY - minY + 3;
  if (static_cast<std::int64_t>(width) * height > 1'000'000)
    throwInvalid("queries: environment {} is {}×{} cells, too large to draw", env.environment, width, height);
  // The start states are marked only when they are a proper part of the non-terminal states (a fixed start).
  int startStates = 0;
  for (StateId s = 0; s < mdp.numStates(); ++s) startStates += mdp.startDistribution()(s) > 0.0 ? 1 : 0;
  const bool markStart = startStates < mdp.numNonTerminal();
  std::vector<char> occupied(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  nlohmann::ordered_json states = nlohmann::ordered_json::array();
  nlohmann::ordered_json moves = nlohmann::ordered_json::array();
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    const StateLabel& l = mdp.label(s);
    const int x = l.x - minX + 1, y = l.y - minY + 1;
    occupied[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] = 1;
    int color = -1;  // the index of the largest feature, −1 when every feature is 0
    double best = 0.0;
    for (int k = 0; k < mdp.featureDim(); ++k)
      if (std::abs(mdp.features()(s, k)) > best) best = std::abs(mdp.features()(s, k)), color = k;
    const bool start = markStart && mdp.startDistribution()(s) > 0.0;
    states.push_back({x, y, color, mdp.isTerminal(s) ? 1 : 0, l.direction, drawnKind(mdp, s), start ? 1 : 0});
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (ActionId a = 0; a < mdp.numActions(); ++a) {
      int next = -1;
      double p = 0.0;
      if (!mdp.isTerminal(s))
        for (const Transition& t : mdp.transitions(s, a))
          if (t.probability > p) p = t.probability, next = t.next;
      row.push_back(next);
    }
    moves.push_back(std::move(row));
  }
  nlohmann::ordered_json walls = nlohmann::ordered_json::array();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (!occupied[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)])
        walls.push_back({x, y});
  nlohmann::ordered_json out;
  out["width"] = width;
  out["height"] = height;
  out["states"] = std::move(states);
  out["walls"] = std::move(walls);
  out["action_names"] = mdp.actionNames();
  out["moves"] = std::move(moves);
  return out;
}

nlohmann::ordered_json environmentJson(const QueryEnvironment& env) {
  nlohmann::ordered_json out;
  out["environment"] = env.environment;
  out["family_index"] = env.familyIndex;
  out["name"] = env.mdp.name();
  out["gamma"] = env.mdp.gamma();
  const nlohmann::ordered_json picture = pictureJson(env);
  for (const auto& [key, value] : picture.items()) out[key] = value;
  out["mdp"] = toJson(MdpDocument{env.mdp, {}, {}, {}, {}, {}});
  return out;
}

/// An MDP in the hscot-mdp format, errors prefixed with `where`.
Mdp mdpFromJson(const nlohmann::json& json, const std::string& where) {
  try {
    return mdpDocumentFromJson(json).mdp;
  } catch (const std::invalid_argument& error) {
    throwInvalid("{}: {}", where, error.what());
  }
}

QueryEnvironment environmentFromJson(const nlohmann::json& json, const std::string& where) {
  if (!json.is_object()) throwInvalid("{}: expected an object", where);
  const auto environment = static_cast<int>(
      jsonInteger(member(json, "environment", where), where + ".environment", 0, 1'000'000));
  const auto familyIndex = static_cast<int>(
      jsonInteger(member(json, "family_index", where), where + ".family_index", 0, 1'000'000'000));
  return {environment, familyIndex, mdpFromJson(member(json, "mdp", where), where + ".mdp")};
}

nlohmann::ordered_json queryJson(const Query& q) {
  nlohmann::ordered_json out;
  out["id"] = q.id;
  out["modality"] = toString(q.modality);
  out["environment"] = q.environment;
  const QuestionDescriptor& question = questionDescriptor(q.modality);
  out["prompt"] = q.prompt.empty() ? std::string(question.prompt) : q.prompt;
  if (question.askedAtState) out["state"] = q.state;
  nlohmann::ordered_json trajectories = nlohmann::ordered_json::array();
  for (const LabelledTrajectory& t : q.trajectories) {
    nlohmann::ordered_json j;
    j["label"] = t.label;
    j["states"] = t.trajectory.states();
    j["actions"] = t.trajectory.actions();
    trajectories.push_back(std::move(j));
  }
  out["trajectories"] = std::move(trajectories);
  out["answer"] = question.answerShape(q);
  return out;
}

Query queryFromJson(const nlohmann::json& json, const QuerySet& set, const std::string& where) {
  if (!json.is_object()) throwInvalid("{}: expected an object", where);
  requireKnownKeys(json, {"id", "modality", "environment", "prompt", "state", "trajectories", "answer"}, where);
  Query q;
  q.id = stringMember(json, "id", where);
  if (!validId(q.id)) throwInvalid("{}.id: \"{}\" is not an id (1–64 letters, digits, '-' or '_')", where, q.id);
  const std::string modality = stringMember(json, "modality", where);
  const auto m = modalityFromString(modality);
  if (!m) throwInvalid("{}.modality: unknown modality \"{}\"", where, modality);
  q.modality = *m;
  q.environment = static_cast<int>(jsonInteger(member(json, "environment", where), where + ".environment", 0,
                                               1'000'000));
  q.prompt = stringMember(json, "prompt", where);
  if (q.prompt.size() > 1000) throwInvalid("{}.prompt: longer than 1,000 characters", where);
  const Mdp& mdp = set.environmentOf(q).mdp;
  const QuestionDescriptor& question = questionDescriptor(q.modality);
  if (question.askedAtState) {
    q.state = static_cast<int>(jsonInteger(member(json, "state", where), where + ".state", 0, mdp.numStates() - 1));
    if (mdp.isTerminal(q.state)) throwInvalid("{}.state: {} is terminal: nothing to do there", where, q.state);
  }
  const nlohmann::json& trajectories = member(json, "trajectories", where);
  if (!trajectories.is_array()) throwInvalid("{}.trajectories: expected an array", where);
  std::vector<std::string> labels;
  try {
    labels = trajectoryLabels(q.modality, trajectories.size());
  } catch (const std::invalid_argument& error) {
    throwInvalid("{}.trajectories: {}", where, error.what());
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const std::string at = fmt::format("{}.trajectories[{}]", where, i);
    Trajectory t = trajectoryFromJson(trajectories[i], mdp, at);
    if (!question.letteredTrajectories && t.length() < 1) throwInvalid("{}: the rollout has no step", at);
    q.trajectories.push_back({labels[i], std::move(t)});
  }
  const nlohmann::json& answer = member(json, "answer", where);
  if (question.maxLength)
    q.maxLength = static_cast<int>(jsonInteger(member(answer, "max_length", where + ".answer"),
                                               where + ".answer.max_length", 1, 100'000));
  return q;
}

std::string hexOf(const std::string& text) { return contentDigest(text); }

}  // namespace

namespace {
nlohmann::ordered_json queriesBody(const QuerySet& set) {
  nlohmann::ordered_json out;
  out["title"] = set.title;
  out["source"] = set.source;
  out["family"] = set.family;
  out["settings"] = {{"estop_halt", nameOf(kEStopHaltNames, set.settings.estopHalt)},
                     {"equal_answers", nameOf(kEqualAnswersNames, set.settings.equalAnswers)},
                     {"demonstration_tie_rows", set.settings.demoTieRows}};
  out["feature_names"] = set.featureNames;
  nlohmann::ordered_json environments = nlohmann::ordered_json::array();
  for (const QueryEnvironment& env : set.environments) environments.push_back(environmentJson(env));
  out["environments"] = std::move(environments);
  nlohmann::ordered_json queries = nlohmann::ordered_json::array();
  for (const Query& q : set.queries) queries.push_back(queryJson(q));
  out["queries"] = std::move(queries);
  if (set.study)
    out["study"] = {{"instructions", set.study->instructions},
                    {"consent", set.study->consent},
                    {"shuffle", set.study->shuffle}};
  return out;
}
}  // namespace

/// The id hashes the body with its keys sorted, so that it reads back the same from a parsed (unordered) document.
nlohmann::ordered_json queriesFileHeader(std::string_view format, const std::string& exportId) {
  nlohmann::ordered_json out;
  out["format"] = format;
  out["version"] = kQueriesVersion;
  out["export_id"] = exportId;
  return out;
}

std::string queriesExportId(const QuerySet& set) { return hexOf(nlohmann::json(queriesBody(set)).dump()); }

nlohmann::ordered_json queriesJson(const QuerySet& set) {
  nlohmann::ordered_json body = queriesBody(set);
  nlohmann::ordered_json out = queriesFileHeader(kQueriesFormat, hexOf(nlohmann::json(body).dump()));
  for (auto& [key, value] : body.items()) out[key] = std::move(value);
  return out;
}

QuerySet querySetFromJson(const nlohmann::json& json, std::string_view source) {
  requireFormat(json, kQueriesFormat, source);
  const std::string where(source);
  requireKnownKeys(json, {"format", "version", "export_id", "title", "source", "family", "settings", "feature_names",
                          "environments", "queries", "study"}, where);
  QuerySet set;
  set.exportId = stringMember(json, "export_id", where);
  set.title = stringMember(json, "title", where);
  set.source = member(json, "source", where);
  set.family = member(json, "family", where);
  const nlohmann::json& settings = member(json, "settings", where);
  const std::string halt = stringMember(settings, "estop_halt", where + ".settings");
  const std::string equal = stringMember(settings, "equal_answers", where + ".settings");
  const auto h = valueNamed(kEStopHaltNames, halt);
  const auto e = valueNamed(kEqualAnswersNames, equal);
  if (!h || !e) throwInvalid("{}.settings: unknown estop_halt \"{}\" or equal_answers \"{}\"", where, halt, equal);
  set.settings = {*h, *e, member(settings, "demonstration_tie_rows", where).get<bool>()};
  for (const nlohmann::json& name : member(json, "feature_names", where)) set.featureNames.push_back(name);
  const nlohmann::json& environments = member(json, "environments", where);
  if (!environments.is_array()) throwInvalid("{}.environments: expected an array", where);
  std::set<int> seen;
  for (std::size_t i = 0; i < environments.size(); ++i) {
    set.environments.push_back(environmentFromJson(environments[i], fmt::format("{}: environments[{}]", where, i)));
    if (!seen.insert(set.environments.back().environment).second)
      throwInvalid("{}: environments[{}]: environment {} listed twice", where, i, set.environments.back().environment);
    if (set.environments.back().mdp.featureDim() != static_cast<int>(set.featureNames.size()))
      throwInvalid("{}: environments[{}]: {} features, the file names {}", where, i,
                   set.environments.back().mdp.featureDim(), set.featureNames.size());
  }
  const nlohmann::json& queries = member(json, "queries", where);
  if (!queries.is_array()) throwInvalid("{}.queries: expected an array", where);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    set.queries.push_back(queryFromJson(queries[i], set, fmt::format("{}: queries[{}]", where, i)));
    if (!ids.insert(set.queries.back().id).second)
      throwInvalid("{}: queries[{}]: id \"{}\" is used twice", where, i, set.queries.back().id);
  }
  if (json.contains("study")) {
    const nlohmann::json& study = json["study"];
    const std::string at = where + ".study";
    if (!study.is_object()) throwInvalid("{}: expected an object", at);
    requireKnownKeys(study, {"instructions", "consent", "shuffle"}, at);
    QueryStudy text;
    text.instructions = stringMember(study, "instructions", at);
    text.consent = stringMember(study, "consent", at);
    const nlohmann::json& shuffle = member(study, "shuffle", at);
    if (!shuffle.is_boolean()) throwInvalid("{}.shuffle: expected true or false", at);
    text.shuffle = shuffle.get<bool>();
    set.study = std::move(text);
  }
  if (queriesExportId(set) != set.exportId)
    throwInvalid("{}: export_id {} does not match the contents (the file was edited)", where, set.exportId);
  return set;
}

nlohmann::ordered_json answerJson(const QueryAnswer& a) {
  nlohmann::ordered_json out;
  out["id"] = a.id;
  switch (a.kind) {
    case QueryAnswer::Kind::Action: out["action"] = a.action; break;
    case QueryAnswer::Kind::Path: out["path"] = trajectoryJson(*a.path); break;
    case QueryAnswer::Kind::Choice: out["choice"] = nameOf(kChoiceNames, a.choice); break;
    case QueryAnswer::Kind::Stop: out["stop"] = a.stop; break;
    case QueryAnswer::Kind::Never: out["stop"] = "never"; break;
    case QueryAnswer::Kind::Keep: out["keep"] = true; break;
    case QueryAnswer::Kind::Skip: out["skip"] = true; break;
    case QueryAnswer::Kind::Order: {
      nlohmann::ordered_json order = nlohmann::ordered_json::array();
      for (const int i : a.order) order.push_back(std::string(1, static_cast<char>('A' + i)));
      out["order"] = std::move(order);
      break;
    }
  }
  if (a.seconds) out["seconds"] = *a.seconds;
  return out;
}

nlohmann::ordered_json answerSheetJson(const AnswerSheet& sheet) {
  nlohmann::ordered_json out = queriesFileHeader(kAnswersFormat, sheet.exportId);
  if (!sheet.respondent.empty()) out["respondent"] = sheet.respondent;
  if (sheet.orderSeed) out["order_seed"] = *sheet.orderSeed;
  if (!sheet.shownOrder.empty()) out["shown_order"] = sheet.shownOrder;
  nlohmann::ordered_json answers = nlohmann::ordered_json::array();
  for (const QueryAnswer& a : sheet.answers) answers.push_back(answerJson(a));
  out["answers"] = std::move(answers);
  return out;
}

void validateAnswer(const QueryAnswer& a, const Query& q, const QuerySet& set, std::string_view where) {
  if (a.kind == QueryAnswer::Kind::Skip) return;  // any question may be skipped
  questionDescriptor(q.modality).validate(a, q, set.environmentOf(q).mdp, where);
  if (a.kind == QueryAnswer::Kind::Path && (a.path->length() < 1 || a.path->length() > q.maxLength))
    throwInvalid("{} ({}): the path has {} steps (1..{} accepted)", where, q.id, a.path->length(), q.maxLength);
}

namespace {
QueryAnswer answerFromJson(const nlohmann::json& json, const QuerySet& set, const std::string& where) {
  if (!json.is_object()) throwInvalid("{}: expected an object", where);
  requireKnownKeys(json, {"id", "action", "path", "choice", "stop", "keep", "order", "skip", "seconds"}, where);
  QueryAnswer a;
  a.id = stringMember(json, "id", where);
  const Query* q = set.find(a.id);
  if (!q) throwInvalid("{}: unknown query id \"{}\" (not in this export)", where, a.id);
  int keys = 0;
  for (const char* key : {"action", "path", "choice", "stop", "keep", "order", "skip"})
    keys += json.contains(key) ? 1 : 0;
  if (keys != 1)
    throwInvalid("{} ({}): an answer has exactly one of \"action\", \"path\", \"choice\", \"stop\", \"keep\", "
                 "\"order\", \"skip\"", where, a.id);
  const Mdp& mdp = set.environmentOf(*q).mdp;
  if (json.contains("action")) {
    a.kind = QueryAnswer::Kind::Action;
    a.action = static_cast<int>(jsonInteger(json["action"], where + ".action", 0, mdp.numActions() - 1));
  } else if (json.contains("path")) {
    a.kind = QueryAnswer::Kind::Path;
    a.path = trajectoryFromJson(json["path"], mdp, where + " (" + a.id + ").path");
  } else if (json.contains("choice")) {
    a.kind = QueryAnswer::Kind::Choice;
    const auto& c = json["choice"];
    const auto choice = c.is_string() ? valueNamed(kChoiceNames, c.get<std::string>()) : std::nullopt;
    if (!choice) throwInvalid("{} ({}).choice: expected \"A\", \"B\" or \"equal\"", where, a.id);
    a.choice = *choice;
  } else if (json.contains("stop")) {
    const auto& s = json["stop"];
    if (s.is_string() && s.get<std::string>() == "never") {
      a.kind = QueryAnswer::Kind::Never;
    } else {
      a.kind = QueryAnswer::Kind::Stop;
      a.stop = static_cast<int>(jsonInteger(s, where + " (" + a.id + ").stop", 0, 1'000'000));
    }
  } else if (json.contains("order")) {
    const auto& order = json["order"];
    const std::string at = where + " (" + a.id + ").order";
    if (!order.is_array() || order.size() > 26) throwInvalid("{}: expected an array of trajectory labels", at);
    for (std::size_t i = 0; i < order.size(); ++i) {
      const auto& label = order[i];
      if (!label.is_string() || label.get<std::string>().size() != 1 || label.get<std::string>()[0] < 'A' ||
          label.get<std::string>()[0] > 'Z')
        throwInvalid("{}[{}]: expected a trajectory label \"A\", \"B\", …", at, i);
      a.order.push_back(label.get<std::string>()[0] - 'A');
    }
    a.kind = QueryAnswer::Kind::Order;
  } else if (json.contains("skip")) {
    if (!json["skip"].is_boolean() || !json["skip"].get<bool>())
      throwInvalid("{} ({}).skip: expected true", where, a.id);
    a.kind = QueryAnswer::Kind::Skip;
  } else {
    if (!json["keep"].is_boolean() || !json["keep"].get<bool>())
      throwInvalid("{} ({}).keep: expected true", where, a.id);
    a.kind = QueryAnswer::Kind::Keep;
  }
  if (json.contains("seconds")) {
    const auto& s = json["seconds"];
    if (!s.is_number() || !std::isfinite(s.get<double>()) || s.get<double>() < 0.0)
      throwInvalid("{} ({}).seconds: expected a number ≥ 0", where, a.id);
    a.seconds = s.get<double>();
  }
  validateAnswer(a, *q, set, where);
  return a;
}

std::vector<QueryAnswer> answersFromJson(const nlohmann::json& json, const QuerySet& set, const std::string& where) {
  if (!json.is_array()) throwInvalid("{}: expected an array", where);
  std::vector<QueryAnswer> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < json.size(); ++i) {
    out.push_back(answerFromJson(json[i], set, fmt::format("{}[{}]", where, i)));
    if (!seen.insert(out.back().id).second)
      throwInvalid("{}[{}]: query \"{}\" is answered twice", where, i, out.back().id);
  }
  return out;
}
}  // namespace

AnswerSheet answerSheetFromJson(const nlohmann::json& json, std::string_view source, const QuerySet& set) {
  requireFormat(json, kAnswersFormat, source);
  const std::string where(source);
  requireKnownKeys(json, {"format", "version", "export_id", "respondent", "order_seed", "shown_order", "answers"},
                   where);
  AnswerSheet sheet;
  sheet.exportId = stringMember(json, "export_id", where);
  if (sheet.exportId != set.exportId)
    throwInvalid("{}: these answers are for export {}, not for this folder's export {}", where, sheet.exportId,
                 set.exportId);
  if (json.contains("respondent")) sheet.respondent = stringMember(json, "respondent", where);
  if (json.contains("order_seed"))
    sheet.orderSeed = static_cast<std::uint64_t>(
        jsonInteger(json["order_seed"], where + ".order_seed", 0, std::int64_t{1} << 53));
  if (json.contains("shown_order")) {
    const nlohmann::json& order = json["shown_order"];
    if (!order.is_array() || order.size() != set.queries.size())
      throwInvalid("{}.shown_order: expected an array of this export's {} query ids", where, set.queries.size());
    std::set<std::string> seen;
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (!order[i].is_string() || !set.find(order[i].get<std::string>()) ||
          !seen.insert(order[i].get<std::string>()).second)
        throwInvalid("{}.shown_order[{}]: expected each query id of this export once", where, i);
      sheet.shownOrder.push_back(order[i].get<std::string>());
    }
  }
  sheet.answers = answersFromJson(member(json, "answers", where), set, where + ": answers");
  return sheet;
}

nlohmann::ordered_json designJson(const QueryDesign& design) {
  nlohmann::ordered_json out = queriesFileHeader(kDesignFormat, design.exportId);
  out["method"] = design.method;
  out["teaching_set_atoms"] = design.teachingSetAtoms;
  out["true_reward"] = design.trueReward ? vectorJson(*design.trueReward) : nlohmann::ordered_json();
  nlohmann::ordered_json answers = nlohmann::ordered_json::array();
  for (const QueryAnswer& a : design.answers) answers.push_back(answerJson(a));
  out["answers"] = std::move(answers);
  if (!design.attentionChecks.empty()) out["attention_checks"] = design.attentionChecks;
  nlohmann::ordered_json heldOut = nlohmann::ordered_json::array();
  for (const QueryEnvironment& env : design.heldOut)
    heldOut.push_back({{"family_index", env.familyIndex},
                       {"mdp", toJson(MdpDocument{env.mdp, {}, {}, {}, {}, {}})}});
  out["heldout_environments"] = std::move(heldOut);
  return out;
}

QueryDesign designFromJson(const nlohmann::json& json, std::string_view source, const QuerySet& set) {
  requireFormat(json, kDesignFormat, source);
  const std::string where(source);
  requireKnownKeys(json, {"format", "version", "export_id", "method", "teaching_set_atoms", "true_reward", "answers",
                          "attention_checks", "heldout_environments"}, where);
  QueryDesign design;
  design.exportId = stringMember(json, "export_id", where);
  if (design.exportId != set.exportId)
    throwInvalid("{}: the design is for export {}, the queries are export {}", where, design.exportId, set.exportId);
  design.method = stringMember(json, "method", where);
  design.teachingSetAtoms = static_cast<std::size_t>(
      jsonInteger(member(json, "teaching_set_atoms", where), where + ".teaching_set_atoms", 0, 1'000'000'000));
  const nlohmann::json& w = member(json, "true_reward", where);
  if (!w.is_null()) {
    if (!w.is_array() || w.size() != set.featureNames.size())
      throwInvalid("{}.true_reward: expected null or {} numbers", where, set.featureNames.size());
    Vector v(static_cast<Eigen::Index>(w.size()));
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (!w[i].is_number() || !std::isfinite(w[i].get<double>()))
        throwInvalid("{}.true_reward[{}]: expected a finite number", where, i);
      v(static_cast<Eigen::Index>(i)) = w[i].get<double>();
    }
    design.trueReward = v;
  }
  design.answers = answersFromJson(member(json, "answers", where), set, where + ": answers");
  if (json.contains("attention_checks")) {
    const nlohmann::json& checks = json["attention_checks"];
    if (!checks.is_array()) throwInvalid("{}.attention_checks: expected an array of query ids", where);
    for (std::size_t i = 0; i < checks.size(); ++i) {
      const std::string at = fmt::format("{}.attention_checks[{}]", where, i);
      if (!checks[i].is_string() || !set.find(checks[i].get<std::string>()))
        throwInvalid("{}: expected a query id of this export", at);
      const std::string id = checks[i].get<std::string>();
      const auto designed = std::find_if(design.answers.begin(), design.answers.end(),
                                         [&](const QueryAnswer& a) { return a.id == id; });
      if (designed == design.answers.end()) throwInvalid("{}: query {} has no designed answer", at, id);
      if (std::find(design.attentionChecks.begin(), design.attentionChecks.end(), id) != design.attentionChecks.end())
        throwInvalid("{}: query {} is listed twice", at, id);
      design.attentionChecks.push_back(id);
    }
  }
  const nlohmann::json& heldOut = member(json, "heldout_environments", where);
  if (!heldOut.is_array()) throwInvalid("{}.heldout_environments: expected an array", where);
  for (std::size_t i = 0; i < heldOut.size(); ++i) {
    const std::string at = fmt::format("{}.heldout_environments[{}]", where, i);
    QueryEnvironment env{-1,
                         static_cast<int>(jsonInteger(member(heldOut[i], "family_index", at), at + ".family_index", 0,
                                                      1'000'000'000)),
                         mdpFromJson(member(heldOut[i], "mdp", at), at + ".mdp")};
    design.heldOut.push_back(std::move(env));
  }
  return design;
}

}  // namespace hscot
