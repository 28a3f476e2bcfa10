/* Single-precision atan2, sine and cosine for the localizer (fw_ml.c) in plain float arithmetic.
 *
 * Why: the C64x+ has no FPU. TI's RTS does sin, cos and atan2 in emulated double (~1800 cycles a
 * call in systemc_model, rts_trig_cycles, with the double code around it); here each float add,
 * multiply or compare is one RTS float call (rts_float_op_cycles) and the one division a divide
 * (rts_divf_cycles), so a call costs its operation count (FW_ATAN2F_OPS, FW_SINCOSF_OPS below,
 * which systemc_model charges through the localizer's work mark).
 *
 * Accuracy (measured by tests/host_ref/firmware_mathf_test.cpp against libm's double functions;
 * measured 1.72e-7, 2.99e-7 and 1.05e-7, the test's bounds a little above): fw_atan2f within
 * 1.9e-7 rad for x > 0 (|result| < pi/2: the off-axis angles) and 3.2e-7 everywhere (past pi/2
 * the result's own float spacing is 2.4e-7); fw_sincosf within 1.5e-7 for |a| <= 8. The float
 * unit roundoff is 6e-8, so these are a few roundings of the results; what that means for the
 * pose is in fw_ml.h. */
#ifndef OMNINAV_FIRMWARE_FW_MATHF_H
#define OMNINAV_FIRMWARE_FW_MATHF_H

#ifdef __cplusplus
extern "C" {
#endif

/* atan2(y, x) in (-pi, pi]: the ratio of the smaller to the larger magnitude (one division), a
 * degree-15 odd polynomial in it on [0, 1] (a minimax fit of atan, absolute error 3.8e-8 before
 * float rounding), then the octant folded back. atan2(0, 0) is 0; NaN in gives NaN. */
float fw_atan2f(float y, float x);

/* sin(a) and cos(a): a reduced to [-pi/4, pi/4] by the nearest multiple of pi/2 (pi/2 in two parts,
 * Cody and Waite, so q * pi/2 is exact for |q| <= 255), then Taylor polynomials to a^9 (sine,
 * remainder below (pi/4)^11 / 11! = 1.8e-9) and a^8 (cosine, below (pi/4)^10 / 10! = 2.5e-8).
 * Meant for |a| <= 100 (the localizer's headings are wrapped to one turn, off-axis angles < pi). */
void fw_sincosf(float a, float *s, float *c);

/* Float operations (RTS calls: adds, multiplies, compares, conversions) of one call on its longest
 * path, besides the division counted apart; systemc_model charges these (dm6437_params.hpp). */
#define FW_ATAN2F_OPS 22
#define FW_ATAN2F_DIVISIONS 1
#define FW_SINCOSF_OPS 27

#ifdef __cplusplus
}
#endif

#endif
