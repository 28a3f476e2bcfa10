#include "dsp_kernels/cycle_model/fmepf_plans.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* Clear the four sub-histograms: two _amem8 stores of 4 counts per iteration (both .D units). */
static const c64x_op clear_ops[] = {{"_amem8", C64X_UNITS_D, 2}};
static const char *const clear_path[] = {"STDW"};
static const c64x_loop_table clear_loop = {
    "hist_uv: clear sub-histograms, 8 counts", clear_ops, COUNT(clear_ops), 0, NULL, 0, 0, clear_path, COUNT(clear_path), 1};

/* Four pairs per iteration, over the steps of every row: two _mem8_const loads (LDNDW with
 * post-increment addressing: the step's pointer update is free), _packl4 + _shru2 + AND per two
 * pairs, one _dotpu4 per pair (its bin index), one LDHU + ADD + STH per pair, each into its own
 * sub-histogram. The row change: SUB of the countdown, the pointer jump and the countdown's
 * reload predicated on it (ADD, MV). A store may feed the next iteration's load of the same
 * sub-histogram (the compiler cannot prove otherwise): LDHU -> ADD -> STH is the recurrence. Two
 * of the four indices feed the other side's .D unit (cross paths). */
static const c64x_op quad_ops[] = {
    {"_mem8_const", C64X_UNITS_D, 2}, {"_hill", C64X_UNITS_NONE, 2}, {"_loll", C64X_UNITS_NONE, 2},
    {"_packl4", C64X_UNITS_L, 2},     {"_shru2", C64X_UNITS_S, 2},    {"AND", C64X_UNITS_LSD, 2},
    {"_dotpu4", C64X_UNITS_M, 4},     {"LDHU", C64X_UNITS_D, 4},      {"ADD", C64X_UNITS_LSD, 4},
    {"STH", C64X_UNITS_D, 4},         {"SUB", C64X_UNITS_LSD, 1},     {"ADD", C64X_UNITS_LSD, 1},
    {"MV", C64X_UNITS_LSD, 1},
};
static const char *const rmw[] = {"LDHU", "ADD", "STH"};
static const char *const quad_path[] = {"_mem8_const", "_packl4", "_shru2", "AND", "_dotpu4", "LDHU", "ADD", "STH"};
static const c64x_loop_table quad_loop = {
    "hist_uv: 4 pairs, every row", quad_ops, COUNT(quad_ops), 2, rmw, COUNT(rmw), 1, quad_path, COUNT(quad_path), 1};

/* One pair per iteration (pair_bin in hist_uv_uyvy.c): _mem4_const (LDNW, post-increment), mask,
 * _shru2, _dotpu4 for the bin; the sub-histogram k mod 4 (AND, SHL, ADD to the index; ADD for k);
 * LDHU + ADD + STH. A sub-histogram comes back every 4 iterations: recurrence 7 over 4. */
static const c64x_op pair_ops[] = {
    {"_mem4_const", C64X_UNITS_D, 1}, {"AND", C64X_UNITS_LSD, 2}, {"_shru2", C64X_UNITS_S, 1},
    {"SHL", C64X_UNITS_S, 1},         {"_dotpu4", C64X_UNITS_M, 1}, {"ADD", C64X_UNITS_LSD, 3},
    {"LDHU", C64X_UNITS_D, 1},        {"STH", C64X_UNITS_D, 1},
};
static const char *const pair_path[] = {"_mem4_const", "AND", "_shru2", "_dotpu4", "ADD", "LDHU", "ADD", "STH"};
static const c64x_loop_table half_loop = {
    "hist_uv: half pair, every row", pair_ops, COUNT(pair_ops), 0, rmw, COUNT(rmw), 4, pair_path, COUNT(pair_path), 1};

/* The row tails (1..3 pairs) of every row: a pair as above plus the row change (SUB, predicated
 * ADD of the jump, MV of the countdown). */
static const c64x_op tail_ops[] = {
    {"_mem4_const", C64X_UNITS_D, 1}, {"AND", C64X_UNITS_LSD, 2}, {"_shru2", C64X_UNITS_S, 1},
    {"SHL", C64X_UNITS_S, 1},         {"_dotpu4", C64X_UNITS_M, 1}, {"ADD", C64X_UNITS_LSD, 4},
    {"LDHU", C64X_UNITS_D, 1},        {"STH", C64X_UNITS_D, 1},     {"SUB", C64X_UNITS_LSD, 1},
    {"MV", C64X_UNITS_LSD, 1},
};
static const c64x_loop_table tail_loop = {
    "hist_uv: row tails, every row", tail_ops, COUNT(tail_ops), 0, rmw, COUNT(rmw), 4, pair_path, COUNT(pair_path), 1};

/* Sum the sub-histograms, 4 bins per iteration: four _amem8_const, six _add2 on the halves
 * (_loll/_hill) and _itoll, one _amem8 store. */
static const c64x_op sum_ops[] = {
    {"_amem8_const", C64X_UNITS_D, 4}, {"_loll", C64X_UNITS_NONE, 4}, {"_hill", C64X_UNITS_NONE, 4},
    {"_add2", C64X_UNITS_LSD, 6},      {"_itoll", C64X_UNITS_NONE, 1}, {"_amem8", C64X_UNITS_D, 1},
};
static const char *const sum_path[] = {"_amem8_const", "_add2", "_add2", "STDW"};
static const c64x_loop_table sum_loop = {
    "hist_uv: sum sub-histograms", sum_ops, COUNT(sum_ops), 0, NULL, 0, 0, sum_path, COUNT(sum_path), 1};

/* The branches around the loops (quads, tail, the two half pairs: 4 x B with 5 delay slots, most
 * filled by the loops' setup) and the per-call constants: ASSUMPTION 12 cycles not hidden. */
#define HIST_STRAIGHT_CYCLES 12u

void cm_hist_uv_uyvy_plan(int x0, unsigned w, unsigned h, unsigned bin_shift, c64x_kernel_plan *plan) {
  const unsigned long bins = 256ul >> bin_shift, nbins = bins * bins;
  /* The kernel's own split of a row into a leading half pair, whole pairs and a trailing half. */
  const long first_even = (x0 + 1) & ~1L, end = (long)x0 + (long)w;
  const unsigned long pairs = end > first_even ? (unsigned long)(end - first_even) >> 1 : 0;
  const unsigned long lead = (x0 & 1) && w >= 1 ? 1 : 0;
  const unsigned long trail = end - first_even > 0 && ((end - first_even) & 1) ? 1 : 0;
  c64x_plan_init(plan, "hist_uv_uyvy", "B/2 + one pipelined loop of H*quads 4-pair steps + H*tail pairs + H per half pair + B/4 sum",
                 HIST_STRAIGHT_CYCLES);
  c64x_plan_add(plan, &clear_loop, nbins / 2u, 1);
  c64x_plan_add(plan, &quad_loop, h * (pairs / 4u), 1);
  c64x_plan_add(plan, &tail_loop, h * (pairs % 4u), 1);
  c64x_plan_add(plan, &half_loop, h, lead + trail);
  c64x_plan_add(plan, &sum_loop, nbins / 4u, 1);
}
