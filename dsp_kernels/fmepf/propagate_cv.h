/* Constant-velocity propagation with Gaussian noise (paper Step 2), as the float reference
 * (algo/tracking/fmepf_kernels.hpp, propagate_cv), in place, per particle i:
 *   vx += sigma_vel * g0;  vy += sigma_vel * g1;  x += vx + sigma_pos * g2;  y += vy + sigma_pos * g3
 * (the position takes the updated velocity). The four standard normal draws g0..g3 of a particle
 * come from four streams of a 32-bit xorshift (Marsaglia 2003: x ^= x << 13; x ^= x >> 17;
 * x ^= x << 5), draw k from stream k, each stream one step per particle; a step's top 10 bits
 * index fmepf_gauss_icdf_q12 (the inverse normal CDF at 1024 equiprobable midpoints).
 *   stream 0    *rng_state itself (0 replaced, below)
 *   streams 1-3 seeded at each call from stream 0's state by murmur3's 32-bit finalizer of
 *               state + k * 0x9E3779B9 (propagate_cv_seed_streams; 0 replaced likewise)
 *   on return   *rng_state = stream 0 advanced n steps: across calls the state walks stream 0's
 *               orbit (period 2^32 - 1), never a shorter cycle
 * Why four streams: with one, each particle's four draws were one chain of 4 x 6 dependent
 * single-cycle operations, the loop's recurrence (24 cycles a particle against a resource bound
 * of 10, dsp_kernels/PLANS.md); four independent streams make it 6. The draws differ from the
 * single stream's (vectors regenerated); fixed engine and firmware share this kernel.
 *
 * Inputs
 *   x, y, vx, vy   n int32 each, in/out, Q16.16 pixels and pixels per frame; 4-byte aligned
 *   n              >= 1
 *   sigma_pos_q8, sigma_vel_q8   UQ8.8 pixels (0..32767, i.e. < 128 px)
 *   rng_state      in/out generator state (stream 0), non-zero (0 is replaced by 0x6D2B79F5 so
 *                  the stream never sticks at 0)
 * Arithmetic: noise = round(g_q12 * sigma_q8 / 2^4) in Q16 (|g_q12 * sigma_q8| < 2^29, exact in
 *   int32; rounding half up by + 8 then an arithmetic shift); every addition saturates to the
 *   int32 range (+-32768 px), the intrinsic form by _sadd.
 * Bound against the float reference fed the exact inverse-CDF values of the same draws: per step
 *   |dvx| <= sigma_vel * 2^-13 + 2^-17 px (table rounding, noise rounding) and
 *   |dx| <= |dvx| + sigma_pos * 2^-13 + 2^-17 px, plus the float's own rounding.
 * Returns 0, or -1 (nothing changed) for n < 1 or a sigma out of range. */
#ifndef OMNINAV_PROPAGATE_CV_H
#define OMNINAV_PROPAGATE_CV_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PROPAGATE_CV_ZERO_STATE_REPLACEMENT 0x6D2B79F5u
#define PROPAGATE_CV_STREAMS 4

int propagate_cv_cn(int32_t *x, int32_t *y, int32_t *vx, int32_t *vy, int n, int sigma_pos_q8, int sigma_vel_q8,
                    uint32_t *rng_state);
int propagate_cv(int32_t *x, int32_t *y, int32_t *vx, int32_t *vy, int n, int sigma_pos_q8, int sigma_vel_q8,
                 uint32_t *rng_state);

/* One step of the xorshift the kernels use (exposed for the float reference and the tests). */
uint32_t propagate_cv_xorshift32(uint32_t state);
/* The four streams' states at the start of a call from *rng_state's value (both forms call it). */
void propagate_cv_seed_streams(uint32_t state, uint32_t streams[PROPAGATE_CV_STREAMS]);
/* The table indices of the 4n draws a call with n >= 1 particles makes, in the kernels' order
 * (particle i: index[4i + k] from stream k, k = 0..3 for vx, vy, x, y), advancing *rng_state as
 * the kernels do: what a float replay of the same noise needs (host_ref/vectors, the tests). */
void propagate_cv_draws(uint32_t *rng_state, int n, uint16_t *index);

#ifdef __cplusplus
}
#endif

#endif
