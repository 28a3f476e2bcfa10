#include "dsp_kernels/cycle_model/recognition_plans.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* The table row's column 0 (STW of 0), once per row. */
static const c64x_op row_start_ops[] = {{"STW", C64X_UNITS_D, 1}};
static const char *const row_start_path[] = {"STW"};
static const c64x_loop_table row_start_loop = {
    "box_counts: column 0", row_start_ops, COUNT(row_start_ops), 0, NULL, 0, 0, row_start_path, 1, 0};

/* Four pixels per iteration: _mem4_const of map bytes, their running sums by MPY32 (x 0x01010101),
 * four _extu, two _mem8_const of the row above, eight ADD (row total and row above per pixel),
 * two _itoll and _mem8 stores; the row total n += s3 (ADD) is the recurrence. */
static const c64x_op quad_ops[] = {
    {"_mem4_const", C64X_UNITS_D, 1}, {"MPY32", C64X_UNITS_M, 1},     {"_mem8_const", C64X_UNITS_D, 2},
    {"_extu", C64X_UNITS_S, 4},       {"_hill", C64X_UNITS_NONE, 2},  {"_loll", C64X_UNITS_NONE, 2},
    {"ADD", C64X_UNITS_LSD, 9},       {"_itoll", C64X_UNITS_NONE, 2}, {"_mem8", C64X_UNITS_D, 2},
};
static const char *const quad_recurrence[] = {"ADD"};
static const char *const quad_path[] = {"_mem4_const", "MPY32", "_extu", "ADD", "ADD", "STNDW"};
static const c64x_loop_table quad_loop = {
    "box_counts: 4 pixels", quad_ops, COUNT(quad_ops), 0, quad_recurrence, 1, 1, quad_path, COUNT(quad_path), 1};

/* 1..3 pixels left: LDBU, n += (ADD, the recurrence), LDW of the row above, ADD, STW. */
static const c64x_op tail_ops[] = {
    {"LDBU", C64X_UNITS_D, 1}, {"ADD", C64X_UNITS_LSD, 2}, {"LDW", C64X_UNITS_D, 1}, {"STW", C64X_UNITS_D, 1},
};
static const char *const tail_recurrence[] = {"ADD"};
static const char *const tail_path[] = {"LDBU", "ADD", "ADD", "STW"};
static const c64x_loop_table tail_loop = {
    "box_counts: pixels left", tail_ops, COUNT(tail_ops), 0, tail_recurrence, 1, 1, tail_path, COUNT(tail_path), 1};

void cm_box_counts_rows_plan(unsigned w, unsigned rows, c64x_kernel_plan *plan) {
  c64x_plan_init(plan, "box_counts_rows", "rows*((W/4 + stages - 1)*ii_quad + (W%4 + stages - 1)*ii_tail + 1) + call", 0);
  c64x_plan_add(plan, &row_start_loop, 1, rows);
  c64x_plan_add(plan, &quad_loop, w / 4u, rows);
  c64x_plan_add(plan, &tail_loop, w % 4u, rows);
}
