/* Constant-velocity propagation, natural C: the specification of propagate_cv.c. */
#include "dsp_kernels/fmepf/propagate_cv.h"

#include "dsp_kernels/fmepf/fmepf_tables.h"

uint32_t propagate_cv_xorshift32(uint32_t state)
{
  state ^= state << 13;
  state ^= state >> 17;
  state ^= state << 5;
  return state;
}

/* Stream k's seed from stream 0's state: murmur3's 32-bit finalizer (two multiplies, three
 * xor-shifts) of state + k * 0x9E3779B9. Nonlinear on purpose: xorshift32 is linear over GF(2),
 * so streams from seeds that differ by a fixed XOR would differ by a fixed pattern forever. */
static uint32_t stream_seed(uint32_t state, int k)
{
  uint32_t h = state + (uint32_t)k * 0x9E3779B9u;
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return h ? h : PROPAGATE_CV_ZERO_STATE_REPLACEMENT;
}

void propagate_cv_seed_streams(uint32_t state, uint32_t streams[PROPAGATE_CV_STREAMS])
{
  int k;
  streams[0] = state ? state : PROPAGATE_CV_ZERO_STATE_REPLACEMENT;
  for (k = 1; k < PROPAGATE_CV_STREAMS; ++k) streams[k] = stream_seed(streams[0], k);
}

static int32_t saturate32(int64_t v)
{
  return v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : (int32_t)v);
}

/* round(g * sigma / 16): floor((g * sigma + 8) / 16) written without relying on >> of negatives */
static int32_t noise_q16(uint32_t *stream, int sigma_q8)
{
  int32_t scaled;
  *stream = propagate_cv_xorshift32(*stream);
  scaled = fmepf_gauss_icdf_q12[*stream >> (32 - FMEPF_GAUSS_LUT_BITS)] * sigma_q8 + 8;
  return scaled >= 0 ? scaled / 16 : -((-scaled + 15) / 16);
}

int propagate_cv_cn(int32_t *x, int32_t *y, int32_t *vx, int32_t *vy, int n, int sigma_pos_q8, int sigma_vel_q8,
                    uint32_t *rng_state)
{
  uint32_t s[PROPAGATE_CV_STREAMS];
  int i;
  if (n < 1 || sigma_pos_q8 < 0 || sigma_pos_q8 > 32767 || sigma_vel_q8 < 0 || sigma_vel_q8 > 32767) return -1;
  propagate_cv_seed_streams(*rng_state, s);
  for (i = 0; i < n; ++i) {
    const int32_t nvx = noise_q16(&s[0], sigma_vel_q8);
    const int32_t nvy = noise_q16(&s[1], sigma_vel_q8);
    const int32_t nx = noise_q16(&s[2], sigma_pos_q8);
    const int32_t ny = noise_q16(&s[3], sigma_pos_q8);
    vx[i] = saturate32((int64_t)vx[i] + nvx);
    vy[i] = saturate32((int64_t)vy[i] + nvy);
    x[i] = saturate32((int64_t)saturate32((int64_t)x[i] + vx[i]) + nx);
    y[i] = saturate32((int64_t)saturate32((int64_t)y[i] + vy[i]) + ny);
  }
  *rng_state = s[0];
  return 0;
}

void propagate_cv_draws(uint32_t *rng_state, int n, uint16_t *index)
{
  uint32_t s[PROPAGATE_CV_STREAMS];
  int i, k;
  propagate_cv_seed_streams(*rng_state, s);
  for (i = 0; i < n; ++i)
    for (k = 0; k < PROPAGATE_CV_STREAMS; ++k) {
      s[k] = propagate_cv_xorshift32(s[k]);
      index[PROPAGATE_CV_STREAMS * i + k] = (uint16_t)(s[k] >> (32 - FMEPF_GAUSS_LUT_BITS));
    }
  if (n >= 1) *rng_state = s[0];
}
