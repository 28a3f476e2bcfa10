// The Cramer-Rao lower bound of the pose from pixel measurements: with independent Gaussian noise
// of standard deviation sigma on u and on v of every landmark, the Fisher information of
// (x, y, theta) is I = sum_i J_i^T J_i / sigma^2 (J_i = d(u_i, v_i) / d(x, y, theta)), and any
// unbiased estimator has covariance >= I^-1. The same matrix at the ML estimate is the ML
// estimator's (Gauss-Newton) covariance sigma^2 (J^T J)^-1.
#pragma once

#include "algo/camera/camera_model.hpp"
#include "algo/localization/pose.hpp"
#include "algo/map/landmark_map.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace omninav {

// nullopt when a landmark is outside the field of view at `pose` or sigma is not > 0.
std::optional<Eigen::Matrix3d> pose_fisher_information(const CameraModel& camera,
                                                       const std::vector<Landmark>& landmarks,
                                                       const Pose2& pose, double pixel_sigma);

// I^-1; nullopt when the information is singular (the pose is not observable from these landmarks).
std::optional<Eigen::Matrix3d> pose_crlb(const CameraModel& camera, const std::vector<Landmark>& landmarks,
                                         const Pose2& pose, double pixel_sigma);

// I^-1 of a given information matrix; nullopt when it is singular or not finite.
std::optional<Eigen::Matrix3d> crlb_from_information(const Eigen::Matrix3d& information);

// The bound from the stacked Jacobian J (2 rows per landmark, 3 columns): (J^T J / sigma^2)^-1.
std::optional<Eigen::Matrix3d> crlb_from_jacobian(const Eigen::MatrixXd& jacobian, double pixel_sigma);

// sqrt(var x + var y): the bound on the RMS position error.
double position_rms(const Eigen::Matrix3d& covariance);

}  // namespace omninav
