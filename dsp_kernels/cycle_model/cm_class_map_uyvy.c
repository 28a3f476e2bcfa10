#include "dsp_kernels/cycle_model/recognition_plans.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* One pixel by itself (the half pair in front, the 0..7 pixels after the last quad): LDBU of U and
 * V, four compares against the box (CMPLTU / CMPGTU, the bounds LDBU'd once per call and kept in
 * registers), three AND, STB; its pair's address (SHRU, ADD). */
static const c64x_op pixel_ops[] = {
    {"LDBU", C64X_UNITS_D, 2}, {"CMPLTU", C64X_UNITS_L, 2}, {"CMPGTU", C64X_UNITS_L, 2}, {"AND", C64X_UNITS_LSD, 3},
    {"STB", C64X_UNITS_D, 1},  {"SHRU", C64X_UNITS_S, 1},   {"ADD", C64X_UNITS_LSD, 1},
};
static const char *const pixel_path[] = {"SHRU", "ADD", "LDBU", "CMPLTU", "AND", "AND", "STB"};
static const c64x_loop_table lead_loop = {
    "class_map: half pair in front", pixel_ops, COUNT(pixel_ops), 0, NULL, 0, 0, pixel_path, COUNT(pixel_path), 0};
static const c64x_loop_table rest_loop = {
    "class_map: pixels after the quads", pixel_ops, COUNT(pixel_ops), 0, NULL, 0, 0, pixel_path, COUNT(pixel_path),
    1};

/* Four pairs (8 pixels) per iteration: two _mem8_const, two _packl4, four _cmpgtu4, two OR, two
 * LDW of the 16-entry table, _itoll, one _mem8 store of 8 map bytes. No recurrence. */
static const c64x_op quad_ops[] = {
    {"_mem8_const", C64X_UNITS_D, 2}, {"_hill", C64X_UNITS_NONE, 2}, {"_loll", C64X_UNITS_NONE, 2},
    {"_packl4", C64X_UNITS_L, 2},     {"_cmpgtu4", C64X_UNITS_S, 4},  {"OR", C64X_UNITS_LSD, 2},
    {"LDW", C64X_UNITS_D, 2},         {"_itoll", C64X_UNITS_NONE, 1}, {"_mem8", C64X_UNITS_D, 1},
};
static const char *const quad_path[] = {"_mem8_const", "_packl4", "_cmpgtu4", "OR", "LDW", "STNDW"};
static const c64x_loop_table quad_loop = {
    "class_map: 4 pairs", quad_ops, COUNT(quad_ops), 0, NULL, 0, 0, quad_path, COUNT(quad_path), 1};

/* The packed bounds: four LDBU of the box, two SHL, two OR, two MPY (x 0x00010001) - once. */
static const c64x_op setup_ops[] = {
    {"LDBU", C64X_UNITS_D, 4}, {"SHL", C64X_UNITS_S, 2}, {"OR", C64X_UNITS_LSD, 2}, {"MPY", C64X_UNITS_M, 2},
};
static const char *const setup_path[] = {"LDBU", "SHL", "OR", "MPY"};
static const c64x_loop_table setup_loop = {
    "class_map: packed bounds", setup_ops, COUNT(setup_ops), 0, NULL, 0, 0, setup_path, COUNT(setup_path), 0};

void cm_class_map_uyvy_plan(int x0, unsigned w, unsigned h, c64x_kernel_plan *plan) {
  const unsigned lead = (unsigned)x0 & 1u && w >= 1 ? 1u : 0u;
  const unsigned pairs = (w - lead) >> 1, quads = pairs >> 2, rest = w - lead - 8u * quads;
  c64x_plan_init(plan, "class_map_uyvy", "H*((W/8 + stages - 1)*ii_quad + half pair + rest) + bounds + call", 0);
  c64x_plan_add(plan, &setup_loop, 1, 1);
  c64x_plan_add(plan, &lead_loop, lead, h);
  c64x_plan_add(plan, &quad_loop, quads, h);
  c64x_plan_add(plan, &rest_loop, rest, h);
}
