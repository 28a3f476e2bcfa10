/* What differs between TI's cl6x and the host compilers, in one place.
 *   FW_ALIGNED(n)   alignment of a static buffer on gcc/clang; on cl6x the definition is preceded by
 *                   #pragma DATA_ALIGN (the TI pragma names the symbol, so it is written beside
 *                   each buffer, under #ifdef __TI_COMPILER_VERSION__).
 * Section names used by those pragmas, placed by firmware/ti/dm6437.cmd:
 *   .l2buf   EDMA-filled L2 SRAM buffers (the ROI window; recognition's frame-row bands)
 *   .l2data  hot state in L2 SRAM (tracks, particles, kernel scratch)
 */
#ifndef OMNINAV_FIRMWARE_FW_PLATFORM_H
#define OMNINAV_FIRMWARE_FW_PLATFORM_H

#if defined(__TI_COMPILER_VERSION__)
#define FW_ALIGNED(n)
#elif defined(__GNUC__)
#define FW_ALIGNED(n) __attribute__((aligned(n)))
#else
#define FW_ALIGNED(n)
#endif

/* sqrtf: C99's; TI's RTS has it, but a strict C89 math.h (the host's C89 check, scripts/firmware.sh)
 * declares only sqrt. Used where the argument and result are float (single-precision RTS call). */
#if !defined(__TI_COMPILER_VERSION__) && (!defined(__STDC_VERSION__) || __STDC_VERSION__ < 199901L)
float sqrtf(float x);
#endif

#endif
