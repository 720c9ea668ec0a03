#pragma once
// Private helpers of src/analysis: JSON and CSV pieces shared by the analyses' writers.
#include "hscot/analysis/ConeVolume.hpp"
#include "hscot/core/CsvNumber.hpp"
#include "hscot/core/Types.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace hscot::analysis_detail {

using Json = nlohmann::ordered_json;

inline Json toJsonVector(const Vector& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

inline Json toJsonRows(const Matrix& m) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) out.push_back(toJsonVector(m.row(i).transpose()));
  return out;
}

/// NaN and infinities are not JSON numbers: they become null.
inline Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

inline Json toJson(const VolumeEstimate& e) {
  Json j;
  j["value"] = number(e.value);
  j["lower"] = number(e.lower);
  j["upper"] = number(e.upper);
  j["status"] = std::string(toString(e.status));
  j["method"] = std::string(toString(e.method));
  j["samples"] = e.samples;
  if (e.phases > 0) j["phases"] = e.phases;
  if (!e.note.empty()) j["note"] = e.note;
  return j;
}

using hscot::csvNumber;  // core/CsvNumber.hpp

}  // namespace hscot::analysis_detail

#include "hscot/env/GridLayout.hpp"
#include "hscot/mdp/Mdp.hpp"

namespace hscot::analysis_detail {

/// A grid MDP for the figures: the cells (colour, goal) row-major and each state's position and optimal actions
/// (action order UP, DOWN, LEFT, RIGHT).
inline Json gridJson(const GridLayout& layout, const Mdp& mdp, const std::vector<std::vector<ActionId>>& optimal) {
  Json j;
  j["width"] = layout.width;
  j["height"] = layout.height;
  Json colours = Json::array();
  Json goals = Json::array();
  for (std::size_t c = 0; c < layout.cells.size(); ++c) {
    colours.push_back(layout.colors.empty() ? -1 : layout.colors[c]);
    goals.push_back(layout.cells[c] == Cell::Goal);
  }
  j["colors"] = colours;
  j["goal"] = goals;
  Json states = Json::array();
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    Json state;
    state["x"] = mdp.hasLabels() ? mdp.label(s).x : 0;
    state["y"] = mdp.hasLabels() ? mdp.label(s).y : 0;
    state["terminal"] = mdp.isTerminal(s);
    state["optimal_actions"] = optimal[static_cast<std::size_t>(s)];
    states.push_back(state);
  }
  j["states"] = states;
  return j;
}

}  // namespace hscot::analysis_detail
