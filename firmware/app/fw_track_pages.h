/* The trackers' states paged between DDR2 and L2 SRAM by EDMA.
 *
 * One FMEPF state is ~3.7 KB (fw_fmepf.h: the model and foreground bins, 5 floats per particle), so
 * FW_MAX_TRACKS = 256 of them (~0.9 MB) cannot live in the 128 KB of L2. The first
 * FW_RESIDENT_TRACKS (slots 0..3: the trackers recognition hands out first, so every configuration
 * with that few tracks, the paper's two included, runs as before, without a transfer) stay in L2;
 * the others live in the page store
 * (hal.h hal_page_store: uncached DDR2 that only the EDMA touches, so no cache operation is ever
 * needed) and each is copied into one of two L2 working copies for its update, ping-pong as the ROI
 * fetches are: while track j runs on one copy, track j+1's state comes into the other; after it,
 * track j's copy goes back while the frame loop finishes j (colour tests, centroid), and the next
 * take waits for that write-back (the one transfer left on the core's path: ~3.7 KB from L2 to
 * DDR2). One EDMA channel (FW_PAGE_CHANNEL) carries both directions, one transfer in flight
 * (hal.h), queued on TC0 behind and before the ROI fetches of channel 0.
 * The kernels always see one of the two copies, so the L1D holds their lines as it did when the
 * trackers were in L2; the C64x+ keeps L1D coherent with EDMA reads and writes of L2 SRAM (SPRU871
 * "L1D/L2 coherence", the snoops of DMA accesses to L2 SRAM), so the copies need no cache operation.
 * Not re-entrant, static state only. */
#ifndef OMNINAV_FIRMWARE_FW_TRACK_PAGES_H
#define OMNINAV_FIRMWARE_FW_TRACK_PAGES_H

#include "firmware/app/fw_fmepf.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FW_PAGE_CHANNEL 1 /* channel 0 is the ROI's and recognition's */
#define FW_RESIDENT_TRACKS 4 /* trackers whose states stay in L2 (~3.7 KB each) */

/* The two L2 working copies (the frame loop's, beside its ROI buffer); resets the pager. */
void fw_pages_init(fw_fmepf *copy0, fw_fmepf *copy1);

/* An update pass over tracker slots in any order: begin with the pass's first paged slot (or
 * FW_PAGES_NONE); for each slot, take it - its resident state, or for a paged one its state in a
 * working copy, with the pass's next paged slot (or FW_PAGES_NONE) on its way into the other copy -
 * work on it, put it back (or drop it: a freed tracker's state is never read again); finish waits
 * for the last transfer. */
#define FW_PAGES_NONE (-1)
void fw_pages_begin(int first_paged_slot);
fw_fmepf *fw_pages_take(unsigned slot, int next_paged_slot);
void fw_pages_put(unsigned slot);
/* The copy taken last is about to change again after fw_pages_put (a refitted window): waits until
 * its write-back has read it; put it again after the change. */
void fw_pages_hold(void);
void fw_pages_finish(void);

/* Outside a pass (a track starting): where to build slot's state (its resident state, or a working
 * copy), and its store into the slot's page (waited: recognition frames are not the steady ones). */
fw_fmepf *fw_pages_scratch(unsigned slot);
void fw_pages_store(unsigned slot);

/* Bytes moved by the EDMA since fw_pages_init (both directions), for the tests. */
uint32_t fw_pages_bytes(void);

#ifdef __cplusplus
}
#endif

#endif
