/* What FMEPF reads of its particle cloud outside the kernels, in integer arithmetic: Step 4a's
 * weighted mean, spread and mean velocity (algo/tracking/fmepf_tracker.cpp, region_of_interest:
 * the ROI is mean +- max(3 std, margin), the margin grows with the speed) and Step 4d's squared
 * distances to the matched centre (reform_around: the reseed gate and distance_weights.h). The
 * float reference is FmepfKernels::cloud_statistics / squared_distances
 * (algo/tracking/fmepf_kernels.hpp); the fixed engine and the firmware both call these, so the
 * two agree bit for bit. On the C64x+ without an FPU the float forms were ~16 and ~6 RTS calls
 * per particle; these are a few 32 x 32 -> 64 multiplies (MPY32, SPRU732) per particle.
 *
 * Formats: positions and velocities Q16.16 pixels (and pixels per frame), int32; weights Q31 (sum
 * 2^31 = 1, up to the rounding of each weight); squared distances UQ23.8 px^2.
 *
 * particle_cloud_moments_cn, for n in 1..PARTICLE_MOMENTS_MAX_N:
 *   mean_q16 = round(sum_i w_i x_i / 2^31)                 (Q47 sum in int64, round half up)
 *   d_i      = x_i - mean, Q8.8 px, round half up, saturated to +-(2^23 - 1) (+-32768 px: beyond
 *              any frame, so it never binds on a tracked cloud)
 *   var_q16  = round(sum_i w15_i d_i^2 / 2^15), w15_i = round(w_i / 2^16) (UQ1.15: the squares
 *              take 46 bits, so the weight takes 15; a weight below 2^-16 drops out of the spread)
 *   std_q8   = floor(sqrt(var_q16))                        (integer square root, error < 1/256 px)
 *   vmean    = as mean_q16, of vx and vy;  speed_q16 = floor(sqrt(vx^2 + vy^2)) saturated to
 *              2^31 - 1 (Q32 square in uint64, exact)
 *   No sum overflows for weights summing to 2^31 (+-n/2 LSB): |w x| < 2^62 in total, w15 d^2 <
 *   2^61. Bound against the float reference on the same cloud: mean and velocity within 2^-16 px
 *   plus the reference's own float rounding (~1e-7 relative), std within 2^-8 px plus the weights'
 *   Q15 rounding (relative 2^-16 / w_min of each term's weight).
 * particle_squared_distances_cn:
 *   d2_i = round(((x_i - mx)^2 + (y_i - my)^2) / 2^24), UQ23.8, with each difference saturated to
 *   +-(2^24 - 1) Q16 (256 px) and d2 saturated to PARTICLE_D2_MAX_Q8 (2^24 - 1, 65536 px^2, so
 *   that the float d2 = d2_q8 / 256 the fixed engine hands distance_weights is exact). Beyond
 *   256 px the 4d likelihood exp(-(d2 - d2_min) / (2 sigma_m^2)) is 0 in Q15 for any sigma_m below
 *   ~60 px (the tuning's is 2 px), so the saturation changes no weight. Returns the smallest d2_i.
 * Natural C only: once per track and frame over <= 128 particles (it is not a frame loop). */
#ifndef OMNINAV_PARTICLE_MOMENTS_H
#define OMNINAV_PARTICLE_MOMENTS_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PARTICLE_MOMENTS_MAX_N 1024
#define PARTICLE_D2_MAX_Q8 16777215L

typedef struct particle_moments {
  int32_t mean_x_q16, mean_y_q16;   /* weighted mean, Q16.16 px */
  int32_t std_x_q8, std_y_q8;       /* weighted standard deviation per axis, Q8.8 px, >= 0 */
  int32_t vel_x_q16, vel_y_q16;     /* weighted mean velocity, Q16.16 px per frame */
  int32_t speed_q16;                /* |mean velocity|, Q16.16 px per frame */
} particle_moments;

/* Returns 0, or -1 (out untouched) for n out of range. */
int particle_cloud_moments_cn(const int32_t *x_q16, const int32_t *y_q16, const int32_t *vx_q16,
                              const int32_t *vy_q16, const uint32_t *w_q31, int n, particle_moments *out);

/* d2_q8[i] for n >= 1 particles to (mx_q16, my_q16); returns the smallest (PARTICLE_D2_MAX_Q8 for
 * n < 1). */
int32_t particle_squared_distances_cn(const int32_t *x_q16, const int32_t *y_q16, int n, int32_t mx_q16,
                                      int32_t my_q16, int32_t *d2_q8);

#ifdef __cplusplus
}
#endif

#endif
