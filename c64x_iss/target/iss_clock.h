/* Pre-included (-include) into firmware/vector_check when it is built with tic6x-elf-gcc for the
 * ISS: vc_clock.h reads TSCL only under TI's compiler, so this header takes its include guard and
 * gives the same macros with GCC's inline assembly of MVC from TSCL (SPRU732 MVC, TSCL/TSCH). */
#ifndef OMNINAV_VC_CLOCK_H
#define OMNINAV_VC_CLOCK_H
#if !defined(__TMS320C6X__) || !defined(__GNUC__)
#error "iss_clock.h is for tic6x-elf-gcc only"
#endif
#define VC_HAVE_CLOCK 1
static inline unsigned long iss_tscl(void)
{
  unsigned long t;
  __asm__ __volatile__("mvc .s2 TSCL, %0" : "=b"(t));
  return t;
}
#define VC_CLOCK_START() ((void)0) /* the ISS's counter runs from reset */
#define VC_CLOCK() iss_tscl()
#endif
