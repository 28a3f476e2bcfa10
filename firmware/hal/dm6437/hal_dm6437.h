/* The chip backend of the HAL (hal.h) for the TMS320DM6437: VPFE CCDC capture into DDR2 frame
 * buffers, EDMA3 channels 62/63 for the ping-pong copies, UART0 at 115200 8N1, TSCL, cache block
 * operations. Polled, no interrupt service routines. cl6x only (dm6437_regs.h).
 *
 * Preconditions left to the board's GEL file or boot loader (not done here, see firmware/ti/README.md):
 * PLL1/PLL2 and DDR2 set up, the PSC modules of VPSS, EDMA3 CC/TCs and UART0 enabled, the VPSS
 * clock on, and the EVM's TVP5146 decoder programmed over I2C to send ITU-R BT.656 PAL. */
#ifndef OMNINAV_FIRMWARE_HAL_DM6437_HAL_DM6437_H
#define OMNINAV_FIRMWARE_HAL_DM6437_HAL_DM6437_H

#include "firmware/hal/hal.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Caches (L2 all SRAM, L1P/L1D 32 KB caches, only the code's 16 MB of DDR2 cacheable), UART0,
 * the EDMA channels, TSCL, and the CCDC capture. */
void hal_dm6437_init(void);

/* Waits until every byte hal_uart_write queued has been loaded into the UART0 FIFO (a busy-wait:
 * for a harness that stops after a last frame, as the SystemC model does; the frame loop itself
 * never calls it). */
void hal_dm6437_uart_flush(void);

/* TSCL cycles accumulated per hal_work kind (readable from the debugger). */
extern volatile uint32_t hal_dm6437_work_cycles[HAL_WORK_KINDS];

#ifdef __cplusplus
}
#endif

#endif
