/* Constant-velocity propagation, C64x+ intrinsics (bit-exact with propagate_cv_cn.c): the four
 * generator streams (propagate_cv.h) advance side by side, one step each per particle, so the
 * loop's recurrence is one xorshift (6 dependent single-cycle operations), not four; the two
 * velocity draws and the two position draws are each packed into one word, scaled by one _mpy2ll
 * against the packed sigma, rounded with _ext (arithmetic shift), and added with _sadd. */
#include "dsp_kernels/c6x/c6x_intrinsics.h"
#include "dsp_kernels/fmepf/propagate_cv.h"
#include "dsp_kernels/fmepf/fmepf_tables.h"

/* One step of each of two streams; their two table draws packed (hi: the second stream's). */
OMNINAV_ALWAYS_INLINE unsigned gauss_pair(uint32_t *restrict a, uint32_t *restrict b)
{
  uint32_t s = *a, t = *b;
  s ^= s << 13; s ^= s >> 17; s ^= s << 5;
  t ^= t << 13; t ^= t >> 17; t ^= t << 5;
  *a = s;
  *b = t;
  return _pack2((unsigned)fmepf_gauss_icdf_q12[_extu(t, 0, 32 - FMEPF_GAUSS_LUT_BITS)],
                (unsigned)fmepf_gauss_icdf_q12[_extu(s, 0, 32 - FMEPF_GAUSS_LUT_BITS)]);
}

int propagate_cv(int32_t *restrict x, int32_t *restrict y, int32_t *restrict vx, int32_t *restrict vy, int n,
                 int sigma_pos_q8, int sigma_vel_q8, uint32_t *rng_state)
{
  const unsigned sigma_vel = _pack2((unsigned)sigma_vel_q8, (unsigned)sigma_vel_q8);
  const unsigned sigma_pos = _pack2((unsigned)sigma_pos_q8, (unsigned)sigma_pos_q8);
  uint32_t s[PROPAGATE_CV_STREAMS];
  uint32_t s0, s1, s2, s3; /* the streams in registers */
  int i;
  if (n < 1 || sigma_pos_q8 < 0 || sigma_pos_q8 > 32767 || sigma_vel_q8 < 0 || sigma_vel_q8 > 32767) return -1;
  propagate_cv_seed_streams(*rng_state, s);
  s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3];
  for (i = 0; i < n; ++i) {
    const long long dv = _mpy2ll((int)gauss_pair(&s0, &s1), (int)sigma_vel); /* Q20: lo vx, hi vy */
    const long long dp = _mpy2ll((int)gauss_pair(&s2, &s3), (int)sigma_pos);
    const int vxi = _sadd(vx[i], _ext((int)_loll(dv) + 8, 0, 4));
    const int vyi = _sadd(vy[i], _ext((int)_hill(dv) + 8, 0, 4));
    vx[i] = vxi;
    vy[i] = vyi;
    x[i] = _sadd(_sadd(x[i], vxi), _ext((int)_loll(dp) + 8, 0, 4));
    y[i] = _sadd(_sadd(y[i], vyi), _ext((int)_hill(dp) + 8, 0, 4));
  }
  *rng_state = s0;
  return 0;
}
