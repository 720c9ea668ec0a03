#pragma once
// `hscot analyze blind-spots RESULT_OR_CONFIG`: the blind spots of the constraint sets of experiment cells
// (include/hscot/results/BlindSpotInputs.hpp), printed as a table and written to OUT/blind-spots.json and .csv.

#include "hscot/results/BlindSpotInputs.hpp"

#include <string>

namespace hscot::cli {

void runBlindSpots(const BlindSpotRequest& request, const std::string& out);

}  // namespace hscot::cli
