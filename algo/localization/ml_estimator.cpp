#include "algo/localization/ml_estimator.hpp"

#include "algo/localization/crlb.hpp"
#include "algo/localization/pose_projection.hpp"

#include <Eigen/Cholesky>

#include <cmath>

namespace omninav {
namespace {

constexpr int kMaxIterations = 100;
// A proposed step below this (m and rad) ends the iteration without trying it: 10 nm and 10 nrad are
// ~1e-5 of the position and heading bounds at 0.5 px (Table 2, ~1 mm / ~0.05 deg), so what is left
// changes no figure, while the iterations below it only trade rounding (each Gauss-Newton step here
// shrinks ~50x: the two-landmark fit has one residual degree of freedom).
constexpr double kStepTolerance = 1e-8;

struct Linearization {
  Eigen::VectorXd residual;  // observed - predicted, (u0, v0, u1, v1, ...)
  Eigen::MatrixXd jacobian;  // d predicted / d (x, y, theta); filled by add_jacobian
  double cost = 0.0;         // squared residual norm, px^2
};

// The residuals and cost at `pose` only: a candidate step is judged by its cost, and most of the
// work of a linearization (6 projections per landmark for the Jacobian) is wasted on rejected ones.
std::optional<Linearization> residuals(const CameraModel& camera, const std::vector<MeasuredLandmark>& measured,
                                       const Pose2& pose) {
  const auto n = static_cast<Eigen::Index>(measured.size());
  Linearization lin{Eigen::VectorXd(2 * n), Eigen::MatrixXd(), 0.0};
  for (Eigen::Index i = 0; i < n; ++i) {
    const MeasuredLandmark& m = measured[static_cast<size_t>(i)];
    const auto predicted = camera.project(landmark_ray(pose, m.landmark, camera.lens_height_m()));
    if (!predicted) return std::nullopt;
    lin.residual.segment<2>(2 * i) = m.pixel - *predicted;
  }
  lin.cost = lin.residual.squaredNorm();
  return lin;
}

bool add_jacobian(const CameraModel& camera, const std::vector<MeasuredLandmark>& measured, const Pose2& pose,
                  Linearization* lin) {
  const auto n = static_cast<Eigen::Index>(measured.size());
  lin->jacobian.resize(2 * n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto jacobian = projection_jacobian(camera, pose, measured[static_cast<size_t>(i)].landmark);
    if (!jacobian) return false;
    lin->jacobian.block<2, 3>(2 * i, 0) = *jacobian;
  }
  return true;
}

std::optional<Linearization> linearize(const CameraModel& camera, const std::vector<MeasuredLandmark>& measured,
                                       const Pose2& pose) {
  auto lin = residuals(camera, measured, pose);
  if (!lin || !add_jacobian(camera, measured, pose, &*lin)) return std::nullopt;
  return lin;
}

Pose2 step_pose(const Pose2& pose, const Eigen::Vector3d& delta) {
  return {pose.x + delta.x(), pose.y + delta.y(), wrap_angle_rad(pose.theta_rad + delta.z())};
}

}  // namespace

PoseFix ml_estimate(const CameraModel& camera, const std::vector<MeasuredLandmark>& measured,
                    const Pose2& seed, double pixel_sigma) {
  PoseFix fix;
  auto current = linearize(camera, measured, seed);
  if (!current) {
    fix.status = "did not converge";
    return fix;
  }
  Pose2 pose = seed;
  double lambda = 1e-3;  // Marquardt damping, relative to the diagonal of J^T J
  bool converged = false;
  for (int iteration = 0; iteration < kMaxIterations && !converged; ++iteration) {
    const Eigen::Matrix3d normal = current->jacobian.transpose() * current->jacobian;
    const Eigen::Vector3d gradient = current->jacobian.transpose() * current->residual;
    bool accepted = false;
    while (!accepted && lambda < 1e12) {
      Eigen::Matrix3d damped = normal;
      damped.diagonal() *= 1.0 + lambda;
      const Eigen::Vector3d delta = damped.ldlt().solve(gradient);
      if (!delta.allFinite()) break;
      if (delta.norm() < kStepTolerance) {
        converged = true;
        break;
      }
      const Pose2 candidate = step_pose(pose, delta);
      auto next = residuals(camera, measured, candidate);
      // (a candidate whose Jacobian leaves the field of view is rejected, as one whose cost rises)
      if (next && next->cost <= current->cost && add_jacobian(camera, measured, candidate, &*next)) {
        pose = candidate;
        current = std::move(next);
        lambda = std::max(lambda * 0.1, 1e-9);
        accepted = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!accepted && !converged) break;
  }
  if (!converged) {
    fix.status = "did not converge";
    return fix;
  }
  // The bound from the Jacobian the last accepted step already holds: the same matrix pose_crlb would
  // build again at this pose (crlb.hpp).
  const auto covariance = crlb_from_jacobian(current->jacobian, pixel_sigma);
  if (!covariance) {
    fix.status = "singular geometry";
    return fix;
  }
  fix.ok = true;
  fix.status = "ok";
  fix.pose = pose;
  fix.covariance = *covariance;
  for (const auto& m : measured) fix.landmarks_used.push_back(m.landmark.id);
  fix.residual_rms_px = std::sqrt(current->cost / static_cast<double>(2 * measured.size()));
  return fix;
}

}  // namespace omninav
