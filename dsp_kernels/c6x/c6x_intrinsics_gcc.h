/* C64x+ intrinsics for GCC targeting the C6x (tic6x-elf-gcc -march=c64x+): the GCC branch of
 * c6x_intrinsics.h, included from there only (__TMS320C6X__ && __GNUC__, not TI's compiler).
 *
 * Each intrinsic becomes the C64x+ instruction TI's compiler maps it to (c6x_census.h names it),
 * reached in the first of three ways that GCC 12 offers for it:
 *   1. one of GCC's own C6X builtins (__builtin_c6x_sadd, _ssub, _add2, _sub2, _add4, _sub4, _avgu4):
 *      the scheduler knows the instruction, its unit and latency;
 *   2. plain C for which GCC's c6x machine description has the exact pattern (MPY32, MPY32U, MPYHL,
 *      MPYLH, NORM, loads/stores, register pairs) - checked in the objdump of every kernel
 *      (docs/c6x_gcc_toolchain.md);
 *   3. inline assembly of the instruction. GCC's C6X scheduler issues an asm statement in an execute
 *      packet of its own, after every delay slot in flight has finished, and assumes it takes one
 *      cycle; so each asm below ends with NOPs covering its own delay slots (SPRU732's instruction
 *      types: single-cycle 0, two-cycle 1, four-cycle 3). All operands are A-side registers
 *      (constraint "a"), so the unit is always side 1 and no cross path (x) is needed.
 * Semantics are SPRU732's, the same ones the host emulation in c6x_intrinsics.h implements; the asm
 * operand order is TI's assembly syntax (src1, src2, dst; SHRU2 takes src2 first, the count second).
 * CSR.SAT: the hardware sets it for SADD / SSUB (the host models only that bit).
 */
#ifndef OMNINAV_C6X_INTRINSICS_GCC_H
#define OMNINAV_C6X_INTRINSICS_GCC_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef unsigned char c6x_gcc_uv4qi __attribute__((vector_size(4)));
typedef short c6x_gcc_v2hi __attribute__((vector_size(4)));

#define C6X_GCC_INLINE static inline __attribute__((always_inline))

/* ---- loads and stores: GCC emits LDHU/LDW/LDDW for the aligned forms and LDNW/LDNDW for the
 * aligned(1) ones (its movmisalign patterns) ---- */
typedef uint16_t __attribute__((may_alias)) c6x_u16_lvalue;
typedef uint32_t __attribute__((may_alias)) c6x_u32_lvalue;
typedef long long __attribute__((may_alias)) c6x_s64_lvalue;
typedef uint32_t __attribute__((may_alias, aligned(1))) c6x_u32_unaligned_lvalue;
typedef long long __attribute__((may_alias, aligned(1))) c6x_s64_unaligned_lvalue;

#define _amem2(p) (*(c6x_u16_lvalue *)(void *)(p))
#define _amem2_const(p) (*(const c6x_u16_lvalue *)(const void *)(p))
#define _amem4(p) (*(c6x_u32_lvalue *)(void *)(p))
#define _amem4_const(p) (*(const c6x_u32_lvalue *)(const void *)(p))
#define _amem8(p) (*(c6x_s64_lvalue *)(void *)(p))
#define _amem8_const(p) (*(const c6x_s64_lvalue *)(const void *)(p))
#define _mem4(p) (*(c6x_u32_unaligned_lvalue *)(void *)(p))
#define _mem4_const(p) (*(const c6x_u32_unaligned_lvalue *)(const void *)(p))
#define _mem8(p) (*(c6x_s64_unaligned_lvalue *)(void *)(p))
#define _mem8_const(p) (*(const c6x_s64_unaligned_lvalue *)(const void *)(p))

/* ---- register pairs (no instruction: the halves of an odd:even pair) ---- */
C6X_GCC_INLINE unsigned _hill(long long x) { return (unsigned)((unsigned long long)x >> 32); }
C6X_GCC_INLINE unsigned _loll(long long x) { return (unsigned)(unsigned long long)x; }
C6X_GCC_INLINE long long _itoll(unsigned hi, unsigned lo)
{
  return (long long)(((unsigned long long)hi << 32) | lo);
}
C6X_GCC_INLINE unsigned _hi(double x) { unsigned long long b; __builtin_memcpy(&b, &x, sizeof b); return (unsigned)(b >> 32); }
C6X_GCC_INLINE unsigned _lo(double x) { unsigned long long b; __builtin_memcpy(&b, &x, sizeof b); return (unsigned)b; }

