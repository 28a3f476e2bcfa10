// The built-in scenarios (`omninav render --list`):
//   paper_table2       the 8 static poses of the paper's Table 2 (sec. 6.4), 5 frames each
//   paper_path         a smooth ~20 s drive through those 8 points (Fig. 14)
//   fast_motion        spins and whips: landmark image speed >= 20 px/frame, with motion blur
//   occlusion_chaff    black blocks pass between the lens and each landmark and leave again (Fig. 13)
//   illumination       drifting and flickering light, vignetting, noise, textured ceiling
//   distractors        ceiling lights and similar-coloured patches beside the landmarks
//   landmark_sequence  5 beacon pairs along an 18 m corridor, colours reused (Fig. 16)
//   calibration_drive  a drive with a wrong nominal camera (calibration_scenarios.hpp)
//   track_ring_32      32 landmarks in view, turning in place (the budget sweep's scene, track_ring_scenario.hpp)
#pragma once

#include "host_ref/render/scenario.hpp"

#include <optional>
#include <string>
#include <vector>

namespace omninav::render {

std::vector<std::string> builtin_scenario_names();
std::optional<Scenario> builtin_scenario(const std::string& name);

}  // namespace omninav::render
