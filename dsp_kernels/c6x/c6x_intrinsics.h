/* C64x+ intrinsics for the kernels: TI's own on cl6x, the instructions themselves on GCC for the C6x
 * (tic6x-elf-gcc: c6x_intrinsics_gcc.h), a host emulation everywhere else.
 *
 * Semantics follow the C64x+ instruction set reference (SPRU732) and the C6000 compiler guide's
 * intrinsic table; byte k of a word is bits 8k..8k+7, halfword k is bits 16k..16k+15. 64-bit values
 * are long long (the TI type of _amem8, _itoll, _mpy2ll, ...) split with _hill / _loll: on TI
 * _hi / _lo take a double, so kernels never use them on long long. All arithmetic is done on
 * uint32_t / int64_t so that overflow wraps exactly as the hardware does (C's signed overflow
 * is undefined; 0x8000 * 0x8000 * 2 does not fit an int).
 *
 * Census: with OMNINAV_C6X_CENSUS defined every intrinsic increments its counter in
 * c6x_census.h, and kernel names get the _census suffix (c6x_census_names.h) so the census build
 * links beside the normal one. Without it the counting compiles to nothing.
 *
 * Modelled: CSR.SAT set by _sadd / _ssub on saturation (c6x_host_state.h); _spack2 saturates but
 * leaves SAT alone (SPRU732 for SPACK2). _amem2/4/8 abort on a misaligned address on the host.
 * Shift counts: _extu / _ext take csta, cstb in 0..31 (5-bit constants); _shru2 uses the five
 * LSBs of its count, and counts of 16..31 give 0 in each half.
 */
#ifndef OMNINAV_C6X_INTRINSICS_H
#define OMNINAV_C6X_INTRINSICS_H

#include "dsp_kernels/c6x/c6x_hints.h"

#ifdef __TI_COMPILER_VERSION__
#include <c6x.h>
#elif defined(__TMS320C6X__) && defined(__GNUC__)
#include "dsp_kernels/c6x/c6x_intrinsics_gcc.h"
#else

#include <stdint.h>
#include <string.h>

#include "dsp_kernels/c6x/c6x_census.h"
#include "dsp_kernels/c6x/c6x_host_state.h"

#ifdef OMNINAV_C6X_CENSUS
#include "dsp_kernels/c6x/c6x_census_names.h"
#define C6X_COUNT(op) (++c6x_census_counter[C6X_OP_##op])
#else
#define C6X_COUNT(op) ((void)0)
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Lvalue types for the memory intrinsics: may_alias because kernels read u8 / u16 buffers as
 * words (what LDW does), aligned(1) for the non-aligned LDNW / LDNDW forms. */
typedef uint16_t __attribute__((may_alias)) c6x_u16_lvalue;
typedef uint32_t __attribute__((may_alias)) c6x_u32_lvalue;
typedef long long __attribute__((may_alias)) c6x_s64_lvalue;
typedef uint32_t __attribute__((may_alias, aligned(1))) c6x_u32_unaligned_lvalue;
typedef long long __attribute__((may_alias, aligned(1))) c6x_s64_unaligned_lvalue;

static inline const void *c6x_check_aligned(const void *p, unsigned alignment, const char *name)
{
  if (((uintptr_t)p & (uintptr_t)(alignment - 1u)) != 0) c6x_host_misaligned(p, alignment, name);
  return p;
}

