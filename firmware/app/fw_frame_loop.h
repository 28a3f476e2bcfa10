/* The frame loop of the DSP navigator (paper sec. 5.1, 5.3, Fig. 9), the reference's
 * (host_ref/navigator/navigator.cpp over algo/tracking/multi_landmark_tracker.cpp) step for step.
 * Per video frame:
 *   1. wait for the VPFE's frame in DDR2 (HAL)
 *   2. predict every landmark's pixel from the last fix, extrapolated at the velocity of the last
 *      two (map-aided identity), for TUNING_PREDICTION_MAX_AGE frames
 *   3. FMEPF Steps 2-5 on every tracked landmark (fw_fmepf.h: the reference tracker on the
 *      fixed-point kernels); a track leaving the usable area is `outside`, a failed match
 *      `occluded` and back to recognition in the same frame; two tracks of one colour on one blob:
 *      the one nearer its prediction keeps it
 *   4. recognition (fw_feature_shift.h: region of feature shift, the class map built by its kernel on
 *      bands of frame rows EDMA'd into the ROI buffer, idle between tracks) for every
 *      landmark without a track that the prediction does not put outside the usable area; a
 *      detection goes to the landmark whose predicted pixel is nearest (within the identity gate),
 *      or without a prediction to the landmark seen nearest it; up to FW_MAX_TRACKS at once
 *   5. the pair in use (travel order, Fig. 16) and the pose: ML over every tracked landmark that
 *      its prediction does not reject (fw_ml.h), at most FW_MAX_LANDMARKS of them spread evenly over
 *      those (the localizer's cost grows with each; the paper's configurations track fewer)
 * With tuning.auto_window (the default, the reference's --window auto): recognition starts with a
 * TUNING_WINDOW_START_PX window and doubles it while a blob overflows it (fw_feature_shift.h); a
 * track starts with the side tuning/window_size_rule.h fits to the blob's extent and is refitted
 * when the blob's extent asks for a side more than TUNING_WINDOW_REFIT_PERCENT away; a valid track
 * keeps >= TUNING_TRACK_MIN_MEMBER_SHARE of the class members it held when fitted and its centre
 * is their mean-shifted centroid (fw_class_window.h); identity gates widen for a landmark missing
 * more than TUNING_REGATE_AFTER_FRAMES frames. Tracks are kept in the colour image, which lags
 * the geometric one by camera.chroma_delay_px: predictions move into it, reported and localized
 * centres out of it.
 *   6. encode the pose frame (pose_frame.h) and send it on the UART (HAL)
 * All state is static (no allocation); fw_init resets it. Not re-entrant: one firmware per
 * process, as on the chip. Up to FW_MAP_MAX_LANDMARKS landmarks and FW_MAX_TRACKS trackers: the
 * per-landmark state is in L2, and so are the first FW_RESIDENT_TRACKS trackers' states (~3.7 KB
 * each); the others' are in DDR2, each paged into an L2 working copy by EDMA for its update
 * (fw_track_pages.h). */
#ifndef OMNINAV_FIRMWARE_FW_FRAME_LOOP_H
#define OMNINAV_FIRMWARE_FW_FRAME_LOOP_H

#include "firmware/app/fw_site.h"
#include "firmware/app/pose_frame.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Copies the site and resets every track. Returns FW_SITE_OK or the site's problem (then
 * fw_process_frame refuses to run). */
int fw_init(const fw_site *site);

/* Processes one frame. Returns 1, or 0 when the video source has ended (or fw_init failed). */
int fw_process_frame(void);

/* Runs until the source ends (never, on the chip). Returns the number of frames processed. */
uint32_t fw_run(void);

/* Read-only views for tests and the host glue. */
const pose_report *fw_last_pose(void);
unsigned fw_current_pair(void); /* the pair in use, pair_count when none */

/* What the loop knows of one map landmark after the last frame (multi_landmark_tracker.hpp's
 * LandmarkTrack), in plain numbers: the host writes tracks.csv from it. */
enum fw_track_status {
  FW_TRACK_TRACKING = 0, /* valid this frame */
  FW_TRACK_LOST,         /* occluded too long, or dropped for an identity conflict */
  FW_TRACK_OCCLUDED,     /* the match failed inside the usable area */
  FW_TRACK_OUTSIDE,      /* beyond the usable area, by track or by prediction */
  FW_TRACK_NOT_FOUND     /* never acquired */
};
typedef struct fw_track_view {
  int active;             /* a tracker follows it */
  int matched;            /* found this frame (only then is it used for a fix) */
  int started_this_frame; /* recognition started the track in this frame */
  unsigned status;        /* enum fw_track_status */
  unsigned landmark;      /* index into fw_site.landmarks */
  double u_px, v_px;      /* centre, frame pixels (the last known one when not tracking) */
  double score;           /* the match's score, 0..1 */
} fw_track_view;
fw_track_view fw_landmark_view(unsigned landmark); /* status outside for an index beyond the map */

/* The pair in use (paper Fig. 16: hand-over in travel order), pair_count when none, and whether the
 * last frame handed over from one pair to another. */
int fw_pair_handed_over(void);

#ifdef __cplusplus
}
#endif

#endif
