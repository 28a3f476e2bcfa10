// Kannala-Brandt fisheye in OpenCV's cv::fisheye convention, for calibrated real lenses:
//   theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8),
//   u = cx + fx theta_d x_c / rho,  v = cy + fy theta_d y_c / rho,
// with (x_c, y_c) OpenCV's camera axes (x right, y down in the image). Unlike cv::fisheye, theta is
// atan2(rho, z), so rays at or beyond 90 deg (a 185 deg lens) are representable; the inverse is a
// Newton solve of the odd polynomial, valid while theta_d(theta) is increasing.
#pragma once

#include "algo/camera/camera_model.hpp"

#include <array>

namespace omninav {

struct KannalaBrandtParams {
  int width = 720;
  int height = 576;
  double fx = 183.35;   // 3.2 px/deg expressed per radian
  double fy = 183.35;
  double cx = 359.5;
  double cy = 287.5;
  std::array<double, 4> k{0.0, 0.0, 0.0, 0.0};
  double fov_deg = 185.0;
  double lens_height_m = 0.87;
  double chroma_delay_px = 0.0;  // the video chain's colour lag (equidistant_fisheye.hpp)
  MountTilt tilt;              // mount tilt, default none
};

class KannalaBrandtFisheye final : public CameraModel {
 public:
  explicit KannalaBrandtFisheye(const KannalaBrandtParams& params);

  int width() const override { return p_.width; }
  int height() const override { return p_.height; }
  Eigen::Vector2d principal_point() const override { return {p_.cx, p_.cy}; }
  double fov_deg() const override { return p_.fov_deg; }
  double lens_height_m() const override { return p_.lens_height_m; }
  const KannalaBrandtParams& params() const { return p_; }

  double distorted_angle(double theta) const;  // theta_d(theta)

 protected:
  std::optional<Eigen::Vector2d> project_untilted(const Eigen::Vector3d& ray) const override;
  std::optional<Eigen::Vector3d> unproject_untilted(const Eigen::Vector2d& pixel) const override;

 private:
  KannalaBrandtParams p_;
};

}  // namespace omninav
