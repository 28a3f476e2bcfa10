/* The firmware's localization: maximum likelihood over every usable tracked landmark, started from
 * the corrected closed form, with the reference's degenerate-case statuses
 * (algo/localization/localizer.cpp with method ml: measured_landmarks.cpp, corrected_closed_form.cpp,
 * ml_estimator.cpp, crlb.cpp, pose_projection.cpp), and the navigator's consistency guard
 * (host_ref/navigator/navigator.cpp, localize_consistent): a fix whose reprojection residual RMS
 * exceeds TUNING_MAX_RESIDUAL_PX drops the landmark whose removal lowers it most, down to two.
 *
 * Arithmetic: double precision as the reference, so both builds give the same pose to rounding.
 * The C64x+ has no FPU: on the chip every double operation is a run-time-support call (~30-100
 * cycles; atan2/sin/cos/sqrt hundreds to thousands). So the trig is done once where it can be: the
 * heading's cosine and sine once per pose tried (not per landmark), the pose Jacobian analytically
 * (the reference's central differences would be 6 more projections per landmark), one sqrt and one
 * atan2 per landmark projection, angle wrapping by whole turns, the off-axis angle of a pixel from
 * its radius (Eq. 8 inverted) rather than from its unprojected ray. The budget model charges every
 * libm call, and HAL_WORK_LOCALIZE per landmark used and per projection with Jacobian.
 * No allocation: at most FW_MAX_LANDMARKS observations. */
#ifndef OMNINAV_FIRMWARE_FW_ML_H
#define OMNINAV_FIRMWARE_FW_ML_H

#include "firmware/app/fw_site.h"
#include "firmware/app/pose_frame.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fw_observation {
  uint8_t landmark; /* index into the site's landmarks */
  double u, v;      /* pixels */
} fw_observation;

typedef struct fw_ml_pose {
  double x, y, theta; /* metres, radians */
} fw_ml_pose;

/* The pixels (u[l], v[l]) where each of the `count` landmarks appears from `pose` (algo's
 * project_landmark), with the heading's cosine and sine computed once for all: listed[l] = 1, or 0
 * beyond the lens's field of view or off the sensor. */
void fw_ml_project_all(const fw_camera *camera, const fw_ml_pose *pose, const fw_landmark *landmarks, unsigned count,
                       double *u, double *v, int *listed);

/* The landmark's pixel is inside the usable area (multi_landmark_tracker.cpp, inside_usable_area):
 * on the sensor and at most camera->max_off_axis_deg off axis. */
int fw_ml_usable_pixel(const fw_camera *camera, double u, double v);

/* An angle wrapped into (-pi, pi] by whole turns (atan2(sin a, cos a) to rounding, without trig). */
double fw_ml_wrap(double angle);

/* Landmark projections with their pose Jacobian evaluated since the last call (each one is double
 * arithmetic in the RTS besides its sqrt and atan2: systemc_model charges it per evaluation,
 * localize_double_ops_per_evaluation). */
uint32_t fw_ml_take_evaluations(void);

/* The pose from n observations (n <= FW_MAX_LANDMARKS), ml with the consistency guard; fills
 * *report (status POSE_STATUS_*, sigmas from the Cramer-Rao bound at the fix, landmarks used).
 * `used` (may be null) receives 1 for each observation the fix kept. Returns 1 for a fix. */
int fw_ml_localize(const fw_site *site, const fw_observation *obs, int n, double pixel_sigma, pose_report *report,
                   int *used);

#ifdef __cplusplus
}
#endif

#endif
