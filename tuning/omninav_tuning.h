/* The navigator's one parameter set: the defaults the float reference (algo/, host_ref/navigator/)
 * and the DSP firmware (firmware/app/) both read, so the two builds cannot drift apart.
 *
 * C99 and C89-clean (TI CGT 7.4 includes it), constants only: every value is a constant
 * expression, usable as a C++ default member initializer and in a C static initializer. Units
 * are in each name or comment; the paper's section where the value comes from, or the
 * measurement that chose it (reports/), is beside it. A firmware build converts these to its
 * fixed-point formats at start-up (fw_site.c), never keeps a second copy of the number.
 */
#ifndef OMNINAV_TUNING_H
#define OMNINAV_TUNING_H

/* ---- Colour particle filter, FMEPF Steps 1-3 and 5 (sec. 3.1-3.2) --------------------------- */
#define TUNING_PARTICLES 100             /* per landmark (sec. 6.3) */
#define TUNING_BINS_PER_AXIS 16          /* UV histogram: 16 x 16 bins (U >> 4, V >> 4) */
#define TUNING_MIN_SCORE 0.6             /* score (min of rho and foreground ratio) of a valid frame */
#define TUNING_SIGMA_POS_PX 2.0f         /* Step 2 position noise per frame */
#define TUNING_SIGMA_VEL_PX 1.0f         /* Step 2 velocity noise per frame */
#define TUNING_INIT_SIGMA_POS_PX 2.0f    /* Step 1 spread around the initial box */
#define TUNING_INIT_SIGMA_VEL_PX 1.0f
#define TUNING_LIKELIHOOD_SIGMA 0.1f     /* Nummiaro's sigma in exp(-(1 - rho) / (2 sigma^2)) */

/* ---- FMEPF Step 4 (algo/tracking/fmepf_tracker.hpp reads it) -------------------------------- */
#define TUNING_FMEPF_MIN_MARGIN_PX 8.0f
#define TUNING_FMEPF_VELOCITY_GAIN 0.5f
#define TUNING_FMEPF_ACQUIRE_MARGIN_PX 24.0f /* extra margin in the first acquire frames */
#define TUNING_FMEPF_ACQUIRE_FRAMES 2
#define TUNING_FMEPF_MISS_GROWTH_PX 8.0f     /* extra margin per consecutive miss */
#define TUNING_FMEPF_MAX_MARGIN_PX 96.0f
#define TUNING_FMEPF_MAX_EXPANSIONS 3        /* 4b retries with a wider ROI, same frame */
#define TUNING_FMEPF_EXPANSION_FACTOR 2.5f
#define TUNING_FMEPF_CLOUD_SIGMAS 3.0f
#define TUNING_FMEPF_MATCH_SIGMA_PX 2.0f     /* sigma_m of 4d */
#define TUNING_FMEPF_RESEED_GATE_PX 6.0f
#define TUNING_FMEPF_CENTROID_GROW_PX 2      /* 4c window: the target window grown by this per side */
#define TUNING_FMEPF_CENTROID_ITERATIONS 4   /* 4c mean-shift steps */
#define TUNING_FMEPF_RELEARN_RATIO 1.3f      /* re-learn when the centred window holds this much more
                                                foreground than at init */

