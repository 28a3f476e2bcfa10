// The firmware localizer's operations as it runs (localizer_op_counter.cpp counts them): plain
// types only, so the test that compares them with the budget's charge needs none of the counted ones.
#pragma once

#include <cstdint>

namespace omninav::test {

struct CountedCamera {
  int width, height;
  double cx, cy, k_px_per_deg, aspect;
  int mirror;
  double lens_height_m, max_off_axis_deg, fov_deg;
};
struct CountedLandmark {
  double x, y, z;
};
struct CountedObservation {
  int landmark;
  double u, v;
};

// RTS operations counted in fw_ml.c / fw_mathf.c, and the work fw_ml_take_work reported.
struct OpCounts {
  long float_ops = 0, float_divisions = 0, double_ops = 0, double_divisions = 0, sqrtf_calls = 0;
  uint32_t landmarks = 0, evaluations = 0, fixes = 0, pairs = 0, predicted = 0;
};

// One fw_ml_localize (after fw_ml_project_all from predict_from = {x, y, theta} when not null);
// *status: 0 for a fix, else its POSE_STATUS_*.
OpCounts counted_localize(const CountedCamera& camera, const CountedLandmark* landmarks, int landmark_count,
                          const CountedObservation* observations, int n, const double* predict_from, int* status);
OpCounts counted_atan2f(float y, float x);
OpCounts counted_sincosf(float a);

}  // namespace omninav::test
