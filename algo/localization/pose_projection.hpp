// The measurement model shared by the estimators and the Cramer-Rao bound: a map landmark seen from
// a vehicle pose, through the camera model.
#pragma once

#include "algo/camera/camera_model.hpp"
#include "algo/localization/pose.hpp"
#include "algo/map/landmark_map.hpp"

#include <Eigen/Core>

#include <optional>

namespace omninav {

// Camera-frame ray from the lens (lens_height_m above the floor at the vehicle origin) to the landmark.
Eigen::Vector3d landmark_ray(const Pose2& pose, const Landmark& landmark, double lens_height_m);

// d(u, v) / d(x, y, theta): the ray's motion with the pose analytically, the camera's response to the
// ray by central differences through CameraModel::project, so it holds for every camera model;
// nullopt when the landmark leaves the field of view within the step.
std::optional<Eigen::Matrix<double, 2, 3>> projection_jacobian(const CameraModel& camera, const Pose2& pose,
                                                               const Landmark& landmark);

}  // namespace omninav
