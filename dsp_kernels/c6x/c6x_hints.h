/* Compiler hints of TI's cl6x behind macros, so kernel sources stay one text for both compilers.
 *   OMNINAV_NASSERT(x)                 -> _nassert(x) on TI (a promise the optimizer uses, e.g.
 *                                         alignment); assert(x) on the host so tests check it.
 *   OMNINAV_MUST_ITERATE(min,max,mult) -> #pragma MUST_ITERATE(min,max,mult) on TI (trip-count
 *                                         facts for the software pipeliner); nothing on the host.
 *   An empty max is allowed, as in TI's pragma: OMNINAV_MUST_ITERATE(4, , 4).
 *   OMNINAV_ALWAYS_INLINE              -> a static function every call of which is inlined, so a
 *                                         constant argument (e.g. a group count) specializes its
 *                                         body: GCC's always_inline attribute on the host; on TI
 *                                         plain inline (cl6x -o3 inlines static functions called
 *                                         with constants; ASSUMPTION, to be checked in the
 *                                         compiler's feedback when the TI build runs).
 */
#ifndef OMNINAV_C6X_HINTS_H
#define OMNINAV_C6X_HINTS_H

#define OMNINAV_C6X_STRINGIFY(x) #x

#ifdef __TI_COMPILER_VERSION__
#define OMNINAV_NASSERT(x) _nassert(x)
#define OMNINAV_MUST_ITERATE(min, max, mult) _Pragma(OMNINAV_C6X_STRINGIFY(MUST_ITERATE(min, max, mult)))
#define OMNINAV_ALWAYS_INLINE static inline
#elif defined(__TMS320C6X__) && defined(__GNUC__)
/* GCC on the C6x (tic6x-elf-gcc): the promise as _nassert's (no assert: the chip has no console),
 * no trip-count pragma (GCC has none). */
#define OMNINAV_NASSERT(x) ((x) ? (void)0 : __builtin_unreachable())
#define OMNINAV_MUST_ITERATE(min, max, mult)
#define OMNINAV_ALWAYS_INLINE static inline __attribute__((always_inline))
#else
#include <assert.h>
#define OMNINAV_NASSERT(x) assert(x)
#define OMNINAV_MUST_ITERATE(min, max, mult)
#define OMNINAV_ALWAYS_INLINE static inline __attribute__((always_inline))
#endif

#endif
