/* What the firmware knows about its installation: the camera (equidistant fisheye, paper Eqs. 8-9),
 * the landmark map with its colour classes (Table 1) and pairs in travel order, and the tracker's
 * tuning. On the chip it is the compiled-in table fw_site_paper() (or one flashed beside the code);
 * the host glue (host_ref/firmware_host/) fills it from the camera and map files.
 */
#ifndef OMNINAV_FIRMWARE_FW_SITE_H
#define OMNINAV_FIRMWARE_FW_SITE_H

#include "firmware/app/fw_limits.h"

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fw_camera {
  uint16_t width, height;  /* pixels */
  double cx, cy;           /* principal point, pixels */
  double k_px_per_deg;     /* r = k * omega (paper: 3.2) */
  double aspect;           /* fy / fx */
  int mirror;              /* 1: the sensor reads out flipped in u */
  double lens_height_m;    /* paper sec. 6.4: 0.87 */
  double max_off_axis_deg; /* a landmark farther off axis is outside the usable area (Fig. 9) */
  double fov_deg;          /* the lens's field of view (185); 0: not limiting, the sensor is */
  double chroma_delay_px;  /* the video chain's colour lag (camera.yaml chroma_delay_px): the colour
                              image is this many pixels right of the luma image; tracks are found in
                              the colour image and reported in the geometric one */
} fw_camera;

typedef struct fw_color_box {
  uint8_t u_lo, u_hi, v_lo, v_hi; /* inclusive, 0..255 (Table 1) */
} fw_color_box;

typedef struct fw_landmark {
  int32_t id;
  uint8_t color;        /* index into fw_site.colors */
  double x_m, y_m, z_m; /* world frame, z = height above the floor */
} fw_landmark;

/* The run-time choices of an installation. Every other parameter of the navigator is the one
 * parameter set the reference also reads (tuning/omninav_tuning.h), compiled in. */
typedef struct fw_tracker_tuning {
  uint16_t particles; /* per landmark, 4..FW_MAX_PARTICLES (paper: 100) */
  uint16_t roi_px;    /* the largest tracked window side, even, FW_ROI_MIN..FW_ROI_MAX (the
                         reference's --window; a blob's window follows its size below it); with
                         auto_window the side identity tests use at least (the reference's
                         window_px, TUNING_WINDOW_PX) */
  uint8_t auto_window; /* 1 (the default, the reference's --window auto): each track's window
                          fitted to its blob by tuning/window_size_rule.h and refitted as the blob
                          grows or shrinks, the colour-class tests on every track (fw_frame_loop.h) */
  uint32_t seed;      /* the trackers' seed (landmark i's tracker: seed + i), never 0 */
} fw_tracker_tuning;

typedef struct fw_site {
  fw_camera camera;
  uint8_t color_count;
  fw_color_box colors[FW_MAX_COLORS];
  uint16_t landmark_count; /* up to FW_MAP_MAX_LANDMARKS (256: not a uint8_t) */
  fw_landmark landmarks[FW_MAP_MAX_LANDMARKS];
  uint8_t pair_count;
  uint8_t pairs[FW_MAX_PAIRS][2]; /* indices into landmarks; the two differ in colour */
  fw_tracker_tuning tuning;
} fw_site;

/* The paper's installation: 720 x 576, k = 3.2, lens 0.87 m; A (red) at the origin 2.56 m high,
 * B (yellow) 2.65 m along +x, 2.49 m high (sec. 6.4); Table 1 colours; 100 particles. */
void fw_site_paper(fw_site *site);

/* Default tuning (used by fw_site_paper and by the host glue). */
void fw_tracker_tuning_default(fw_tracker_tuning *tuning);

/* 0 if the site is usable; otherwise a code naming the first problem (FW_SITE_*). */
enum fw_site_problem {
  FW_SITE_OK = 0,
  FW_SITE_BAD_CAMERA,
  FW_SITE_TOO_MANY,       /* landmarks, colours, pairs or particles above the limits */
  FW_SITE_BAD_COLOR,      /* a landmark's colour index or a colour box is out of range */
  FW_SITE_BAD_PAIR,       /* a pair names a missing landmark, or both share a colour */
  FW_SITE_BAD_TUNING
};
int fw_site_check(const fw_site *site);
const char *fw_site_problem_name(int problem);

#ifdef __cplusplus
}
#endif

#endif
