/* The firmware's localization: maximum likelihood over every usable tracked landmark, started from
 * the corrected closed form, with the reference's degenerate-case statuses
 * (algo/localization/localizer.cpp with method ml: measured_landmarks.cpp, corrected_closed_form.cpp,
 * ml_estimator.cpp, crlb.cpp, pose_projection.cpp), and the navigator's consistency guard
 * (host_ref/navigator/navigator.cpp, localize_consistent): a fix whose reprojection residual RMS
 * exceeds TUNING_MAX_RESIDUAL_PX drops the landmark whose removal lowers it most, down to two.
 *
 * Arithmetic: single precision (float), which the C64x+ also lacks in hardware, but whose RTS
 * operations cost about 5/8 of double's (systemc_model: rts_float_op_cycles 50 against
 * rts_double_op_cycles 80, sqrtf 250 against sqrt 500), and no libm trigonometry at all: atan2, sin
 * and cos are fw_mathf.h's polynomials (~25 float operations against 1800 cycles a call). The
 * degenerate-geometry tests on the inputs and the Cramer-Rao bound's rank test stay in double (the
 * reference's 1e-12 thresholds are below float's resolution), so the statuses are the reference's.
 * Per pose tried the heading's cosine and sine once (by series for a small step), the pose Jacobian
 * analytically (the reference's central differences would be 6 more projections per landmark), one
 * sqrtf and one fw_atan2f per landmark projection, the off-axis angle of a pixel from its radius
 * (Eq. 8 inverted), compares of squares rather than square roots.
 *
 * What float costs the pose (unit roundoff 6e-8): a residual is known to ~5e-5 px (the projection's
 * angle to 1.9e-7 rad, fw_mathf.h, times k ~ 180 px/rad, and a few roundings of a ~100 px offset
 * from the image centre); 1 px is ~1 cm on the floor at the paper's geometry (k = 3.2 px/deg, the
 * landmarks ~1.7 m above the lens), so the optimum the iterations find moves by ~0.5 um and its
 * heading by ~5e-7 rad against the reference's double one; the pose (metres ~ 2^2, ulp 2.4e-7 m)
 * and heading (ulp 2.4e-7 rad) are held to the same order. The iterations stop within 1e-5 of the
 * optimum (fw_ml.c STEP_TOLERANCE), as before; the pose frame quantises to 1 mm and 0.01 deg
 * (1.7e-4 rad): float's part is 1/2000 of the first and 1/300 of the second.
 *
 * Cost, charged by systemc_model from fw_ml_take_work's counts at the frame loop's marks
 * (HAL_WORK_PREDICT: landmarks predicted; HAL_WORK_LOCALIZE: landmarks measured and projections
 * with Jacobian; HAL_WORK_LOCALIZE_FIX: fixes tried and landmark pairs tested) as float
 * operations, float divisions, double operations and double divisions per unit, each counted in
 * this code on its main path (dm6437_params.hpp predict_* and localize_*; the counts are checked
 * against the code by tests/host_ref/firmware_ml_ops_test.cpp); each sqrtf as its RTS call.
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
 * project_landmark), in float with the heading's cosine and sine computed once for all: listed[l]
 * = 1, or 0 beyond the lens's field of view or off the sensor (then u[l] = v[l] = 0). */
void fw_ml_project_all(const fw_camera *camera, const fw_ml_pose *pose, const fw_landmark *landmarks, unsigned count,
                       double *u, double *v, int *listed);

/* The landmark's pixel is inside the usable area (multi_landmark_tracker.cpp, inside_usable_area):
 * on the sensor and at most camera->max_off_axis_deg off axis. */
int fw_ml_usable_pixel(const fw_camera *camera, double u, double v);

/* An angle wrapped into (-pi, pi] by whole turns (atan2(sin a, cos a) to rounding, without trig). */
double fw_ml_wrap(double angle);

/* The localizer's work since the last fw_ml_take_work, which systemc_model charges (see above). */
typedef struct fw_ml_work {
  uint32_t landmarks;   /* landmarks measured (one per observation of each fix tried) */
  uint32_t evaluations; /* landmark projections with their pose Jacobian (the iterations) */
  uint32_t fixes;       /* fixes tried (measure() run on >= 2 observations) */
  uint32_t pairs;       /* landmark pairs tested apart (measure()) */
  uint32_t predicted;   /* landmark projections without the Jacobian (fw_ml_project_all) */
} fw_ml_work;

void fw_ml_take_work(fw_ml_work *work);

/* The pose from n observations (n <= FW_MAX_LANDMARKS), ml with the consistency guard; fills
 * *report (status POSE_STATUS_*, sigmas from the Cramer-Rao bound at the fix, landmarks used).
 * `used` (may be null) receives 1 for each observation the fix kept. Returns 1 for a fix. */
int fw_ml_localize(const fw_site *site, const fw_observation *obs, int n, double pixel_sigma, pose_report *report,
                   int *used);

#ifdef __cplusplus
}
#endif

#endif