/* ---- Multi-landmark tracking (algo/tracking/multi_landmark_tracker.hpp) ---------------------- */
#define TUNING_WINDOW_PX 16                /* largest tracked window side for the rendered scenes'
                                              landmarks (the paper's 30 x 30 was for larger ones) */
#define TUNING_WINDOW_PER_BLOB_SIZE 2.0    /* window = this x the detected blob's diameter ... */
#define TUNING_MIN_WINDOW_PX 12            /* ... clamped to [min, TUNING_WINDOW_PX] */
#define TUNING_MAX_OMEGA_DEG 70.0          /* usable image area: off-axis angle limit (Fig. 9) */
#define TUNING_IDENTITY_GATE_PX 60.0       /* a detection farther from a prediction is not that landmark */
#define TUNING_REGATE_AFTER_FRAMES 5       /* --window auto: the identity gate widens once a landmark has
                                              been missing this many frames, by its own size every as
                                              many frames (a stale prediction must not hide it) ... */
#define TUNING_MAX_GATE_FACTOR 4.0         /* ... up to this many times */
#define TUNING_OCCLUDED_FRAMES 25          /* occluded -> lost after this many frames */
#define TUNING_TRACK_MIN_MEMBER_SHARE 0.5  /* a valid track's window keeps >= this share of the colour-
                                              class members it held when (re)fitted */

/* ---- Recognition, region of feature shift (sec. 2, algo/recognition/) ------------------------ */
#define TUNING_RECOGNIZER_INITIAL_REGION_FRACTION 0.4 /* Step 1 region side / min(width, height) */
#define TUNING_RECOGNIZER_MIN_BLOB_PIXELS 30          /* Step 2 member pixels in the target window */
#define TUNING_RECOGNIZER_ACCEPT_FILL 0.0             /* optional member share of the window */
#define TUNING_RECOGNIZER_MIN_COMPACTNESS 0.7
#define TUNING_RECOGNIZER_MIN_SCALE 1.5               /* Step 3 region growth, noisy background */
#define TUNING_RECOGNIZER_MAX_SCALE 2.0               /* ... clean background */
#define TUNING_RECOGNIZER_NOISE_DENSITY_AT_MIN_SCALE 0.02
#define TUNING_RECOGNIZER_MEAN_SHIFT_ITERATIONS 4
#define TUNING_RECOGNIZER_MAX_DETECTIONS_PER_CLASS 4
#define TUNING_RECOGNIZER_MAX_REJECTIONS 8
#define TUNING_RECOGNIZER_BOX_TOLERANCE 0             /* levels added on each side of a class box */
/* Recognition's share of a frame, so that acquiring many landmarks at once never overruns the
 * 40 ms of a PAL frame (issue 12): each frame the waiting colours are searched in turn (from the one
 * the last frame stopped at) while their search areas fit in TUNING_RECOGNITION_BUDGET_PX pixels
 * less TUNING_RECOGNITION_PX_PER_TRACK per track held; at least one colour a frame, and with the
 * share spent, a colour whose waiting landmarks are all predicted is searched in the first one's
 * gate alone. The figures are the DM6437's (omninav budget, firmware in the model): a whole
 * 720 x 480 colour costs ~3 ms with no blob in it and ~6-7 ms with its landmarks in view (class map,
 * box counts and their DDR2 traffic: ~12 cycles per pixel); a tracked landmark ~64 000 cycles a
 * steady frame (100 particles), more in its first frames (search margin), so 8192 pixels (~100 000
 * cycles) each. Three 720 x 576 frames of search (~25 ms) then leave a 2-track map two whole PAL
 * colours a frame, and 256 tracks (27 ms) one gate. */
#define TUNING_RECOGNITION_BUDGET_PX 1244160L         /* 3 x 720 x 576 */
#define TUNING_RECOGNITION_PX_PER_TRACK 8192L

/* ---- Navigator: identity guard and localization (host_ref/navigator/navigator.hpp) ----------- */
#define TUNING_PIXEL_SIGMA 1.0           /* pixel noise assumed for the pose covariance */
#define TUNING_PREDICTION_MAX_AGE 50     /* frames a fix (extrapolated) predicts landmark pixels */
#define TUNING_PREDICTION_GATE_PX 40.0   /* a track farther than this from its prediction is not used */
#define TUNING_MAX_RESIDUAL_PX 5.0       /* a fix with a larger reprojection RMS drops its worst landmark */
#define TUNING_MAX_FIX_LANDMARKS 16      /* landmarks one ML fix takes: with more tracked (past the
                                            prediction gate) this many, spread evenly over them in map
                                            order, the i-th of m being number floor(i n / m) of the n -
                                            in the reference (navigator.cpp) and the firmware
                                            (fw_frame_loop.c) alike. Why a limit: the firmware's ML
                                            (fw_ml.c sizes its arrays by it) costs ~31 k cycles a landmark
                                            (DM6437 model on track_ring_32: 0.50 M a frame with 16, 0.06 M
                                            with 2; its consistency guard refits n times per drop). Why
                                            spread: 16 across the whole view already bound the fix's
                                            covariance well (track_ring_32: sigma x 3.6 mm, heading
                                            0.091 deg; all 32: 2.5 mm, 0.065 deg). Every paper
                                            configuration tracks fewer. */

#endif