/* ---- loads and stores: each use is one LD/ST of the named width ---- */
static inline c6x_u16_lvalue *c6x_amem2(void *p) { C6X_COUNT(AMEM2); return (c6x_u16_lvalue *)(void *)(uintptr_t)c6x_check_aligned(p, 2, "_amem2"); }
static inline const c6x_u16_lvalue *c6x_amem2_const(const void *p) { C6X_COUNT(AMEM2_CONST); return (const c6x_u16_lvalue *)c6x_check_aligned(p, 2, "_amem2_const"); }
static inline c6x_u32_lvalue *c6x_amem4(void *p) { C6X_COUNT(AMEM4); return (c6x_u32_lvalue *)(void *)(uintptr_t)c6x_check_aligned(p, 4, "_amem4"); }
static inline const c6x_u32_lvalue *c6x_amem4_const(const void *p) { C6X_COUNT(AMEM4_CONST); return (const c6x_u32_lvalue *)c6x_check_aligned(p, 4, "_amem4_const"); }
static inline c6x_s64_lvalue *c6x_amem8(void *p) { C6X_COUNT(AMEM8); return (c6x_s64_lvalue *)(void *)(uintptr_t)c6x_check_aligned(p, 8, "_amem8"); }
static inline const c6x_s64_lvalue *c6x_amem8_const(const void *p) { C6X_COUNT(AMEM8_CONST); return (const c6x_s64_lvalue *)c6x_check_aligned(p, 8, "_amem8_const"); }
static inline c6x_u32_unaligned_lvalue *c6x_mem4(void *p) { C6X_COUNT(MEM4); return (c6x_u32_unaligned_lvalue *)p; }
static inline const c6x_u32_unaligned_lvalue *c6x_mem4_const(const void *p) { C6X_COUNT(MEM4_CONST); return (const c6x_u32_unaligned_lvalue *)p; }
static inline c6x_s64_unaligned_lvalue *c6x_mem8(void *p) { C6X_COUNT(MEM8); return (c6x_s64_unaligned_lvalue *)p; }
static inline const c6x_s64_unaligned_lvalue *c6x_mem8_const(const void *p) { C6X_COUNT(MEM8_CONST); return (const c6x_s64_unaligned_lvalue *)p; }

/* As on TI these are lvalues: x = _amem4(p); _amem4(p) = x; */
#define _amem2(p) (*c6x_amem2((void *)(p)))
#define _amem2_const(p) (*c6x_amem2_const((const void *)(p)))
#define _amem4(p) (*c6x_amem4((void *)(p)))
#define _amem4_const(p) (*c6x_amem4_const((const void *)(p)))
#define _amem8(p) (*c6x_amem8((void *)(p)))
#define _amem8_const(p) (*c6x_amem8_const((const void *)(p)))
#define _mem4(p) (*c6x_mem4((void *)(p)))
#define _mem4_const(p) (*c6x_mem4_const((const void *)(p)))
#define _mem8(p) (*c6x_mem8((void *)(p)))
#define _mem8_const(p) (*c6x_mem8_const((const void *)(p)))

/* ---- register pairs ---- */
static inline unsigned _hill(long long x) { C6X_COUNT(HILL); return (unsigned)((unsigned long long)x >> 32); }
static inline unsigned _loll(long long x) { C6X_COUNT(LOLL); return (unsigned)((unsigned long long)x & 0xFFFFFFFFu); }
static inline long long _itoll(unsigned hi, unsigned lo)
{
  C6X_COUNT(ITOLL);
  return (long long)(((unsigned long long)hi << 32) | (unsigned long long)lo);
}
/* TI's _hi / _lo read the halves of a double register pair (bit copy, no conversion). */
static inline unsigned _hi(double x) { unsigned long long b; C6X_COUNT(HI); memcpy(&b, &x, sizeof b); return (unsigned)(b >> 32); }
static inline unsigned _lo(double x) { unsigned long long b; C6X_COUNT(LO); memcpy(&b, &x, sizeof b); return (unsigned)(b & 0xFFFFFFFFu); }

/* ---- lane helpers (not intrinsics) ---- */
static inline uint32_t c6x_byte(uint32_t x, int k) { return (x >> (8 * k)) & 0xFFu; }
static inline int32_t c6x_sbyte(uint32_t x, int k) { return (int32_t)c6x_byte(x, k) - (int32_t)((c6x_byte(x, k) & 0x80u) << 1); }
static inline uint32_t c6x_half(uint32_t x, int k) { return (x >> (16 * k)) & 0xFFFFu; }
static inline int32_t c6x_shalf(uint32_t x, int k) { return (int32_t)c6x_half(x, k) - (int32_t)((c6x_half(x, k) & 0x8000u) << 1); }
/* Two's-complement reinterpretation, spelled out (conversion of out-of-range values to int is
 * implementation-defined in C99). */
static inline int c6x_as_int(uint32_t x) { return x < 0x80000000u ? (int)x : -(int)(0xFFFFFFFFu - x) - 1; }
static inline uint32_t c6x_arith_shr(uint32_t x, unsigned s) { return (x & 0x80000000u) ? ~(~x >> s) : x >> s; }

