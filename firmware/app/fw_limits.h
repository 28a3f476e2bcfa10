/* Named limits of the tracker firmware. Every static buffer of firmware/app/ is sized from these
 * (there is no allocation), and scripts/firmware.sh checks that the buffers fit the DM6437's memory
 * map (firmware/ti/dm6437.cmd).
 *
 * Alignment: the L2 buffers that the EDMA fills start on an L2 cache line (128 bytes,
 * CSL_CACHE_LINE_LEN) so that a cache block operation on one never touches a neighbour, and every
 * row of them is a multiple of 8 bytes so the kernels may read it with LDDW/_amem8.
 */
#ifndef OMNINAV_FIRMWARE_FW_LIMITS_H
#define OMNINAV_FIRMWARE_FW_LIMITS_H

#include "tuning/omninav_tuning.h"

/* Frames (PAL from the VPFE, docs/dm6437_facts.md): UYVY, 2 bytes per pixel. */
#define FW_FRAME_MAX_W 720
#define FW_FRAME_MAX_H 576
#define FW_FRAME_MAX_BYTES (FW_FRAME_MAX_W * FW_FRAME_MAX_H * 2)

/* The map and the tracker. */
#define FW_MAP_MAX_LANDMARKS 256 /* landmarks in the site map (indices fit fw_observation's uint8_t) */
#define FW_MAX_TRACKS 256        /* landmarks tracked at once: one tracker each, ~3.7 KB of state; the
                                    first 4 stay in L2, the others live in DDR2 and are paged into L2
                                    by EDMA for their updates (fw_track_pages.h) */
#define FW_MAX_LANDMARKS TUNING_MAX_FIX_LANDMARKS /* landmarks one ML fix uses (fw_ml.c sizes its
                                    arrays by it): the reference's limit, and its rule for picking
                                    them when more are tracked (tuning/omninav_tuning.h) */
#define FW_MAX_PAIRS 16          /* landmark pairs in travel order (paper Fig. 16) */
#define FW_MAX_COLORS 32         /* colour classes (paper Table 1 has 6; the 256-landmark sweep scene 23) */
#define FW_MAX_PARTICLES 128     /* per track; the paper uses 100 */

/* The DDR2 the tracker states are paged from (hal.h, hal_page_store): uncached DDR2 beside the
 * capture frames, read and written by the EDMA only, so no cache operation is ever needed. 1 MB
 * holds FW_MAX_TRACKS states (fw_frame_loop.c checks it at compile time). */
#define FW_PAGE_STORE_BYTES (1L << 20)

/* The tracked region is square, tuning.roi_px a side (paper sec. 6.3: 30 at 720 x 576; smaller
 * for smaller landmarks), even, within these bounds. */
#define FW_ROI_MIN 8
#define FW_ROI_MAX 32

/* --window auto (tuning/window_size_rule.h): the largest window side the rule fits to a blob. The
 * FMEPF tracks at most FW_FMEPF_MAX_WINDOW of it (fw_fmepf.h: its kernels' square-root table); the
 * colour-class tests and identity spans use the whole side, read in the DDR2 frame. */
#define FW_AUTO_WINDOW_MAX 80

/* The L2 buffer the FMEPF's ROI is copied into by EDMA (a larger ROI is read in DDR2):
 * 96 x 96 pixels = 192 bytes per row (a multiple of 8), 18 KB; also the smallest frame. */
#define FW_SEARCH_W 96
#define FW_SEARCH_H 96
#define FW_SEARCH_PITCH (FW_SEARCH_W * 2)
#define FW_SEARCH_BYTES (FW_SEARCH_PITCH * FW_SEARCH_H)

/* UV histograms: 16 bins per axis (U >> 4, V >> 4), U-major, u16 counts. */
#define FW_HIST_BIN_SHIFT 4
#define FW_HIST_BINS_PER_AXIS (256 >> FW_HIST_BIN_SHIFT)
#define FW_HIST_BINS (FW_HIST_BINS_PER_AXIS * FW_HIST_BINS_PER_AXIS)

/* Alignment of the EDMA-filled L2 buffers, bytes (one L2 cache line). */
#define FW_L2_BUFFER_ALIGN 128

#endif
