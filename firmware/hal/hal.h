/* Hardware abstraction of the TMS320DM6437 for the tracker firmware (firmware/app/).
 *
 * The application calls only these functions; one backend is linked:
 *   hal/dm6437/  the chip at register level (VPFE CCDC, EDMA3, UART0, TSCL, cache controller);
 *                builds only with TI's cl6x
 *   hal/host/    a PC: frames from a callback into a DDR2-like static buffer, the EDMA's AB-sync
 *                semantics done with memcpy (hal/soft/), the UART into a callback
 *   hal/systemc/ forwards every call to callbacks the SystemC model of the DM6437 installs, so the
 *                model charges simulated time for each transfer and each kernel
 *
 * C89 + <stdint.h> (TI CGT 7.4 has no --c99 mode), no allocation, no I/O library.
 */
#ifndef OMNINAV_FIRMWARE_HAL_H
#define OMNINAV_FIRMWARE_HAL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- video port (VPFE CCDC writing UYVY frames into DDR2) ---------------------------------- */

typedef struct hal_frame {
  const uint8_t *uyvy;  /* first byte of the frame in DDR2: U0 Y0 V0 Y1 U2 Y2 V2 Y3 ... */
  uint32_t pitch_bytes; /* from one line to the next (1440 for PAL's 720 pixels) */
  uint16_t width;       /* pixels, even */
  uint16_t height;      /* lines */
  uint32_t index;       /* capture counter */
  uint32_t time_ms;     /* capture time, ms since start */
} hal_frame;

/* Blocks until the capture has written a whole frame and fills *frame. Returns 1, or 0 when the
 * source has ended (a file or a simulation does; the chip never returns 0). The buffer stays the
 * firmware's until hal_video_release_frame: capture writes into another buffer meanwhile. */
int hal_video_wait_frame(hal_frame *frame);
void hal_video_release_frame(const hal_frame *frame);

/* ---- EDMA3 (one transfer per channel in flight) -------------------------------------------- */

/* The PaRAM fields of one AB-synchronized transfer (SPRU987): CCNT frames, each of BCNT arrays of
 * ACNT contiguous bytes. Array b of frame c starts at src + c * src_cidx + b * src_bidx (and the
 * same for dst): in AB-sync the C index steps from the start of one frame to the start of the
 * next. A plain 2-D copy has ccnt = 1. Index fields are signed 16-bit as in the PaRAM. */
typedef struct hal_edma_transfer {
  const void *src;
  void *dst;
  uint16_t acnt;     /* bytes per array, >= 1 */
  uint16_t bcnt;     /* arrays per frame, >= 1 */
  uint16_t ccnt;     /* frames, >= 1 */
  int16_t src_bidx;  /* bytes between arrays */
  int16_t dst_bidx;
  int16_t src_cidx;  /* bytes between frames */
  int16_t dst_cidx;
} hal_edma_transfer;

#define HAL_EDMA_CHANNELS 2 /* the ping and the pong buffer of firmware/app/ */

/* Starts the transfer on channel (0 .. HAL_EDMA_CHANNELS-1); returns at once. */
void hal_edma_copy_2d(unsigned channel, const hal_edma_transfer *transfer);
/* Blocks until the channel's last transfer has completed. */
void hal_edma_wait(unsigned channel);

/* The page store: FW_PAGE_STORE_BYTES (fw_limits.h) of DDR2, 8-byte aligned, that only the EDMA
 * reads and writes (the firmware pages its tracker states between it and L2 SRAM: fw_track_pages.h).
 * On the chip it is uncached DDR2 beside the capture frames (section .pages, MAR129..135 = 0), so
 * no cache operation is needed for it; the model build puts it in its DDR2 memory, the host build
 * in a static buffer. Never null. */
void *hal_page_store(void);

/* ---- UART0 (the pose stream) --------------------------------------------------------------- */

void hal_uart_write(const uint8_t *bytes, size_t count);

/* ---- time and caches ----------------------------------------------------------------------- */

/* CPU cycles, 32 bits, wrapping (TSCL on the C64x+; 7.16 s at 600 MHz). */
uint32_t hal_cycles(void);

/* Cache block operations on a byte range (L2/L1D on the chip, SPRU862). The frame loop itself
 * needs none: the EDMA reads DDR2 and writes L2 SRAM, and the C64x+ keeps L1D coherent with DMA
 * writes into L2 SRAM; the frame buffers lie in DDR2 that is not cacheable (ti/README.md). */
void hal_cache_writeback(const void *address, size_t bytes);
void hal_cache_invalidate(const void *address, size_t bytes);

/* ---- work marks (what ran, for the cycle budget) ------------------------------------------- */

/* The kind of work the firmware has just finished; items and size say how much (see each). */
typedef enum hal_work {
  HAL_WORK_RECOGNITION = 0, /* items = mask pixels and box positions the C visits, size = detections */
  HAL_WORK_PROPAGATION,     /* items = particles */
  HAL_WORK_WEIGHTING,       /* items = particles, size = ROI pixels per particle histogram */
  HAL_WORK_ROI_MATCH,       /* items = window positions tried, size = ROI pixels */
  HAL_WORK_RESAMPLING,      /* items = particles */
  HAL_WORK_LOCALIZE,        /* items = landmarks measured, size = landmark projections with Jacobian */
  HAL_WORK_POSE_OUTPUT,     /* items = bytes sent */
  HAL_WORK_CENTROID,        /* FMEPF 4c-4d: items = centroid windows, size = pixels per window */
  HAL_WORK_RESEED,          /* FMEPF Step 1 / 4d's reseed: items = particles drawn */
  HAL_WORK_LEARN_MODEL,     /* FMEPF Step 1 / re-learning: items = bins the window holds, size = window pixels */
  HAL_WORK_PREDICT,         /* the landmarks' pixels from the last fix: items = landmarks projected */
  HAL_WORK_LOCALIZE_FIX,    /* items = fixes tried (each: its seed, CRLB, report), size = landmark pairs tested */
  HAL_WORK_KINDS
} hal_work;

/* Called after each step. The chip accumulates the TSCL cycles since the previous mark per kind;
 * the SystemC backend lets the model charge the step's modelled cycles; the host counts calls. */
void hal_work_done(hal_work kind, uint32_t items, uint32_t size);

#ifdef __cplusplus
}
#endif

#endif
