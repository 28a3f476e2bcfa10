#include "host_ref/io/landmark_names.hpp"

#include "host_ref/common/user_error.hpp"

#include <set>

namespace omninav {

void check_landmark_name(const std::string& text, const std::string& where) {
  if (text.empty()) throw UserError(where + ": field 'id' must be a name or a number (e.g. A or 1)");
  bool printable = true;
  for (unsigned char c : text) printable = printable && c >= 0x20 && c != 0x7f;
  if (!printable || text.find_first_of(",;\"\\") != std::string::npos)
    throw UserError(where + ": id '" + text + "' holds , ; a quote, a backslash or a control character (ids go into CSV fields)");
}

std::vector<int> assign_landmark_ids(const std::vector<LandmarkName>& names,
                                     const std::function<std::string(std::size_t)>& where) {
  std::set<int> ids;
  std::set<std::string> texts;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!texts.insert(names[i].text).second || (names[i].number && !ids.insert(*names[i].number).second))
      throw UserError(where(i) + ": duplicate id " + names[i].text);
  std::vector<int> out(names.size());
  int next = 1;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].number) {
      out[i] = *names[i].number;
      continue;
    }
    while (ids.count(next)) ++next;
    out[i] = next;
    ids.insert(next);
  }
  return out;
}

}  // namespace omninav
