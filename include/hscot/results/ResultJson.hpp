#pragma once
// JSON pieces shared by the result files (docs/feedback-json.md, docs/run.md): vectors, β, trajectories, atom
// payloads, universe counts. Numbers are written by nlohmann::json (shortest round-trip form), so the same values
// give the same bytes.

#include "hscot/constraints/Universe.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/feedback/Atom.hpp"
#include "hscot/feedback/ModalityTable.hpp"  // payloadJson, trajectoryJson

#include <nlohmann/json.hpp>

#include <set>
#include <span>

namespace hscot {

[[nodiscard]] nlohmann::ordered_json vectorJson(const Eigen::Ref<const Vector>& v);

/// β as JSON: a number, or null for the rational teacher (JSON has no infinity).
[[nodiscard]] nlohmann::ordered_json betaJson(double beta);

/// raw → zero → distinct → non-redundant → universe element counts.
[[nodiscard]] nlohmann::ordered_json countsJson(const UniverseCounts& counts);

}  // namespace hscot
