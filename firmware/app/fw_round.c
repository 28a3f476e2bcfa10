#include "firmware/app/fw_round.h"

#include <string.h>

#define MANTISSA_BITS 52
#define EXPONENT_BIAS 1023
#define SATURATION (((int64_t)1) << 62)

int64_t fw_floor_half(int64_t a) { return a >= 0 ? a / 2 : -((-a + 1) / 2); }

int64_t fw_floor_pow2(double v, int shift, int *finite) {
  uint64_t bits, mantissa, whole;
  int exponent, negative, e;
  memcpy(&bits, &v, sizeof bits);
  negative = (int)(bits >> 63);
  exponent = (int)((bits >> MANTISSA_BITS) & 0x7FF);
  *finite = exponent != 0x7FF;
  if (!*finite) return 0;
  if (exponent == 0) /* zero or subnormal: |v * 2^shift| < 1 */
    return negative && (bits << 1) != 0 ? -1 : 0;
  mantissa = (bits & ((((uint64_t)1) << MANTISSA_BITS) - 1)) | (((uint64_t)1) << MANTISSA_BITS);
  e = exponent - EXPONENT_BIAS - MANTISSA_BITS + shift; /* |v| * 2^shift = mantissa * 2^e */
  if (e >= 0) {
    if (e > 9) return negative ? -SATURATION : SATURATION; /* mantissa < 2^53 */
    return negative ? -(int64_t)(mantissa << e) : (int64_t)(mantissa << e);
  }
  if (e < -MANTISSA_BITS) return negative ? -1 : 0; /* 0 < |v| * 2^shift < 1 */
  whole = mantissa >> -e;
  if (!negative) return (int64_t)whole;
  return -(int64_t)whole - ((mantissa & ((((uint64_t)1) << -e) - 1)) != 0); /* a fraction rounds down */
}

int64_t fw_round_pow2(double v, int shift, int64_t lo, int64_t hi) {
  int finite;
  /* floor(x + 1/2) = floor((floor(2x) + 1) / 2) */
  int64_t r = fw_floor_half(fw_floor_pow2(v, shift + 1, &finite) + 1);
  if (!finite) r = 0;
  return r < lo ? lo : r > hi ? hi : r;
}

int64_t fw_round_pow2f(float v, int shift, int64_t lo, int64_t hi) {
  uint32_t word;
  uint64_t bits;
  uint32_t exponent;
  double d;
  memcpy(&word, &v, sizeof word);
  exponent = (word >> 23) & 0xFFu;
  bits = (uint64_t)(word >> 31) << 63;
  if (exponent == 0xFFu)
    bits |= ((uint64_t)0x7FF << MANTISSA_BITS) | ((uint64_t)(word & 0x7FFFFFu) << 29); /* inf, NaN */
  else if (exponent != 0)
    bits |= ((uint64_t)(exponent + (EXPONENT_BIAS - 127)) << MANTISSA_BITS) | ((uint64_t)(word & 0x7FFFFFu) << 29);
  memcpy(&d, &bits, sizeof d);
  return fw_round_pow2(d, shift, lo, hi);
}

long fw_round_half_away(double v) {
  int finite;
  const int64_t limit = 2147483647L;
  (void)fw_floor_pow2(v, 0, &finite);
  if (!finite) return 0;
  return v >= 0.0 ? (long)fw_round_pow2(v, 0, 0, limit) : -(long)fw_round_pow2(-v, 0, 0, limit);
}

float fw_float_of_fixed(int64_t q, int bits) {
  const int negative = q < 0;
  uint64_t m = negative ? (uint64_t)(-(q + 1)) + 1u : (uint64_t)q;
  uint32_t word;
  float f;
  int top = 0;
  if (m == 0) return 0.0f;
  while (top < 63 && (m >> (top + 1)) != 0) ++top; /* the leading one (cl6x: _lmbd) */
  if (top > 23) { /* keep 24 significant bits, round to nearest, ties to even */
    const int shift = top - 23;
    const uint64_t rest = m & ((((uint64_t)1) << shift) - 1), half = ((uint64_t)1) << (shift - 1);
    m >>= shift;
    if (rest > half || (rest == half && (m & 1u))) ++m;
    if (m >> 24) { /* rounded up to the next power of two */
      m >>= 1;
      ++top;
    }
  } else {
    m <<= 23 - top;
  }
  word = ((uint32_t)negative << 31) | ((uint32_t)(top - bits + 127) << 23) | ((uint32_t)m & 0x7FFFFFu);
  memcpy(&f, &word, sizeof f);
  return f;
}
