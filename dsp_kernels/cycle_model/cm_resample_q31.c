/* Plan of resample_q31.c (the counting walk): every loop is branch-free and software-pipelines;
 * the work does not depend on the weights (T > 0; an all-zero T is a fill, not modelled). */
#include "dsp_kernels/cycle_model/fmepf_plans.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* Total weight, two per iteration: _amem8_const, both halves added into a 64-bit total (ADDU +
 * ADD carry each): the 64-bit accumulate is the recurrence. */
static const c64x_op total_ops[] = {
    {"_amem8_const", C64X_UNITS_D, 1}, {"_loll", C64X_UNITS_NONE, 1}, {"_hill", C64X_UNITS_NONE, 1},
    {"ADDU", C64X_UNITS_L, 2},         {"ADD", C64X_UNITS_LSD, 2},
};
static const char *const total_recurrence[] = {"ADDU", "ADD"};
static const char *const total_path[] = {"_amem8_const", "ADDU", "ADD"};
static const c64x_loop_table total_loop = {
    "resample: total", total_ops, COUNT(total_ops), 0, total_recurrence, 2, 1, total_path, COUNT(total_path), 1};

/* Odd count: the last weight (LDW, 64-bit add). */
static const c64x_op odd_ops[] = {{"LDW", C64X_UNITS_D, 1}, {"ADDU", C64X_UNITS_L, 1}, {"ADD", C64X_UNITS_LSD, 1}};
static const char *const odd_path[] = {"LDW", "ADDU", "ADD"};
static const c64x_loop_table odd_loop = {
    "resample: odd weight", odd_ops, COUNT(odd_ops), 0, NULL, 0, 0, odd_path, COUNT(odd_path), 0};

/* Once per call around fmepf_recip_q63 (its cycles are the plan's straight-line code): the total's
 * range test (OR of the high word, branch), z = _lmbd(1, T), T << z, K = _mpy32u(n, recip) >> 11
 * (a 64-bit shift to 32 bits: SHRU, SHL, OR), n << 16 and the offset index limit. */
static const c64x_op start_ops[] = {
    {"CMPEQ", C64X_UNITS_L, 1}, {"_lmbd", C64X_UNITS_L, 1},   {"SHL", C64X_UNITS_S, 3}, {"_mpy32u", C64X_UNITS_M, 1},
    {"SHRU", C64X_UNITS_S, 1},  {"OR", C64X_UNITS_LSD, 1},    {"MV", C64X_UNITS_LSD, 1}, {"B", C64X_UNITS_S, 1},
};
static const char *const start_path[] = {"_lmbd", "SHL", "_mpy32u", "SHRU", "OR"};
static const c64x_loop_table start_loop = {
    "resample: reciprocal of the total", start_ops, COUNT(start_ops), 0, NULL, 0, 0, start_path, COUNT(start_path), 0};

/* Marks cleared four per iteration (STNDW through _mem8), then at most three STH. */
static const c64x_op clear_ops[] = {{"_mem8", C64X_UNITS_D, 1}};
static const char *const clear_path[] = {"STNDW"};
static const c64x_loop_table clear_loop = {
    "resample: clear marks, 4 per step", clear_ops, COUNT(clear_ops), 0, NULL, 0, 0, clear_path, 1, 1};
static const c64x_op clear_tail_ops[] = {{"STH", C64X_UNITS_D, 1}};
static const char *const clear_tail_path[] = {"STH"};
static const c64x_loop_table clear_tail_loop = {
    "resample: clear marks, tail", clear_tail_ops, COUNT(clear_tail_ops), 0, NULL, 0, 0, clear_tail_path, 1, 0};

/* Per boundary i <= n - 2: LDW of w_i, C += w_i (the recurrence), B = _mpy32u(C, n 2^16), the
 * estimate q0 = _hill(_mpy32u(C << z, K)) >> 20 and q1 = q0 + 1, two clamped offset indices
 * (_min2) and LDHU, x = _pack2(q, u), P = _mpy32u(x, T) twice, each P - B as a 64-bit difference
 * (SUBU of the low words into 40 bits, EXT of its borrow, SUB and ADD on the high words), its sign
 * (_hill, SHRU 31), the count (two ADD), the count < n test (CMPLTU) predicating the mark's STH,
 * and the mark value i + 1 (ADD). */
static const c64x_op boundary_ops[] = {
    {"LDW", C64X_UNITS_D, 1},     {"ADD", C64X_UNITS_LSD, 7}, {"_mpy32u", C64X_UNITS_M, 4},
    {"SHL", C64X_UNITS_S, 1},     {"_hill", C64X_UNITS_NONE, 3}, {"SHRU", C64X_UNITS_S, 3},
    {"_min2", C64X_UNITS_LS, 2},  {"LDHU", C64X_UNITS_D, 2},  {"_pack2", C64X_UNITS_LS, 2},
    {"SUBU", C64X_UNITS_L, 2},    {"EXT", C64X_UNITS_S, 2},   {"SUB", C64X_UNITS_LSD, 2},
    {"CMPLTU", C64X_UNITS_L, 1},  {"STH", C64X_UNITS_D, 1},
};
static const char *const boundary_recurrence[] = {"ADD"};
static const char *const boundary_path[] = {"LDW",  "ADD",    "SHL",     "_mpy32u", "SHRU", "_min2", "LDHU",
                                            "_pack2", "_mpy32u", "SUBU", "EXT",     "ADD",  "SHRU",  "ADD",
                                            "ADD",  "CMPLTU", "STH"};
static const c64x_loop_table boundary_loop = {
    "resample: count per boundary", boundary_ops, COUNT(boundary_ops), 0, boundary_recurrence, 1, 1,
    boundary_path, COUNT(boundary_path), 1};

/* The running maximum of the marks: LDHU, _max2 (the recurrence), STH. */
static const c64x_op max_ops[] = {{"LDHU", C64X_UNITS_D, 1}, {"_max2", C64X_UNITS_LS, 1}, {"STH", C64X_UNITS_D, 1}};
static const char *const max_recurrence[] = {"_max2"};
static const char *const max_path[] = {"LDHU", "_max2", "STH"};
static const c64x_loop_table max_loop = {
    "resample: running maximum", max_ops, COUNT(max_ops), 0, max_recurrence, 1, 1, max_path, COUNT(max_path), 1};

void cm_resample_q31_plan(unsigned n, unsigned long boundary_steps, c64x_kernel_plan *plan) {
  (void)boundary_steps; /* the counting walk does the same work for any parents */
  c64x_plan_init(plan, "resample_q31",
                 "(N/2 + s)*ii_total + recip_q63 + N/4 + (N - 1 + s)*ii_count + (N + s)*ii_max + call",
                 CM_RECIP_Q63_CYCLES);
  c64x_plan_add(plan, &total_loop, n / 2u, 1);
  c64x_plan_add(plan, &odd_loop, n & 1u, 1);
  c64x_plan_add(plan, &start_loop, 1, 1);
  c64x_plan_add(plan, &clear_loop, n / 4u, 1);
  c64x_plan_add(plan, &clear_tail_loop, n & 3u, 1);
  c64x_plan_add(plan, &boundary_loop, n > 0 ? n - 1u : 0u, 1);
  c64x_plan_add(plan, &max_loop, n, 1);
}
