// Landmark names as files write them (the map's and the scenario's `id`, the CSVs' `id` column;
// docs/file_formats.md): a name such as A (the paper's) or "left door", or a number. Inside, the
// trackers, the localizer and the firmware use integers: a number keeps its value, any other name
// takes the next free number in file order. One rule for every reader, here.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace omninav {

struct LandmarkName {
  std::string text;           // as written, shown in every file and message
  std::optional<int> number;  // the value when the file wrote a number
};

// Throws UserError(where + ...) for an empty name or one holding , ; a quote, a backslash or a
// control character (names go into CSV fields unquoted).
void check_landmark_name(const std::string& text, const std::string& where);

// The integer id of each name, in order (rule above). Throws UserError(where(i) + ": duplicate id
// NAME") for a repeated name or number.
std::vector<int> assign_landmark_ids(const std::vector<LandmarkName>& names,
                                     const std::function<std::string(std::size_t)>& where);

}  // namespace omninav
