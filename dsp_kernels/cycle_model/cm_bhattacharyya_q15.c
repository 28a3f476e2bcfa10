#include "dsp_kernels/cycle_model/fmepf_plans.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* Four bins per iteration: one _amem8_const of counts and one non-aligned _mem8_const of model
 * weights (LDNDW), four _extu (each count's masked table index), four LDH of square roots, two
 * _pack2, two OR into the overflow flags, two _dotp2 and two ADD into the sum. Six loads on two
 * .D units: 3 cycles, the bound. */
static const c64x_op bhat_ops[] = {
    {"_amem8_const", C64X_UNITS_D, 1}, {"_mem8_const", C64X_UNITS_D, 1}, {"_loll", C64X_UNITS_NONE, 2},
    {"_hill", C64X_UNITS_NONE, 2},     {"_extu", C64X_UNITS_S, 4},       {"LDH", C64X_UNITS_D, 4},
    {"_pack2", C64X_UNITS_LS, 2},      {"OR", C64X_UNITS_LSD, 2},        {"_dotp2", C64X_UNITS_M, 2},
    {"ADD", C64X_UNITS_LSD, 2},
};
static const char *const bhat_recurrence[] = {"ADD", "ADD"};
static const char *const bhat_path[] = {"_amem8_const", "_extu", "LDH", "_pack2", "_dotp2", "ADD"};
static const c64x_loop_table bhat_loop = {
    "bhattacharyya: 4 bins", bhat_ops, COUNT(bhat_ops), 0,
    bhat_recurrence, COUNT(bhat_recurrence), 1, bhat_path, COUNT(bhat_path), 1};

/* After the loop: the overflow test, the acc store and the total > 0 test (3 cycles). */
#define BHAT_TAIL_CYCLES 3u

void cm_bhattacharyya_q15_plan(unsigned nbins, c64x_kernel_plan *plan) {
  /* ... and fmepf_rho_q15 (total > 0). */
  c64x_plan_init(plan, "bhattacharyya_q15", "(B/4 + stages - 1)*ii + rho_q15 + call",
                 BHAT_TAIL_CYCLES + CM_RHO_Q15_CYCLES);
  c64x_plan_add(plan, &bhat_loop, nbins / 4u, 1);
}

void cm_bhattacharyya_acc_plan(unsigned nbins, c64x_kernel_plan *plan) {
  c64x_plan_init(plan, "bhattacharyya_q15", "(B/4 + stages - 1)*ii + call (acc only)", BHAT_TAIL_CYCLES);
  c64x_plan_add(plan, &bhat_loop, nbins / 4u, 1);
}
