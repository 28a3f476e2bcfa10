#include "firmware/app/fw_mathf.h"

#define FW_PI_F 3.14159265f
#define FW_PI_2_F 1.57079633f
#define FW_2_PI_F 0.636619772f /* 2 / pi */
/* pi/2 = PIO2_HI + PIO2_LO: HI = 201/128 has 8 significant bits, so q * HI is exact for |q| < 2^16
 * and a - q * HI exact (Sterbenz) for the q nearest a / (pi/2); LO = pi/2 - HI to float. */
#define PIO2_HI 1.5703125f
#define PIO2_LO 4.83826794e-4f

/* atan(t) ~ t * P(t^2) on [0, 1]: P's coefficients by a Remez exchange on the absolute error of
 * t P(t^2) - atan(t) (equioscillating at 3.8e-8), then rounded to float. */
#define ATAN_C0 9.999993443e-01f
#define ATAN_C1 -3.332985938e-01f
#define ATAN_C2 1.994656622e-01f
#define ATAN_C3 -1.390862912e-01f
#define ATAN_C4 9.642197192e-02f
#define ATAN_C5 -5.591232702e-02f
#define ATAN_C6 2.186295949e-02f
#define ATAN_C7 -4.054567311e-03f

/* Operations (FW_ATAN2F_OPS): 4 compares, s, 7 + 7 Horner, t p, 2 octant folds = 22; the division. */
float fw_atan2f(float y, float x) {
  const int y_negative = y < 0.0f, x_negative = x < 0.0f;
  const float ay = y_negative ? -y : y, ax = x_negative ? -x : x; /* sign flips: no RTS call */
  const int steep = ay > ax;
  const float t = steep ? ax / ay : ay / ax; /* in [0, 1] */
  float s, p, a;
  if (t != t) return (y != y || x != x) ? x + y : 0.0f; /* NaN in, or 0 / 0 (inf / inf: not used) */
  s = t * t;
  p = ((((((ATAN_C7 * s + ATAN_C6) * s + ATAN_C5) * s + ATAN_C4) * s + ATAN_C3) * s + ATAN_C2) * s + ATAN_C1) * s +
      ATAN_C0;
  a = t * p;
  if (steep) a = FW_PI_2_F - a;
  if (x_negative) a = FW_PI_F - a;
  return y_negative ? -a : a;
}

/* Operations (FW_SINCOSF_OPS): the quotient 1 + compare 1 + rounding add 1 + 2 conversions, the
 * reduction 4, r^2 1, the sine 9, the cosine 8 = 27. */
void fw_sincosf(float a, float *s, float *c) {
  const float quotient = a * FW_2_PI_F;
  const int q = (int)(quotient + (quotient < 0.0f ? -0.5f : 0.5f)); /* nearest, halves away */
  const float qf = (float)q;
  const float r = (a - qf * PIO2_HI) - qf * PIO2_LO; /* in [-pi/4, pi/4] to a few 1e-8 */
  const float r2 = r * r;
  /* r - r^3/3! + r^5/5! - r^7/7! + r^9/9!, 1 - r^2/2! + ... + r^8/8!, nested */
  const float sr = r + r * r2 * (-1.0f / 6.0f + r2 * (1.0f / 120.0f + r2 * (-1.0f / 5040.0f + r2 * (1.0f / 362880.0f))));
  const float cr = 1.0f + r2 * (-0.5f + r2 * (1.0f / 24.0f + r2 * (-1.0f / 720.0f + r2 * (1.0f / 40320.0f))));
  switch ((unsigned)q & 3u) { /* a = q pi/2 + r */
    case 0: *s = sr; *c = cr; break;
    case 1: *s = cr; *c = -sr; break;
    case 2: *s = -sr; *c = -cr; break;
    default: *s = -cr; *c = sr; break;
  }
}
