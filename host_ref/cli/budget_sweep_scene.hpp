// The scene `omninav budget --sweep` budgets the firmware on: N landmarks in view at once.
#pragma once

#include "host_ref/render/scenario.hpp"

namespace omninav::cli {

// paper_path's room, camera and sensor noise; N discs (the paper's 0.25 m, 2.56 m high, 1.69 m above
// the lens) evenly on a ring of 1 m radius around the vehicle (~31 deg off the axis, ~100 px from
// the image centre, >= 75 px apart at N = 8), the six colours of Table 1 in turn (for N > 6 a colour
// comes back >= 51 deg, ~85 px, from its twin: beyond the 60 px identity gate), pairs between
// neighbours; the vehicle turns in place at 10 deg/s, so every track moves (~0.7 px a frame) and
// all N stay in view.
render::Scenario track_ring_scenario(unsigned tracks, unsigned frames);

}  // namespace omninav::cli
