#include "algo/localization/pose_projection.hpp"

#include "algo/localization/localizer.hpp"

#include <cmath>

namespace omninav {

Eigen::Vector3d landmark_ray(const Pose2& pose, const Landmark& landmark, double lens_height_m) {
  const Eigen::Vector2d v = world_to_vehicle(pose, landmark.position.head<2>());
  return {v.x(), v.y(), landmark.position.z() - lens_height_m};
}

std::optional<Eigen::Vector2d> project_landmark(const CameraModel& camera, const Pose2& pose,
                                                const Landmark& landmark) {
  const auto pixel = camera.project(landmark_ray(pose, landmark, camera.lens_height_m()));
  if (!pixel) return std::nullopt;
  // The image circle of a 185 deg lens is wider than a PAL frame: a pixel off the sensor is not seen.
  // Pixel centres run 0..width-1, so the sensor edge is half a pixel beyond.
  if (pixel->x() < -0.5 || pixel->y() < -0.5 || pixel->x() > camera.width() - 0.5 ||
      pixel->y() > camera.height() - 0.5)
    return std::nullopt;
  return pixel;
}

std::optional<Eigen::Matrix<double, 2, 3>> projection_jacobian(const CameraModel& camera, const Pose2& pose,
                                                               const Landmark& landmark) {
  // Chain rule: the ray v = R(theta)^T (L - t) (world_to_vehicle; its height is fixed) moves
  // analytically with the pose, d v / d(x, y, theta) = [-c -s v_y; s -c -v_x] (c, s of theta), and only
  // d pixel / d(v_x, v_y) goes through the camera model, by central differences, so it holds for every
  // lens model. Four projections and one sine/cosine, where differencing the pose took six of each.
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  const double dx = landmark.position.x() - pose.x, dy = landmark.position.y() - pose.y;
  const Eigen::Vector3d ray(c * dx + s * dy, -s * dx + c * dy, landmark.position.z() - camera.lens_height_m());
  // A step small against the metre scale of the ray, large against rounding of pixels (~1e-13 px):
  // the central-difference error is ~1e-10 of the derivative.
  constexpr double kStep = 1e-6;
  Eigen::Matrix2d by_ray;  // d(u, v) / d(v_x, v_y)
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector3d plus = ray, minus = ray;
    plus[k] += kStep;
    minus[k] -= kStep;
    const auto up = camera.project(plus);
    const auto down = camera.project(minus);
    if (!up || !down) return std::nullopt;
    by_ray.col(k) = (*up - *down) / (2.0 * kStep);
  }
  Eigen::Matrix<double, 2, 3> ray_by_pose;
  ray_by_pose << -c, -s, ray.y(),  //
      s, -c, -ray.x();
  return Eigen::Matrix<double, 2, 3>(by_ray * ray_by_pose);
}

}  // namespace omninav
