// Camera YAML (docs/file_formats.md): `model: equidistant` with width, height, cx, cy, k_px_per_deg, aspect,
// fov_deg, mirror, lens_height_m; or `model: kannala_brandt` with fx, fy, cx, cy, k1..k4, width,
// height, fov_deg, lens_height_m. Every field is required but the mount tilt `tilt_deg: [a, b]`
// (degrees, default [0, 0], written only when non-zero) and the video chain's colour lag
// `chroma_delay_px` (default 0, written only when non-zero); a bad one throws UserError naming it.
#pragma once

#include "algo/camera/camera_model.hpp"
#include "algo/camera/equidistant_fisheye.hpp"
#include "algo/camera/kannala_brandt_fisheye.hpp"

#include <memory>
#include <string>

namespace omninav {

std::unique_ptr<CameraModel> load_camera_file(const std::string& path);
std::unique_ptr<CameraModel> parse_camera_yaml(const std::string& text, const std::string& source_name);
void save_camera_file(const EquidistantParams& params, const std::string& path);
std::string equidistant_camera_yaml(const EquidistantParams& params);
std::string kannala_brandt_camera_yaml(const KannalaBrandtParams& params);
// The YAML of either model (what parse_camera_yaml reads back to the same camera).
std::string camera_yaml(const CameraModel& camera);
// The camera's chroma_delay_px (0 for a model without one).
double chroma_delay_px(const CameraModel& camera);

// The paper's camera: 720x576, k = 3.2 px/deg, centred, square pixels, 185 deg, lens at 0.87 m.
EquidistantParams paper_camera_params();

}  // namespace omninav