/* ---- dot products and multiplies (.M unit) ---- */
static inline unsigned _dotpu4(unsigned a, unsigned b)
{
  uint32_t sum = 0;
  int k;
  C6X_COUNT(DOTPU4);
  for (k = 0; k < 4; ++k) sum += c6x_byte(a, k) * c6x_byte(b, k);
  return sum;
}
static inline int _dotpsu4(int a, unsigned b)
{
  int32_t sum = 0;
  int k;
  C6X_COUNT(DOTPSU4);
  for (k = 0; k < 4; ++k) sum += c6x_sbyte((uint32_t)a, k) * (int32_t)c6x_byte(b, k);
  return sum;
}
static inline int _dotp2(int a, int b)
{
  int64_t sum = (int64_t)c6x_shalf((uint32_t)a, 0) * c6x_shalf((uint32_t)b, 0) +
                (int64_t)c6x_shalf((uint32_t)a, 1) * c6x_shalf((uint32_t)b, 1);
  C6X_COUNT(DOTP2);
  return c6x_as_int((uint32_t)((uint64_t)sum & 0xFFFFFFFFu)); /* 2 x (-32768)^2 wraps to INT_MIN */
}
static inline long long _mpyu4ll(unsigned a, unsigned b)
{
  uint64_t r = 0;
  int k;
  C6X_COUNT(MPYU4LL);
  for (k = 0; k < 4; ++k) r |= (uint64_t)(c6x_byte(a, k) * c6x_byte(b, k)) << (16 * k);
  return (long long)r;
}
/* MPYSU4 (SPRU732): byte k of a (signed) times byte k of b (unsigned), four signed 16-bit products;
 * bytes 0, 1 in the low word (halves 0, 1), bytes 2, 3 in the high word. */
static inline long long _mpysu4ll(int a, unsigned b)
{
  uint32_t lo, hi;
  C6X_COUNT(MPYSU4LL);
  lo = ((uint32_t)(c6x_sbyte((uint32_t)a, 0) * (int32_t)c6x_byte(b, 0)) & 0xFFFFu) |
       (((uint32_t)(c6x_sbyte((uint32_t)a, 1) * (int32_t)c6x_byte(b, 1)) & 0xFFFFu) << 16);
  hi = ((uint32_t)(c6x_sbyte((uint32_t)a, 2) * (int32_t)c6x_byte(b, 2)) & 0xFFFFu) |
       (((uint32_t)(c6x_sbyte((uint32_t)a, 3) * (int32_t)c6x_byte(b, 3)) & 0xFFFFu) << 16);
  return (long long)(((uint64_t)hi << 32) | lo);
}
static inline long long _mpy2ll(int a, int b)
{
  uint32_t lo = (uint32_t)(c6x_shalf((uint32_t)a, 0) * c6x_shalf((uint32_t)b, 0));
  uint32_t hi = (uint32_t)(c6x_shalf((uint32_t)a, 1) * c6x_shalf((uint32_t)b, 1));
  C6X_COUNT(MPY2LL);
  return (long long)(((uint64_t)hi << 32) | lo);
}
static inline int _mpy32(int a, int b)
{
  C6X_COUNT(MPY32);
  return c6x_as_int((uint32_t)((uint64_t)((int64_t)a * (int64_t)b) & 0xFFFFFFFFu));
}
static inline long long _mpy32ll(int a, int b) { C6X_COUNT(MPY32LL); return (long long)((int64_t)a * (int64_t)b); }
static inline long long _mpy32u(unsigned a, unsigned b)
{
  C6X_COUNT(MPY32U);
  return (long long)((uint64_t)a * (uint64_t)b); /* products >= 2^63 come back negative, as on TI */
}
static inline int _mpyhl(int a, int b) { C6X_COUNT(MPYHL); return c6x_shalf((uint32_t)a, 1) * c6x_shalf((uint32_t)b, 0); }
static inline int _mpylh(int a, int b) { C6X_COUNT(MPYLH); return c6x_shalf((uint32_t)a, 0) * c6x_shalf((uint32_t)b, 1); }

