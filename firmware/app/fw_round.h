/* Rounding and scaling by powers of two in integer arithmetic, for the firmware's float <-> fixed
 * conversions. The C64x+ has no FPU: floor() is a call into TI's RTS in emulated double (two
 * double operations and a call, SPRU187 sec. 7.6 lists the RTS), and it was the largest single
 * cost of a steady frame (~4500 calls). Every scale the firmware converts with (Q8, Q12, Q15, Q16,
 * Q31) is a power of two, so v * 2^shift is exact in binary64 and its floor can be read off the
 * IEEE-754 bits with integer shifts and masks: the results are bit for bit those of
 * floor(v * 2^shift + 0.5) in double (the fixed engine's conversions,
 * host_ref/fixed_engine/fixed_fmepf_kernels.cpp), for every finite v with |v * 2^shift| < 2^52. */
#ifndef OMNINAV_FIRMWARE_FW_ROUND_H
#define OMNINAV_FIRMWARE_FW_ROUND_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* floor(v * 2^shift) for finite v, saturated to +-2^62; *finite = 0 (and 0 returned) for NaN and
 * infinities. shift in [-60, 60]. */
int64_t fw_floor_pow2(double v, int shift, int *finite);

/* floor(v * 2^shift + 0.5) (round half up) clamped to [lo, hi]; NaN and infinities give 0 before
 * the clamp, as the fixed engine's to_fixed does. */
int64_t fw_round_pow2(double v, int shift, int64_t lo, int64_t hi);

/* fw_round_pow2 of a float, widened to double by its bits (sign, exponent + 896, mantissa << 29;
 * a subnormal float, |v| < 2^-126, as 0): a few integer operations where (double)v would be an
 * RTS conversion call on the C64x+. The same result as fw_round_pow2((double)v, ...) for every
 * float with |v * 2^shift| >= 1/2 or v zero or normal. */
int64_t fw_round_pow2f(float v, int shift, int64_t lo, int64_t hi);

/* q * 2^-bits as the nearest float (ties to even): (float)q * 2^-bits, as the fixed engine's
 * (float)(q / 2^bits) in double, in integer shifts (no RTS conversion or multiply). |q| < 2^63,
 * bits such that the result is a normal float (the firmware's: Q8..Q31 of pixels and weights). */
float fw_float_of_fixed(int64_t q, int bits);

/* round(v) half away from zero (std::round), saturated to a long. */
long fw_round_half_away(double v);

/* floor(a / 2) for any integer a (the shift of a negative value is implementation-defined in C89). */
int64_t fw_floor_half(int64_t a);

#ifdef __cplusplus
}
#endif

#endif