/* ---- the asm forms: one instruction on side 1, then NOPs for its delay slots ---- */
#define C6X_GCC_DELAY_0 ""
#define C6X_GCC_DELAY_1 "\n\tnop 1"
#define C6X_GCC_DELAY_3 "\n\tnop 3"
#define C6X_GCC_ASM2(insn, unit, delay, dst, src1, src2) \
  __asm__(insn " ." unit "1 %1, %2, %0" C6X_GCC_DELAY_##delay : "=a"(dst) : "a"(src1), "a"(src2))
#define C6X_GCC_ASM1(insn, unit, delay, dst, src2) \
  __asm__(insn " ." unit "1 %1, %0" C6X_GCC_DELAY_##delay : "=a"(dst) : "a"(src2))

/* ---- dot products and multiplies (.M unit) ---- */
C6X_GCC_INLINE unsigned _dotpu4(unsigned a, unsigned b) { unsigned r; C6X_GCC_ASM2("dotpu4", "m", 3, r, a, b); return r; }
C6X_GCC_INLINE int _dotpsu4(int a, unsigned b) { int r; C6X_GCC_ASM2("dotpsu4", "m", 3, r, a, b); return r; }
C6X_GCC_INLINE int _dotp2(int a, int b) { int r; C6X_GCC_ASM2("dotp2", "m", 3, r, a, b); return r; }
C6X_GCC_INLINE long long _mpyu4ll(unsigned a, unsigned b) { long long r; C6X_GCC_ASM2("mpyu4", "m", 3, r, a, b); return r; }
C6X_GCC_INLINE long long _mpysu4ll(int a, unsigned b) { long long r; C6X_GCC_ASM2("mpysu4", "m", 3, r, a, b); return r; }
/* MPY2 by asm: GCC 12.2's __builtin_c6x_mpy2 stops the compiler (internal compiler error in
 * c6x_expand_builtin, c6x.cc:6649, when its result is used as a long long). */
C6X_GCC_INLINE long long _mpy2ll(int a, int b) { long long r; C6X_GCC_ASM2("mpy2", "m", 3, r, a, b); return r; }
/* MPY32 (low 32 bits; unsigned arithmetic so the wrap is defined in C), MPY32 64-bit, MPY32U. */
C6X_GCC_INLINE int _mpy32(int a, int b) { return (int)((unsigned)a * (unsigned)b); }
C6X_GCC_INLINE long long _mpy32ll(int a, int b) { return (long long)a * b; }
C6X_GCC_INLINE long long _mpy32u(unsigned a, unsigned b) { return (long long)((unsigned long long)a * b); }
/* MPYHL / MPYLH: signed 16 x 16 of one operand's high half and the other's low half. */
C6X_GCC_INLINE int _mpyhl(int a, int b) { return (int)(short)((unsigned)a >> 16) * (int)(short)b; }
C6X_GCC_INLINE int _mpylh(int a, int b) { return (int)(short)a * (int)(short)((unsigned)b >> 16); }

/* ---- packed add / subtract / compare ---- */
C6X_GCC_INLINE int _add2(int a, int b) { return (int)__builtin_c6x_add2((c6x_gcc_v2hi)a, (c6x_gcc_v2hi)b); }
C6X_GCC_INLINE int _sub2(int a, int b) { return (int)__builtin_c6x_sub2((c6x_gcc_v2hi)a, (c6x_gcc_v2hi)b); }
C6X_GCC_INLINE int _add4(int a, int b) { return (int)__builtin_c6x_add4((c6x_gcc_uv4qi)a, (c6x_gcc_uv4qi)b); }
C6X_GCC_INLINE int _sub4(int a, int b) { return (int)__builtin_c6x_sub4((c6x_gcc_uv4qi)a, (c6x_gcc_uv4qi)b); }
C6X_GCC_INLINE unsigned _avgu4(unsigned a, unsigned b)
{
  return (unsigned)__builtin_c6x_avgu4((c6x_gcc_uv4qi)a, (c6x_gcc_uv4qi)b);
}
C6X_GCC_INLINE unsigned _subabs4(unsigned a, unsigned b) { unsigned r; C6X_GCC_ASM2("subabs4", "l", 0, r, a, b); return r; }
C6X_GCC_INLINE unsigned _maxu4(unsigned a, unsigned b) { unsigned r; C6X_GCC_ASM2("maxu4", "l", 0, r, a, b); return r; }
C6X_GCC_INLINE unsigned _minu4(unsigned a, unsigned b) { unsigned r; C6X_GCC_ASM2("minu4", "l", 0, r, a, b); return r; }
C6X_GCC_INLINE int _max2(int a, int b) { int r; C6X_GCC_ASM2("max2", "l", 0, r, a, b); return r; }
C6X_GCC_INLINE int _min2(int a, int b) { int r; C6X_GCC_ASM2("min2", "l", 0, r, a, b); return r; }
C6X_GCC_INLINE unsigned _cmpgtu4(unsigned a, unsigned b) { unsigned r; C6X_GCC_ASM2("cmpgtu4", "s", 0, r, a, b); return r; }
C6X_GCC_INLINE int _cmpeq4(int a, int b) { int r; C6X_GCC_ASM2("cmpeq4", "s", 0, r, a, b); return r; }

/* ---- shifts, fields, packing ---- */
C6X_GCC_INLINE unsigned _shru2(unsigned a, unsigned count) { unsigned r; C6X_GCC_ASM2("shru2", "s", 0, r, a, count); return r; }
/* EXTU / EXT in their register form (SPRU732: csta in bits 9..5 of src1, cstb in bits 4..0): GCC
 * turns the plain C shift pair into other instructions, and the constant form needs constants the
 * asm cannot demand without failing at -O0. */
C6X_GCC_INLINE unsigned _extu(unsigned a, unsigned csta, unsigned cstb)
{
  unsigned r, ctl = ((csta & 31u) << 5) | (cstb & 31u);
  C6X_GCC_ASM2("extu", "s", 0, r, a, ctl);
  return r;
}
C6X_GCC_INLINE int _ext(int a, unsigned csta, unsigned cstb)
{
  int r;
  unsigned ctl = ((csta & 31u) << 5) | (cstb & 31u);
  C6X_GCC_ASM2("ext", "s", 0, r, a, ctl);
  return r;
}
C6X_GCC_INLINE unsigned _pack2(unsigned a, unsigned b) { unsigned r; C6X_GCC_ASM2("pack2", "l", 0, r, a, b); return r; }
C6X_GCC_INLINE unsigned _packh2(unsigned a, unsigned b) { unsigned r; C6X_GCC_ASM2("packh2", "l", 0, r, a, b); return r; }
C6X_GCC_INLINE unsigned _packl4(unsigned a, unsigned b) { unsigned r; C6X_GCC_ASM2("packl4", "l", 0, r, a, b); return r; }
C6X_GCC_INLINE unsigned _packh4(unsigned a, unsigned b) { unsigned r; C6X_GCC_ASM2("packh4", "l", 0, r, a, b); return r; }
C6X_GCC_INLINE unsigned _unpklu4(unsigned a) { unsigned r; C6X_GCC_ASM1("unpklu4", "l", 0, r, a); return r; }
C6X_GCC_INLINE unsigned _unpkhu4(unsigned a) { unsigned r; C6X_GCC_ASM1("unpkhu4", "l", 0, r, a); return r; }
C6X_GCC_INLINE int _spack2(int a, int b) { int r; C6X_GCC_ASM2("spack2", "s", 0, r, a, b); return r; }

/* ---- saturating 32-bit arithmetic (SADD / SSUB set CSR.SAT when they clip) ---- */
C6X_GCC_INLINE int _sadd(int a, int b) { return __builtin_c6x_sadd(a, b); }
C6X_GCC_INLINE int _ssub(int a, int b) { return __builtin_c6x_ssub(a, b); }

/* ---- bit counting ---- */
/* NORM: GCC's clrsb pattern is NORM (31 for 0 and -1, as SPRU732 defines). */
C6X_GCC_INLINE unsigned _norm(int a) { return (unsigned)__builtin_clrsb(a); }
C6X_GCC_INLINE unsigned _lmbd(unsigned a, unsigned b) { unsigned r; C6X_GCC_ASM2("lmbd", "l", 0, r, a, b); return r; }
C6X_GCC_INLINE unsigned _xpnd4(unsigned a) { unsigned r; C6X_GCC_ASM1("xpnd4", "m", 1, r, a); return r; }
C6X_GCC_INLINE unsigned _bitc4(unsigned a) { unsigned r; C6X_GCC_ASM1("bitc4", "m", 1, r, a); return r; }

#ifdef __cplusplus
}
#endif

#endif
