/* Cycle-model plans of our FMEPF kernels (dsp_kernels/fmepf/ (the .c files), the intrinsic forms): their loops
 * and the operations each iteration executes, read off the source. Intrinsic operations carry the
 * intrinsic's name, so the plan's count of each (per-iteration count x iterations) must equal the
 * kernel's census for the same sizes and data (tests/dsp_kernels/cycle_model_census_test.cpp);
 * plain C operations carry their C64x+ mnemonic (LDHU, STH, ADD, ...).
 *
 * Data-dependent work is an argument: roi_match's model bins and its dense form's column updates (a window column whose leaving
 * and entering pixels fall in different bins), resample_q31's boundary steps. Where the kernel
 * branches on data the compiler is taken to if-convert: the operations issue every iteration and
 * execute (count) only when taken. particle_weights assumes every exponent is inside the table. */
#ifndef OMNINAV_CYCLE_MODEL_FMEPF_PLANS_H
#define OMNINAV_CYCLE_MODEL_FMEPF_PLANS_H

#include "dsp_kernels/cycle_model/c64x_kernel_plan.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Once-per-call scalar helpers (fmepf_scalar.h / .c), plain C with 64-bit arithmetic.
 * fmepf_rsqrt_q30, division-free and inline: its dependent chain read off fmepf_scalar.h - the
 * normalization, 4 steps of CMPLTU + predicated SHL/ADD (8); the seed's index SHRU and the two
 * table loads in parallel (1 + 5); MPY32U b m and SUB (5); the scale SHRU (1): r0 at 20. The
 * residual step: MPY32U r0 n, the low 64 bits of that times r0 (MPY32U and MPY32 in parallel,
 * ADD: 5), 64-bit SUB from 2^60 (2), e / 2^17 to 32 bits (SHRU, SHL, OR: 2), MPY32 by r0 (4),
 * the shift by 44 (1), ADD (1): 19. The candidate test: ADD, MPY32U by n, times r1 + 1 (5),
 * a 64-bit compare with 2^60 (2), ADD (1): 13. 52 cycles. */
#define CM_RSQRT_Q30_CYCLES 52u
/* fmepf_rho_q15 (inline): the rsqrt, then MPY32U acc r, ADDU of the rounding bit, the shift by
 * 39 and the clamp (CMPGTU + predicated MVK): 10. */
#define CM_RHO_Q15_CYCLES (CM_RSQRT_Q30_CYCLES + 10u)
/* fmepf_recip_q63, division-free: its dependent chain read off fmepf_scalar.c - first guess
 * MPY32U + SUB (5); the first Newton step MPY32U, 64-bit negate (2), MPY32U, 64-bit shift to 32
 * (SHRU/SHL/OR, 2) (12); two more steps MPY32U, 64-bit SUB (2), shift (2), MPY32U, shift (2),
 * ADD (15 each); the correction MPY32U, 64-bit SUB (2), compare (CMPGTU/OR, 2), predicated ADD
 * (9): 56, plus the call. */
#define CM_RECIP_Q63_CYCLES (56u + C64X_CALL_OVERHEAD_CYCLES)

/* hist_uv_uyvy(x0, y0, w, h, bin_shift): only x0's parity matters to the loop structure. */
void cm_hist_uv_uyvy_plan(int x0, unsigned w, unsigned h, unsigned bin_shift, c64x_kernel_plan *plan);
/* bhattacharyya_q15(nbins, total > 0). */
void cm_bhattacharyya_q15_plan(unsigned nbins, c64x_kernel_plan *plan);
/* bhattacharyya_q15(nbins, total 0): the dot product acc alone, no fmepf_rho_q15 (roi_match). */
void cm_bhattacharyya_acc_plan(unsigned nbins, c64x_kernel_plan *plan);
/* roi_match over roi_w x roi_h with a win_w x win_h window and a model of `model_bins` non-zero
 * bins: the sparse plan (cm_roi_match.c) when roi_match runs its sparse form
 * (cm_roi_match_is_sparse, the same test as roi_match_sparse_setup), else the dense plan with
 * `dense_updates` column updates executed (at most cm_roi_match_dense_max_updates). */
void cm_roi_match_plan(int roi_x0, unsigned roi_w, unsigned roi_h, unsigned win_w, unsigned win_h, unsigned bin_shift,
                       unsigned model_bins, unsigned long dense_updates, c64x_kernel_plan *plan);
int cm_roi_match_is_sparse(int roi_x0, unsigned roi_w, unsigned win_h, unsigned bin_shift, unsigned model_bins);
void cm_roi_match_dense_plan(int roi_x0, unsigned roi_w, unsigned roi_h, unsigned win_w, unsigned win_h,
                             unsigned bin_shift, unsigned long updates, c64x_kernel_plan *plan);
unsigned long cm_roi_match_dense_max_updates(unsigned roi_w, unsigned roi_h, unsigned win_w, unsigned win_h);
/* particle_weights(n) with a nonzero weight sum and every exponent inside the table. */
void cm_particle_weights_plan(unsigned n, c64x_kernel_plan *plan);
/* resample_q31(n) with `boundary_steps` advances of the cumulative boundary (at most n - 1). */
void cm_resample_q31_plan(unsigned n, unsigned long boundary_steps, c64x_kernel_plan *plan);
/* propagate_cv(n). */
void cm_propagate_cv_plan(unsigned n, c64x_kernel_plan *plan);

#ifdef __cplusplus
}
#endif

#endif
