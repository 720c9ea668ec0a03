#pragma once
// The files of a queries folder (docs/queries.md): queries.json, answers.json and design.json, written and read
// back. Readers are strict: a wrong format or version, an unknown key, a value out of range, an answer for a query
// that does not exist or a path the MDP's dynamics forbid is std::invalid_argument "<source>: <where>: <problem>".

#include "hscot/queries/Query.hpp"

#include <nlohmann/json.hpp>

#include <string_view>

namespace hscot {

/// The first keys of every file of a queries folder: {"format": format, "version": 1, "export_id": exportId}.
[[nodiscard]] nlohmann::ordered_json queriesFileHeader(std::string_view format, const std::string& exportId);

/// queries.json; computes the export id from the other contents (and stores it in the returned JSON only).
[[nodiscard]] nlohmann::ordered_json queriesJson(const QuerySet& set);
/// The export id queriesJson records for `set` (16 hex digits).
[[nodiscard]] std::string queriesExportId(const QuerySet& set);
[[nodiscard]] QuerySet querySetFromJson(const nlohmann::json& json, std::string_view source);

/// One answer entry ({"id": ..., "action" | "path" | "choice" | "stop" | "keep": ..., "seconds"?}).
[[nodiscard]] nlohmann::ordered_json answerJson(const QueryAnswer& answer);
[[nodiscard]] nlohmann::ordered_json answerSheetJson(const AnswerSheet& sheet);
/// Reads and validates an answers file against the queries it answers (`set`): its export id, every id known and
/// answered once, each answer of its query's kind and legal in its environment.
[[nodiscard]] AnswerSheet answerSheetFromJson(const nlohmann::json& json, std::string_view source,
                                              const QuerySet& set);

[[nodiscard]] nlohmann::ordered_json designJson(const QueryDesign& design);
[[nodiscard]] QueryDesign designFromJson(const nlohmann::json& json, std::string_view source, const QuerySet& set);

/// Checks one answer against its query (kind, range, dynamics); throws "<where>: <problem>".
void validateAnswer(const QueryAnswer& answer, const Query& query, const QuerySet& set, std::string_view where);

}  // namespace hscot
