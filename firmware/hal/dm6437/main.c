/* The DM6437 program: HAL up, the paper's site table (fw_site_paper), then one pass of the frame
 * loop per video frame, forever (fw_frame_loop.h). cl6x and tic6x-elf-gcc (firmware/gcc/) only. */
#if defined(__TI_COMPILER_VERSION__) || defined(OMNINAV_HAL_DM6437_SYNTAX_CHECK) || defined(__TMS320C6X__)

#include "firmware/app/fw_frame_loop.h"
#include "firmware/hal/dm6437/hal_dm6437.h"

/* The site table lives in L2 beside the rest of the state (fw_site holds ~8.5 KB: 256 landmarks). */
#pragma DATA_SECTION(site, ".l2data")
static fw_site site;

int main(void) {
  hal_dm6437_init();
  fw_site_paper(&site);
  if (fw_init(&site) != FW_SITE_OK) {
    for (;;) { /* a bad compiled-in table: nothing sensible to send */
    }
  }
  for (;;) (void)fw_process_frame();
}

#endif
