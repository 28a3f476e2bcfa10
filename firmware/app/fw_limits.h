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

/* Frames (PAL from the VPFE, docs/dm6437_facts.md): UYVY, 2 bytes per pixel. */
#define FW_FRAME_MAX_W 720
#define FW_FRAME_MAX_H 576
#define FW_FRAME_MAX_BYTES (FW_FRAME_MAX_W * FW_FRAME_MAX_H * 2)

/* The map and the tracker. */
#define FW_MAX_LANDMARKS 16 /* landmarks in the site map */
#define FW_MAX_PAIRS 16     /* landmark pairs in travel order (paper Fig. 16) */
#define FW_MAX_COLORS 8     /* colour classes (paper Table 1 has 6) */
#define FW_MAX_TRACKS 8     /* landmarks tracked at once (every usable one, the ML fix uses them all; ~4.2 KB of L2 each) */
#define FW_MAX_PARTICLES 128 /* per track; the paper uses 100 */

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
