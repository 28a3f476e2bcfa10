// Equidistance fisheye (paper Eqs. 8-9, sec. 4.1): image radius r = k * omega, omega the angle of the
// ray from the optical axis. k is in pixels per degree along u (paper: 3.2 at 720x576); `aspect` =
// fy/fx scales the v direction for PAL's non-square pixels. Valid up to omega = fov/2 (92.5 deg).
#pragma once

#include "algo/camera/camera_model.hpp"

namespace omninav {

struct EquidistantParams {
  int width = 720;
  int height = 576;
  double cx = 359.5;           // principal point, pixels (image centre for 720x576)
  double cy = 287.5;
  double k_px_per_deg = 3.2;   // paper sec. 6.1
  double aspect = 1.0;         // fy / fx
  double fov_deg = 185.0;      // Fujinon FE185C046HA-1
  bool mirror = false;
  double lens_height_m = 0.87; // paper sec. 6.4
  MountTilt tilt;              // mount tilt, default none
  double chroma_delay_px = 0.0;  // the video chain's colour lag: U, V arrive this many pixels right of
                                 // the luma (composite decoding, pal_video_chain.hpp); the lens
                                 // mapping ignores it, a colour tracker's pixels are corrected by it
};

class EquidistantFisheye final : public CameraModel {
 public:
  explicit EquidistantFisheye(const EquidistantParams& params);

  int width() const override { return p_.width; }
  int height() const override { return p_.height; }
  Eigen::Vector2d principal_point() const override { return {p_.cx, p_.cy}; }
  double fov_deg() const override { return p_.fov_deg; }
  double lens_height_m() const override { return p_.lens_height_m; }
  const EquidistantParams& params() const { return p_; }

  // k in pixels per radian (the focal length of the equivalent OpenCV fisheye with D = 0).
  double k_px_per_rad() const;

 protected:
  std::optional<Eigen::Vector2d> project_untilted(const Eigen::Vector3d& ray) const override;
  std::optional<Eigen::Vector3d> unproject_untilted(const Eigen::Vector2d& pixel) const override;

 private:
  EquidistantParams p_;
};

}  // namespace omninav
