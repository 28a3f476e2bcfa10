/* FMEPF's cloud moments and 4d distances in integer arithmetic, natural C (particle_moments.h). */
#include "dsp_kernels/measurement/particle_moments.h"

/* floor(v / 2^s) for any int64 v (a right shift of a negative value is implementation-defined in
 * C89); s in 1..62. */
static int64_t floor_shift(int64_t v, int s)
{
  return v >= 0 ? v >> s : -(int64_t)(((uint64_t)(-(v + 1)) >> s) + 1u);
}

/* round(v / 2^s), half up. */
static int64_t round_shift(int64_t v, int s) { return floor_shift(v + ((int64_t)1 << (s - 1)), s); }

static int64_t saturate(int64_t v, int64_t limit) { return v > limit ? limit : v < -limit ? -limit : v; }

/* floor(sqrt(v)), bit by bit (up to 31 steps; cl6x could start from _lmbd). */
static uint32_t isqrt_u64(uint64_t v)
{
  uint64_t root = 0, bit = (uint64_t)1 << 62;
  while (bit > v) bit >>= 2;
  while (bit != 0) {
    if (v >= root + bit) {
      v -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return (uint32_t)root;
}

/* sum w_i v_i / 2^31, rounded: the weighted mean of one plane, Q16.16. */
static int32_t weighted_mean_q16(const int32_t *v_q16, const uint32_t *w_q31, int n)
{
  int64_t sum = 0;
  int i;
  for (i = 0; i < n; ++i) sum += (int64_t)w_q31[i] * v_q16[i]; /* < 2^62 in total, see the header */
  return (int32_t)saturate(round_shift(sum, 31), 2147483647L);
}

/* sqrt(sum w15_i (v_i - mean)^2 / 2^15) in Q8.8. */
static int32_t weighted_std_q8(const int32_t *v_q16, const uint32_t *w_q31, int n, int32_t mean_q16)
{
  const int64_t limit = ((int64_t)1 << 23) - 1;
  uint64_t sum = 0;
  int i;
  for (i = 0; i < n; ++i) {
    const int64_t d_q8 = saturate(round_shift((int64_t)v_q16[i] - mean_q16, 8), limit);
    const uint32_t w15 = (uint32_t)((w_q31[i] + 0x8000u) >> 16); /* w <= 2^31: no wrap */
    sum += (uint64_t)(d_q8 * d_q8) * w15;                        /* < 2^46 * 2^15 */
  }
  return (int32_t)isqrt_u64((sum + 0x4000u) >> 15);
}

int particle_cloud_moments_cn(const int32_t *x_q16, const int32_t *y_q16, const int32_t *vx_q16,
                              const int32_t *vy_q16, const uint32_t *w_q31, int n, particle_moments *out)
{
  int64_t vx, vy;
  uint64_t speed_sq;
  uint32_t speed;
  if (n < 1 || n > PARTICLE_MOMENTS_MAX_N) return -1;
  out->mean_x_q16 = weighted_mean_q16(x_q16, w_q31, n);
  out->mean_y_q16 = weighted_mean_q16(y_q16, w_q31, n);
  out->std_x_q8 = weighted_std_q8(x_q16, w_q31, n, out->mean_x_q16);
  out->std_y_q8 = weighted_std_q8(y_q16, w_q31, n, out->mean_y_q16);
  out->vel_x_q16 = weighted_mean_q16(vx_q16, w_q31, n);
  out->vel_y_q16 = weighted_mean_q16(vy_q16, w_q31, n);
  vx = out->vel_x_q16;
  vy = out->vel_y_q16;
  speed_sq = (uint64_t)(vx * vx) + (uint64_t)(vy * vy); /* each <= 2^62 */
  speed = isqrt_u64(speed_sq);
  out->speed_q16 = speed > 2147483647u ? 2147483647L : (int32_t)speed;
  return 0;
}

int32_t particle_squared_distances_cn(const int32_t *x_q16, const int32_t *y_q16, int n, int32_t mx_q16,
                                      int32_t my_q16, int32_t *d2_q8)
{
  const int64_t limit = ((int64_t)1 << 24) - 1;
  int32_t nearest = PARTICLE_D2_MAX_Q8;
  int i;
  for (i = 0; i < n; ++i) {
    const int64_t dx = saturate((int64_t)x_q16[i] - mx_q16, limit), dy = saturate((int64_t)y_q16[i] - my_q16, limit);
    const int64_t d2 = round_shift(dx * dx + dy * dy, 24); /* Q32 -> Q8, < 2^49 before */
    d2_q8[i] = (int32_t)(d2 < PARTICLE_D2_MAX_Q8 ? d2 : PARTICLE_D2_MAX_Q8);
    if (d2_q8[i] < nearest) nearest = d2_q8[i];
  }
  return nearest;
}
