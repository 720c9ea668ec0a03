#include "hscot/results/ResultJson.hpp"

#include <cmath>
#include <variant>

namespace hscot {

using Json = nlohmann::ordered_json;

Json vectorJson(const Eigen::Ref<const Vector>& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

Json betaJson(double beta) { return std::isinf(beta) ? Json(nullptr) : Json(beta); }

Json countsJson(const UniverseCounts& c) {
  Json out;
  out["raw_rows"] = c.rawRows;
  out["zero_rows"] = c.zeroRows;
  out["distinct_rows"] = c.distinctRows;
  out["non_redundant_rows"] = c.nonRedundantRows;
  out["universe_elements"] = c.universeElements;
  return out;
}

}  // namespace hscot
