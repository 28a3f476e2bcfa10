// Field-based processing of interlaced video (`omninav run --fields`). A PAL CCD exposes the even
// rows, then the odd rows 20 ms later (625/50: 50 fields/s, ITU-R BT.470), and the DM6437's VPFE
// stores the two fields woven into one frame buffer (SPRU977, CCDC SDOFST). Anything that moves
// between the two exposures is combed in the woven frame: every other row shows it where it was
// 20 ms earlier. The renderer's interlaced scenarios put the frame's truth at the midpoint of the two
// field times (render/scenario.hpp).
//   frame   the woven frame as it is (the default).
//   single  the first (even) field alone, its missing rows interpolated from the rows above and
//           below (line averaging): no combing, half the vertical detail; the pose is the first
//           field's, 10 ms before the frame's midpoint.
//   both    each field in turn (the tracker sees 50 images/s, half the motion between images); the
//           frame's pose is the mean of the two field poses, whose times straddle the midpoint.
#pragma once

#include "algo/common/frame.hpp"
#include "host_ref/navigator/navigator.hpp"

#include <string>

namespace omninav {

enum class FieldMode { frame, single, both };

// "frame" | "single" | "both"; nullopt for anything else.
std::optional<FieldMode> parse_field_mode(const std::string& text);

inline constexpr double kPalFieldIntervalS = 0.020;  // 50 fields/s

// The field of `woven` with row parity `parity` (0: even rows, exposed first) as a full frame, each
// row of the other field the byte-wise mean of its neighbours in this field (edge rows copied).
// index and t are the caller's (the field's own image index and time).
Frame field_frame(const Frame& woven, int parity, int index, double t);

// One frame's step from its two field steps: tracks and pose the mean of both where both have them
// (else the one that does), the pair and hand-over of the second field; frame and t the frame's.
NavigatorStep merge_field_steps(const NavigatorStep& first, const NavigatorStep& second, int frame, double t);

}  // namespace omninav