/* ---- packed add / subtract / compare (.L .S .D) ---- */
static inline int _add2(int a, int b)
{
  C6X_COUNT(ADD2);
  return c6x_as_int((((uint32_t)a + (uint32_t)b) & 0xFFFFu) | ((((uint32_t)a >> 16) + ((uint32_t)b >> 16)) << 16));
}
static inline int _sub2(int a, int b)
{
  C6X_COUNT(SUB2);
  return c6x_as_int((((uint32_t)a - (uint32_t)b) & 0xFFFFu) | ((((uint32_t)a >> 16) - ((uint32_t)b >> 16)) << 16));
}
static inline int _add4(int a, int b)
{
  uint32_t r = 0;
  int k;
  C6X_COUNT(ADD4);
  for (k = 0; k < 4; ++k) r |= ((c6x_byte((uint32_t)a, k) + c6x_byte((uint32_t)b, k)) & 0xFFu) << (8 * k);
  return c6x_as_int(r);
}
static inline int _sub4(int a, int b)
{
  uint32_t r = 0;
  int k;
  C6X_COUNT(SUB4);
  for (k = 0; k < 4; ++k) r |= ((c6x_byte((uint32_t)a, k) - c6x_byte((uint32_t)b, k)) & 0xFFu) << (8 * k);
  return c6x_as_int(r);
}
static inline unsigned _avgu4(unsigned a, unsigned b)
{
  uint32_t r = 0;
  int k;
  C6X_COUNT(AVGU4);
  for (k = 0; k < 4; ++k) r |= ((c6x_byte(a, k) + c6x_byte(b, k) + 1u) >> 1) << (8 * k);
  return r;
}
static inline unsigned _subabs4(unsigned a, unsigned b)
{
  uint32_t r = 0;
  int k;
  C6X_COUNT(SUBABS4);
  for (k = 0; k < 4; ++k) {
    uint32_t x = c6x_byte(a, k), y = c6x_byte(b, k);
    r |= (x > y ? x - y : y - x) << (8 * k);
  }
  return r;
}
static inline unsigned _maxu4(unsigned a, unsigned b)
{
  uint32_t r = 0;
  int k;
  C6X_COUNT(MAXU4);
  for (k = 0; k < 4; ++k) r |= (c6x_byte(a, k) > c6x_byte(b, k) ? c6x_byte(a, k) : c6x_byte(b, k)) << (8 * k);
  return r;
}
static inline unsigned _minu4(unsigned a, unsigned b)
{
  uint32_t r = 0;
  int k;
  C6X_COUNT(MINU4);
  for (k = 0; k < 4; ++k) r |= (c6x_byte(a, k) < c6x_byte(b, k) ? c6x_byte(a, k) : c6x_byte(b, k)) << (8 * k);
  return r;
}
static inline int _max2(int a, int b)
{
  uint32_t r = 0;
  int k;
  C6X_COUNT(MAX2);
  for (k = 0; k < 2; ++k)
    r |= (c6x_shalf((uint32_t)a, k) > c6x_shalf((uint32_t)b, k) ? c6x_half((uint32_t)a, k) : c6x_half((uint32_t)b, k)) << (16 * k);
  return c6x_as_int(r);
}
static inline int _min2(int a, int b)
{
  uint32_t r = 0;
  int k;
  C6X_COUNT(MIN2);
  for (k = 0; k < 2; ++k)
    r |= (c6x_shalf((uint32_t)a, k) < c6x_shalf((uint32_t)b, k) ? c6x_half((uint32_t)a, k) : c6x_half((uint32_t)b, k)) << (16 * k);
  return c6x_as_int(r);
}
static inline unsigned _cmpgtu4(unsigned a, unsigned b)
{
  uint32_t mask = 0;
  int k;
  C6X_COUNT(CMPGTU4);
  for (k = 0; k < 4; ++k) mask |= (c6x_byte(a, k) > c6x_byte(b, k) ? 1u : 0u) << k;
  return mask;
}

/* CMPEQ4 (SPRU732): bit k of the result is 1 when byte k of a equals byte k of b (bits 4..31 zero). */
static inline int _cmpeq4(int a, int b)
{
  uint32_t mask = 0;
  int k;
  C6X_COUNT(CMPEQ4);
  for (k = 0; k < 4; ++k) mask |= (c6x_byte((uint32_t)a, k) == c6x_byte((uint32_t)b, k) ? 1u : 0u) << k;
  return (int)mask;
}

