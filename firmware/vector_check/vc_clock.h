/* Cycle counts on the target: the C64x+ time-stamp counter TSCL (SPRU732, "Time Stamp Counter":
 * counts CPU cycles once written; the first write starts it), read before and after a call as
 * hal_cycles does in the firmware: under TI's cl6x through its cregister, under tic6x-elf-gcc through
 * MVC. On the host there is no such counter: VC_HAVE_CLOCK is 0 and
 * the runner prints the cycle model's prediction alone. */
#ifndef OMNINAV_VC_CLOCK_H
#define OMNINAV_VC_CLOCK_H

#ifdef __TI_COMPILER_VERSION__
#include <c6x.h>
#define VC_HAVE_CLOCK 1
#define VC_CLOCK_START() (TSCL = 0)
#define VC_CLOCK() ((unsigned long)TSCL)
#elif defined(__TMS320C6X__) && defined(__GNUC__)
/* tic6x-elf-gcc (the ISS build, docs/c64x_iss.md): GCC has no cregister, so MVC itself (.S2 only,
 * hence "b"), as firmware/hal/dm6437/dm6437_access.h; the ISS implements TSCL (c64x_iss/cpu.cpp). */
static __inline__ unsigned long vc_tscl(void)
{
  unsigned long t;
  __asm__ __volatile__("mvc .s2 TSCL, %0" : "=b"(t));
  return t;
}
#define VC_HAVE_CLOCK 1
#define VC_CLOCK_START() __asm__ __volatile__("mvc .s2 %0, TSCL" : : "b"(0u)) /* any write starts it */
#define VC_CLOCK() vc_tscl()
#else
#define VC_HAVE_CLOCK 0
#define VC_CLOCK_START() ((void)0)
#define VC_CLOCK() 0UL
#endif

#endif
