// The scene `omninav budget --sweep` budgets the firmware on: N landmarks in view at once. Its
// 32-landmark form is also the built-in scenario track_ring_32 (40 frames): the one built-in with
// more landmarks in view than the firmware's fix takes (FW_MAX_LANDMARKS, 16), where the engines can
// be compared on how a fix picks among the tracks.
#pragma once

#include "host_ref/render/scenario.hpp"

namespace omninav::render {

// The off-axis angles of its rings and the apparent side every landmark is sized to.
inline constexpr double kSweepRingOmegaDeg[] = {14.0, 24.0, 34.0, 44.0, 54.0, 64.0};
inline constexpr double kSweepLandmarkPx = 14.0;
// Frames in which only the first two landmarks show (the rest under black covers).
inline constexpr int kSweepRevealFrames = 2;

// paper_path's camera, sensor noise and heights (landmarks 2.56 m high, 1.69 m above the lens), the
// vehicle turning in place at 10 deg/s (every track moves, ~0.3-1.5 px a frame, all N stay in view).
// The N landmarks sit on six rings around the zenith, 14 to 64 deg off axis (45 to 205 px from the
// image centre at k = 3.2 px/deg, inside the 70 deg usable area), shared among the rings in
// proportion to their circumference and evenly spaced on each (256: ~18 px apart on every ring,
// rings 32 px apart). Each is a rectangle sized so that it images ~kSweepLandmarkPx a side: across
// the ring from its azimuth span, along the radius from the equidistant projection's radial scale
// (k / cos^2 omega per metre of the landmark at height h: a disc would image ever flatter off axis).
// Colours: 23 classes, one per UV histogram bin away from grey (track_ring_scenario.cpp, palette),
// each landmark taking the one whose nearest landmark of that colour is farthest in the image (greedy
// in map order).
// Identity: without a fix the firmware cannot tell same-coloured landmarks apart, so for the first
// kSweepRevealFrames frames only landmarks 1 and 2 (opposite on the outer ring, two colours, the
// first pair) show; the first fix from them predicts the others, which recognition then starts
// map-aided. Pairs: (1, 2), then neighbours of different colour in map order, up to the firmware's
// FW_MAX_PAIRS.
Scenario track_ring_scenario(unsigned tracks, unsigned frames);

// The smallest image distance between two landmarks of one colour in the scene's first frame, px.
double sweep_scene_min_twin_distance_px(const Scenario& scene);

}  // namespace omninav::render
