#include "algo/localization/crlb.hpp"

#include "algo/localization/pose_projection.hpp"

#include <Eigen/LU>

#include <cmath>

namespace omninav {

std::optional<Eigen::Matrix3d> pose_fisher_information(const CameraModel& camera,
                                                       const std::vector<Landmark>& landmarks,
                                                       const Pose2& pose, double pixel_sigma) {
  if (!(pixel_sigma > 0.0) || !std::isfinite(pixel_sigma)) return std::nullopt;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  for (const auto& landmark : landmarks) {
    const auto jacobian = projection_jacobian(camera, pose, landmark);
    if (!jacobian) return std::nullopt;
    information += jacobian->transpose() * *jacobian;
  }
  return information / (pixel_sigma * pixel_sigma);
}

std::optional<Eigen::Matrix3d> crlb_from_information(const Eigen::Matrix3d& information) {
  // Rank test relative to the largest pivot: metres and radians are of one scale here.
  if (!information.allFinite()) return std::nullopt;
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(information);
  if (lu.rank() < 3) return std::nullopt;
  Eigen::Matrix3d bound = lu.inverse();
  bound = 0.5 * (bound + bound.transpose());
  if (!bound.allFinite()) return std::nullopt;
  return bound;
}

std::optional<Eigen::Matrix3d> crlb_from_jacobian(const Eigen::MatrixXd& jacobian, double pixel_sigma) {
  if (!(pixel_sigma > 0.0) || !std::isfinite(pixel_sigma) || jacobian.cols() != 3) return std::nullopt;
  return crlb_from_information(jacobian.transpose() * jacobian / (pixel_sigma * pixel_sigma));
}

std::optional<Eigen::Matrix3d> pose_crlb(const CameraModel& camera, const std::vector<Landmark>& landmarks,
                                         const Pose2& pose, double pixel_sigma) {
  const auto information = pose_fisher_information(camera, landmarks, pose, pixel_sigma);
  if (!information) return std::nullopt;
  return crlb_from_information(*information);
}

double position_rms(const Eigen::Matrix3d& covariance) {
  return std::sqrt(std::max(0.0, covariance(0, 0) + covariance(1, 1)));
}

}  // namespace omninav
