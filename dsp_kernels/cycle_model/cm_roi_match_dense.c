#include "dsp_kernels/cycle_model/fmepf_plans.h"

/* roi_match_dense.c, the fallback of roi_match outside the sparse restrictions (roi_match_sparse.h):
 * whole histograms slid by one column and one row. */

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* The pixel leaving and the pixel entering share the running histogram: the entering pixel's
 * LDHU may read what the leaving pixel's STH just wrote, and the next iteration's LDHU what this
 * one's STH wrote: a chain of two read-modify-writes per iteration (14 cycles). */
static const char *const two_rmw[] = {"LDHU", "SUB", "STH", "LDHU", "ADD", "STH"};

/* Row step (j > 0), one window column per iteration: two pixel bins (address AND + ADD,
 * _mem4_const, AND, _shru2, _dotpu4 each), the leaving pixel's decrement and the entering one's
 * increment of the row histogram. */
static const c64x_op row_ops[] = {
    {"_mem4_const", C64X_UNITS_D, 2}, {"AND", C64X_UNITS_LSD, 4}, {"ADD", C64X_UNITS_LSD, 3},
    {"_shru2", C64X_UNITS_S, 2},      {"_dotpu4", C64X_UNITS_M, 2}, {"LDHU", C64X_UNITS_D, 2},
    {"SUB", C64X_UNITS_LSD, 1},       {"STH", C64X_UNITS_D, 2},
};
static const char *const bin_then_rmw[] = {"_mem4_const", "AND", "_shru2", "_dotpu4", "LDHU", "SUB", "STH",
                                           "LDHU", "ADD", "STH"};
static const c64x_loop_table row_loop = {
    "roi_match: row step", row_ops, COUNT(row_ops), 0, two_rmw, COUNT(two_rmw), 1,
    bin_then_rmw, COUNT(bin_then_rmw), 1};

/* Copy of the row histogram into the running one, 4 bins per iteration. */
static const c64x_op copy_ops[] = {{"_amem8_const", C64X_UNITS_D, 1}, {"_amem8", C64X_UNITS_D, 1}};
static const char *const copy_path[] = {"_amem8_const", "STDW"};
static const c64x_loop_table copy_loop = {
    "roi_match: copy histogram", copy_ops, COUNT(copy_ops), 0, NULL, 0, 0, copy_path, COUNT(copy_path), 1};

/* Column step (i > 0), one window row per iteration: the bins of the pixel leaving on the left and
 * the one entering on the right, and their comparison ... */
static const c64x_op column_ops[] = {
    {"_mem4_const", C64X_UNITS_D, 2}, {"AND", C64X_UNITS_LSD, 4}, {"ADD", C64X_UNITS_LSD, 2},
    {"_shru2", C64X_UNITS_S, 2},      {"_dotpu4", C64X_UNITS_M, 2}, {"CMPEQ", C64X_UNITS_L, 1},
};
static const char *const bins_path[] = {"_mem4_const", "AND", "_shru2", "_dotpu4", "CMPEQ"};
static const c64x_loop_table column_loop = {
    "roi_match: column step", column_ops, COUNT(column_ops), 0, NULL, 0, 0, bins_path, COUNT(bins_path), 1};
/* ... and, when they differ (if-converted: issued always, executed when taken), the two counts
 * (LDHU, SUB/ADD, STH), four LDH of square roots and their differences, two LDH of model weights,
 * two _pack2 and one _dotp2 into acc. */
static const c64x_op update_ops[] = {
    {"LDHU", C64X_UNITS_D, 2},    {"LDH", C64X_UNITS_D, 6},     {"SUB", C64X_UNITS_LSD, 3},
    {"ADD", C64X_UNITS_LSD, 2},   {"STH", C64X_UNITS_D, 2},     {"_pack2", C64X_UNITS_LS, 2},
    {"_dotp2", C64X_UNITS_M, 1},
};
static const char *const update_path[] = {"_mem4_const", "AND", "_shru2", "_dotpu4", "LDHU", "LDH", "SUB",
                                          "_pack2", "_dotp2", "ADD"};
static const c64x_loop_table update_loop = {
    "roi_match: column update", update_ops, COUNT(update_ops), 0, two_rmw, COUNT(two_rmw), 1,
    update_path, COUNT(update_path), 1};

/* Per position: rho_q15 from acc and the per-call UQ2.30 factor R (fmepf_rho_q15_scaled,
 * inlined): MPY32U (acc * R, 64 bits), ADD of the rounding 2^38 to the high word, SHRU of the high
 * word by 7 (>> 39), CMPGTU + MV to clamp at 32767, CMPGT + MV for acc <= 0; then
 * roi_match_record: the score-map STH, the compare and four conditional moves - scalar code in
 * the position loop. */
static const c64x_op record_ops[] = {
    {"MPY32U", C64X_UNITS_M, 1}, {"ADD", C64X_UNITS_LSD, 1}, {"SHRU", C64X_UNITS_S, 1},
    {"CMPGTU", C64X_UNITS_L, 1}, {"STH", C64X_UNITS_D, 1},   {"CMPGT", C64X_UNITS_L, 2},
    {"MV", C64X_UNITS_LSD, 6},
};
static const char *const record_path[] = {"MPY32U", "ADD", "SHRU", "CMPGTU", "MV", "B"};
static const c64x_loop_table record_loop = {
    "roi_match: record position", record_ops, COUNT(record_ops), 0, NULL, 0, 0, record_path, COUNT(record_path), 0};

unsigned long cm_roi_match_dense_max_updates(unsigned roi_w, unsigned roi_h, unsigned win_w, unsigned win_h) {
  return (unsigned long)(roi_w - win_w) * (roi_h - win_h + 1u) * win_h;
}

void cm_roi_match_dense_plan(int roi_x0, unsigned roi_w, unsigned roi_h, unsigned win_w, unsigned win_h,
                             unsigned bin_shift, unsigned long updates, c64x_kernel_plan *plan) {
  const unsigned long bins = 256ul >> bin_shift, nbins = bins * bins;
  const unsigned long nx = roi_w - win_w + 1u, ny = roi_h - win_h + 1u;
  c64x_kernel_plan first_window, coefficient;
  /* Once per call: fmepf_rsqrt_q30 of the window area (inline), shared by every position. */
  c64x_plan_init(plan, "roi_match (dense)",
                 "rsqrt_q30 + hist + (ny-1)*row step + ny*(copy + bhattacharyya acc) + ny*(nx-1)*column step"
                 " + nx*ny*record",
                 CM_RSQRT_Q30_CYCLES);
  cm_hist_uv_uyvy_plan(roi_x0, win_w, win_h, bin_shift, &first_window);
  c64x_plan_append(plan, &first_window, 1);
  c64x_plan_add(plan, &row_loop, win_w, ny - 1u);
  c64x_plan_add(plan, &copy_loop, nbins / 4u, ny);
  cm_bhattacharyya_acc_plan((unsigned)nbins, &coefficient);
  c64x_plan_append(plan, &coefficient, ny);
  c64x_plan_add_predicated(plan, &column_loop, &update_loop, win_h, ny * (nx - 1u), updates);
  c64x_plan_add(plan, &record_loop, nx, ny);
}
