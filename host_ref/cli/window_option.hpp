// --window auto | N, as `omninav run` and `omninav budget --input` take it: auto (the default) fits
// each track's window to its landmark's blob; N is a fixed side in pixels.
#pragma once

#include "host_ref/common/user_error.hpp"

#include <cstdlib>
#include <optional>
#include <string>

namespace omninav::cli {

// The side N, or nothing for auto; a user error for anything else.
inline std::optional<int> parse_window(const std::string& text) {
  if (text == "auto") return std::nullopt;
  char* end = nullptr;
  const long side = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || side < 6 || side > 128)
    throw UserError("--window '" + text + "': expected auto or a side in [6, 128] pixels");
  return static_cast<int>(side);
}

}  // namespace omninav::cli