/* ---- shifts, fields, packing ---- */
static inline unsigned _shru2(unsigned a, unsigned count)
{
  unsigned s = count & 31u;
  C6X_COUNT(SHRU2);
  if (s > 15u) return 0u;
  return ((c6x_half(a, 1) >> s) << 16) | (c6x_half(a, 0) >> s);
}
static inline unsigned _extu(unsigned a, unsigned csta, unsigned cstb)
{
  C6X_COUNT(EXTU);
  return (((uint32_t)a << (csta & 31u)) & 0xFFFFFFFFu) >> (cstb & 31u);
}
static inline int _ext(int a, unsigned csta, unsigned cstb)
{
  C6X_COUNT(EXT);
  return c6x_as_int(c6x_arith_shr(((uint32_t)a << (csta & 31u)) & 0xFFFFFFFFu, cstb & 31u));
}
static inline unsigned _pack2(unsigned a, unsigned b) { C6X_COUNT(PACK2); return (c6x_half(a, 0) << 16) | c6x_half(b, 0); }
static inline unsigned _packh2(unsigned a, unsigned b) { C6X_COUNT(PACKH2); return (c6x_half(a, 1) << 16) | c6x_half(b, 1); }
static inline unsigned _packl4(unsigned a, unsigned b)
{
  C6X_COUNT(PACKL4);
  return (c6x_byte(a, 2) << 24) | (c6x_byte(a, 0) << 16) | (c6x_byte(b, 2) << 8) | c6x_byte(b, 0);
}
static inline unsigned _packh4(unsigned a, unsigned b)
{
  C6X_COUNT(PACKH4);
  return (c6x_byte(a, 3) << 24) | (c6x_byte(a, 1) << 16) | (c6x_byte(b, 3) << 8) | c6x_byte(b, 1);
}
static inline unsigned _unpklu4(unsigned a) { C6X_COUNT(UNPKLU4); return (c6x_byte(a, 1) << 16) | c6x_byte(a, 0); }
static inline unsigned _unpkhu4(unsigned a) { C6X_COUNT(UNPKHU4); return (c6x_byte(a, 3) << 16) | c6x_byte(a, 2); }
static inline uint32_t c6x_sat16(int v) { return (uint32_t)(v > 32767 ? 32767 : (v < -32768 ? -32768 : v)) & 0xFFFFu; }
static inline int _spack2(int a, int b) { C6X_COUNT(SPACK2); return c6x_as_int((c6x_sat16(a) << 16) | c6x_sat16(b)); }

/* ---- saturating 32-bit arithmetic (set CSR.SAT when they clip) ---- */
static inline int _sadd(int a, int b)
{
  int64_t r = (int64_t)a + b;
  C6X_COUNT(SADD);
  if (r > INT32_MAX) { c6x_host_csr |= C6X_CSR_SAT; return INT32_MAX; }
  if (r < INT32_MIN) { c6x_host_csr |= C6X_CSR_SAT; return INT32_MIN; }
  return (int)r;
}
static inline int _ssub(int a, int b)
{
  int64_t r = (int64_t)a - b;
  C6X_COUNT(SSUB);
  if (r > INT32_MAX) { c6x_host_csr |= C6X_CSR_SAT; return INT32_MAX; }
  if (r < INT32_MIN) { c6x_host_csr |= C6X_CSR_SAT; return INT32_MIN; }
  return (int)r;
}

/* ---- bit counting ---- */
static inline unsigned c6x_leading_zeros(uint32_t x)
{
  unsigned n = 0;
  if (x == 0) return 32;
  while (!(x & 0x80000000u)) { x <<= 1; ++n; }
  return n;
}
/* Redundant sign bits: 31 for 0 and -1, 0 for 0x40000000 and INT_MIN. */
static inline unsigned _norm(int a)
{
  uint32_t x = (uint32_t)a;
  C6X_COUNT(NORM);
  if (x & 0x80000000u) x = ~x;
  return x == 0 ? 31u : c6x_leading_zeros(x) - 1u;
}
/* Leftmost-bit detection: bits to the left of the first bit of b equal to bit 0 of a (32 if none). */
static inline unsigned _lmbd(unsigned a, unsigned b)
{
  C6X_COUNT(LMBD);
  return c6x_leading_zeros((a & 1u) ? b : ~b);
}
static inline unsigned _xpnd4(unsigned a)
{
  uint32_t r = 0;
  int k;
  C6X_COUNT(XPND4);
  for (k = 0; k < 4; ++k) r |= ((a >> k) & 1u ? 0xFFu : 0u) << (8 * k);
  return r;
}
static inline unsigned _bitc4(unsigned a)
{
  uint32_t r = 0;
  int k;
  C6X_COUNT(BITC4);
  for (k = 0; k < 4; ++k) {
    uint32_t byte = c6x_byte(a, k), n = 0;
    while (byte) { n += byte & 1u; byte >>= 1; }
    r |= n << (8 * k);
  }
  return r;
}

#ifdef __cplusplus
}
#endif

#endif /* __TI_COMPILER_VERSION__, GCC on the C6x, host */
#endif
