/* Plan of roi_match.c's sparse score map (roi_match_sparse.h), read off the source: its loops
 * specialized for G = ceil(K / 4) slot groups (the code's own specialization), every intrinsic
 * by name (the census checks them) and the plain-C operations around them by mnemonic: address
 * arithmetic (ADD, SUB, SHRU, SHL), compares (CMPEQ, CMPGT, CMPLT), moves (MV), loads and stores
 * (LDH, LDW, STH, STW), the 64-bit scale (MPY32U). Pointer post-increments ride on their loads
 * and stores; SPLOOP counts the trips, so pipelined loops have no branch. Outside the sparse
 * restrictions the dense plan (cm_roi_match_dense.c) applies. */
#include "dsp_kernels/cycle_model/fmepf_plans.h"

#include "dsp_kernels/fmepf/roi_match_sparse.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))
#define PER_G(macro) {macro(0), macro(1), macro(2), macro(3), macro(4)}

/* --- roi_match_sparse_setup (fmepf_roi_slots.c), once per call --------------------------------- */
/* Per bin: LDH m; the clamped slot index (CMPLT, MV) for the unconditional STH of m; CMPEQ m, 0;
 * the slot word or NO_SLOT (MV) and its STW; k and the slot word advanced when m != 0 (two
 * predicated ADD). k's ADD is the recurrence. */
static const c64x_op slot_ops[] = {
    {"LDH", C64X_UNITS_D, 1}, {"CMPLT", C64X_UNITS_L, 1}, {"MV", C64X_UNITS_LSD, 2}, {"STH", C64X_UNITS_D, 1},
    {"CMPEQ", C64X_UNITS_L, 1}, {"STW", C64X_UNITS_D, 1}, {"ADD", C64X_UNITS_LSD, 2},
};
static const char *const slot_recurrence[] = {"ADD"};
static const char *const slot_path[] = {"LDH", "CMPEQ", "MV", "STW"};
static const c64x_loop_table slot_loop = {"roi_match setup: slot of every bin", slot_ops, COUNT(slot_ops), 0,
                                          slot_recurrence, 1, 1, slot_path, COUNT(slot_path), 1};
/* The slot weights: 17 STH clearing the local copy; 16 x (CMPLT, MV, LDH, STH) copying it; 8 x
 * (2 LDH, SHL, AND, OR, STW) packing the pairs; then the pair columns' counts cleared, one STW
 * of 4 counts per iteration. */
static const c64x_op clear_weight_ops[] = {{"STH", C64X_UNITS_D, 1}};
static const char *const clear_weight_path[] = {"STH"};
static const c64x_loop_table clear_weight_loop = {"roi_match setup: clear weights", clear_weight_ops,
                                                  COUNT(clear_weight_ops), 0, NULL, 0, 0, clear_weight_path, 1, 1};
static const c64x_op copy_weight_ops[] = {
    {"LDH", C64X_UNITS_D, 1}, {"CMPLT", C64X_UNITS_L, 1}, {"MV", C64X_UNITS_LSD, 1}, {"STH", C64X_UNITS_D, 1}};
static const char *const copy_weight_path[] = {"LDH", "MV", "STH"};
static const c64x_loop_table copy_weight_loop = {"roi_match setup: copy weights", copy_weight_ops,
                                                 COUNT(copy_weight_ops), 0, NULL, 0, 0, copy_weight_path,
                                                 COUNT(copy_weight_path), 1};
static const c64x_op pack_weight_ops[] = {{"LDH", C64X_UNITS_D, 2}, {"SHL", C64X_UNITS_S, 1},
                                          {"AND", C64X_UNITS_LSD, 1}, {"OR", C64X_UNITS_LSD, 1},
                                          {"STW", C64X_UNITS_D, 1}};
static const char *const pack_weight_path[] = {"LDH", "SHL", "OR", "STW"};
static const c64x_loop_table pack_weight_loop = {"roi_match setup: pack weight pairs", pack_weight_ops,
                                                 COUNT(pack_weight_ops), 0, NULL, 0, 0, pack_weight_path,
                                                 COUNT(pack_weight_path), 1};
static const c64x_op clear_counts_ops[] = {{"STW", C64X_UNITS_D, 1}};
static const char *const clear_counts_path[] = {"STW"};
static const c64x_loop_table clear_counts_loop = {"roi_match setup: clear column counts", clear_counts_ops,
                                                  COUNT(clear_counts_ops), 0, NULL, 0, 0, clear_counts_path, 1, 1};

/* --- column counts: a frame row entering (and one leaving) the window rows, one pair per iteration.
 * Per row read: the pair word (_mem4_const), AND, _shru2, _dotpu4 (its bin), LDW of its slot word;
 * per group: the count word (_amem4 load and store), _cmpeq4 + _xpnd4 per row read, _sub4 for the
 * entering row, _add4 for the leaving one; ADD advances the counts pointer. The pairs are distinct
 * words: no recurrence. */
#define ENTER_OPS(g)                                                                                      \
  {{"_mem4_const", C64X_UNITS_D, 1}, {"AND", C64X_UNITS_LSD, 1}, {"_shru2", C64X_UNITS_S, 1},            \
   {"_dotpu4", C64X_UNITS_M, 1},     {"LDW", C64X_UNITS_D, 1},   {"_amem4", C64X_UNITS_D, 2 * (g)},      \
   {"_cmpeq4", C64X_UNITS_S, (g)},   {"_xpnd4", C64X_UNITS_M, (g)}, {"_sub4", C64X_UNITS_L, (g)},        \
   {"ADD", C64X_UNITS_LSD, 1}}
#define MOVE_OPS(g)                                                                                       \
  {{"_mem4_const", C64X_UNITS_D, 2}, {"AND", C64X_UNITS_LSD, 2},    {"_shru2", C64X_UNITS_S, 2},         \
   {"_dotpu4", C64X_UNITS_M, 2},     {"LDW", C64X_UNITS_D, 2},      {"_amem4", C64X_UNITS_D, 2 * (g)},   \
   {"_cmpeq4", C64X_UNITS_S, 2 * (g)}, {"_xpnd4", C64X_UNITS_M, 2 * (g)}, {"_sub4", C64X_UNITS_L, (g)},  \
   {"_add4", C64X_UNITS_L, (g)},     {"ADD", C64X_UNITS_LSD, 1}}
static const c64x_op enter_ops[5][10] = PER_G(ENTER_OPS);
static const c64x_op move_ops[5][11] = PER_G(MOVE_OPS);
static const char *const enter_path[] = {"_mem4_const", "AND", "_shru2", "_dotpu4", "LDW", "_cmpeq4", "_xpnd4",
                                         "_sub4", "STW"};
static const char *const move_path[] = {"_mem4_const", "AND", "_shru2", "_dotpu4", "LDW", "_cmpeq4", "_xpnd4",
                                        "_add4", "STW"};
#define ENTER_LOOP(g) \
  {"roi_match: column counts, row in", enter_ops[g], COUNT(enter_ops[g]), 1, NULL, 0, 0, enter_path, COUNT(enter_path), 1}
#define MOVE_LOOP(g)                                                                                   \
  {"roi_match: column counts, row in and out", move_ops[g], COUNT(move_ops[g]), 2, NULL, 0, 0, move_path, \
   COUNT(move_path), 1}
static const c64x_loop_table enter_loop[5] = PER_G(ENTER_LOOP);
static const c64x_loop_table move_loop[5] = PER_G(MOVE_LOOP);

/* --- row start: the window counts of position 0, one pixel column per iteration: its pair's
 * counts address ((x >> 1) - pair0) * 16 + base: SHRU, SUB, SHL, ADD; x advanced (ADD); per group
 * _amem4_const, _mpysu4ll to four 16-bit lanes, _add2 into each lane word. The _add2 into the
 * window counts is the recurrence. */
#define START_OPS(g)                                                                                       \
  {{"SHRU", C64X_UNITS_S, 1},          {"SUB", C64X_UNITS_LSD, 1},        {"SHL", C64X_UNITS_S, 1},       \
   {"ADD", C64X_UNITS_LSD, 2},         {"_amem4_const", C64X_UNITS_D, (g)}, {"_mpysu4ll", C64X_UNITS_M, (g)}, \
   {"_loll", C64X_UNITS_NONE, (g)},    {"_hill", C64X_UNITS_NONE, (g)},   {"_add2", C64X_UNITS_LSD, 2 * (g)}}
static const c64x_op start_ops[5][9] = PER_G(START_OPS);
static const char *const window_recurrence[] = {"_add2"};
static const char *const start_path[] = {"SHRU", "SUB", "SHL", "ADD", "_amem4_const", "_mpysu4ll", "_add2"};
#define START_LOOP(g)                                                                                     \
  {"roi_match: row start counts", start_ops[g], COUNT(start_ops[g]), 0, window_recurrence, 1, 1, start_path, \
   COUNT(start_path), 1}
static const c64x_loop_table start_loop[5] = PER_G(START_LOOP);

/* --- one position: per lane word (2 per group) _extu and SHRU (the two counts), two LDH of the
 * square-root table, _pack2, _dotp2 with the packed weights, ADD into acc; then the scale
 * (MPY32U acc * R, ADD of the rounding 2^6 to the high word, SHRU 7), the clamp (CMPGTU, MV), the
 * acc <= 0 test (CMPGT, MV), the score-map STH, and the first strict maximum (CMPGT and four
 * predicated MV of x0, y0, acc, rho). */
#define SCORE_OPS(g)                                                                                       \
  {"_extu", C64X_UNITS_S, 2 * (g)}, {"SHRU", C64X_UNITS_S, 2 * (g) + 1}, {"LDH", C64X_UNITS_D, 4 * (g)},  \
      {"_pack2", C64X_UNITS_LS, 2 * (g)}, {"_dotp2", C64X_UNITS_M, 2 * (g)}, {"MPY32U", C64X_UNITS_M, 1}, \
      {"CMPGTU", C64X_UNITS_L, 1}, {"CMPGT", C64X_UNITS_L, 2}, {"MV", C64X_UNITS_LSD, 6},                 \
      {"STH", C64X_UNITS_D, 1}
/* Row's first position, straight-line code: the window counts cleared (2G MV) beside the score;
 * ADD: acc (2G) + rounding + the row's score-map index. */
#define FIRST_OPS(g) {SCORE_OPS(g), {"ADD", C64X_UNITS_LSD, 2 * (g) + 2}, {"MV", C64X_UNITS_LSD, 2 * (g)}}
/* Every further position: the step of the window counts first - the leaving and entering pixel
 * columns (x_out, x_in advanced by ADD; each address SHRU, SUB, SHL, ADD), per group two
 * _amem4_const, _sub4, _mpysu4ll, two _add2 - then the score; ADD: acc (2G) + rounding + the
 * score-map index + the column counters and addresses (6). */
#define POSITION_OPS(g)                                                                                   \
  {SCORE_OPS(g),                     {"ADD", C64X_UNITS_LSD, 2 * (g) + 2 + 6}, {"SUB", C64X_UNITS_LSD, 2}, \
   {"SHL", C64X_UNITS_S, 2},         {"_amem4_const", C64X_UNITS_D, 2 * (g)}, {"_sub4", C64X_UNITS_L, (g)}, \
   {"_mpysu4ll", C64X_UNITS_M, (g)}, {"_loll", C64X_UNITS_NONE, (g)},       {"_hill", C64X_UNITS_NONE, (g)}, \
   {"_add2", C64X_UNITS_LSD, 2 * (g)}}
static const c64x_op first_ops[5][12] = PER_G(FIRST_OPS);
static const c64x_op position_ops[5][19] = PER_G(POSITION_OPS);
/* The shift count of the position's SHRU (2G + 1) holds the scale's >> 7 beside the lanes' >> 16. */
static const char *const first_path[] = {"LDH", "_pack2", "_dotp2", "ADD", "MPY32U", "ADD", "SHRU", "CMPGTU", "MV",
                                         "STH"};
static const char *const best_recurrence[] = {"CMPGT", "MV"};
static const char *const position_path[] = {"ADD", "SHRU", "SHL", "ADD", "_amem4_const", "_sub4", "_mpysu4ll",
                                            "_add2", "_extu", "LDH", "_pack2", "_dotp2", "ADD", "MPY32U", "ADD",
                                            "SHRU", "CMPGTU", "MV", "STH"};
#define FIRST_LOOP(g) \
  {"roi_match: row's first position", first_ops[g], COUNT(first_ops[g]), 0, NULL, 0, 0, first_path, COUNT(first_path), 0}
#define POSITION_LOOP(g)                                                                              \
  {"roi_match: positions", position_ops[g], COUNT(position_ops[g]), 2, best_recurrence, 2, 1, position_path, \
   COUNT(position_path), 1}
static const c64x_loop_table first_loop[5] = PER_G(FIRST_LOOP);
static const c64x_loop_table position_loop[5] = PER_G(POSITION_LOOP);

/* A model without a non-zero bin: every acc is 0; one position per iteration: the score-map STH of
 * 0, ADD of the index, the first position kept (no compare after it). */
static const c64x_op zero_ops[] = {{"STH", C64X_UNITS_D, 1}, {"ADD", C64X_UNITS_LSD, 1}};
static const char *const zero_path[] = {"STH"};
static const c64x_loop_table zero_loop = {"roi_match: zero model positions", zero_ops, COUNT(zero_ops), 0, NULL, 0, 0,
                                          zero_path, COUNT(zero_path), 1};

static unsigned long roi_pairs(int roi_x0, unsigned roi_w) {
  return (unsigned long)((((long)roi_x0 + (long)roi_w - 1) >> 1) - (roi_x0 >> 1) + 1);
}

int cm_roi_match_is_sparse(int roi_x0, unsigned roi_w, unsigned win_h, unsigned bin_shift, unsigned model_bins) {
  const unsigned long bins = 256ul >> bin_shift, nbins = bins * bins;
  const unsigned long pairs = roi_pairs(roi_x0, roi_w);
  return model_bins <= ROI_MATCH_MAX_MODEL_BINS && win_h <= ROI_MATCH_SPARSE_MAX_WIN_H &&
         4u * nbins + ROI_MATCH_SLOT_STRIDE * pairs <= 12u * nbins;
}

static void sparse_plan(int roi_x0, unsigned roi_w, unsigned roi_h, unsigned win_w, unsigned win_h, unsigned bin_shift,
                        unsigned model_bins, c64x_kernel_plan *plan) {
  const unsigned long bins = 256ul >> bin_shift, nbins = bins * bins;
  const unsigned long nx = roi_w - win_w + 1u, ny = roi_h - win_h + 1u;
  const unsigned long pairs = roi_pairs(roi_x0, roi_w);
  const unsigned g = (model_bins + 3u) / 4u;
  /* Once per call: the argument check, the setup call, the dispatch on G, rsqrt_q30 of the area
   * (inline since it became division-free; the second call overhead is the setup's). */
  c64x_plan_init(plan, "roi_match",
                 "setup(B) + rsqrt_q30 + win_h*P*ii_in + (ny-1)*P*ii_move + ny*(win_w*ii_start + first)"
                 " + ny*(nx-1)*ii_pos (P pairs, per G = ceil(K/4) slot groups)",
                 C64X_CALL_OVERHEAD_CYCLES + CM_RSQRT_Q30_CYCLES + 12u);
  c64x_plan_add(plan, &slot_loop, nbins, 1);
  c64x_plan_add(plan, &clear_weight_loop, ROI_MATCH_MAX_MODEL_BINS + 1u, 1);
  c64x_plan_add(plan, &copy_weight_loop, ROI_MATCH_MAX_MODEL_BINS, 1);
  c64x_plan_add(plan, &pack_weight_loop, ROI_MATCH_MAX_MODEL_BINS / 2u, 1);
  c64x_plan_add(plan, &clear_counts_loop, ROI_MATCH_SLOT_STRIDE / 4u * pairs, 1);
  if (g == 0) {
    c64x_plan_add(plan, &zero_loop, nx * ny, 1);
    return;
  }
  c64x_plan_add(plan, &enter_loop[g], pairs, win_h);
  c64x_plan_add(plan, &move_loop[g], pairs, ny - 1u);
  c64x_plan_add(plan, &start_loop[g], win_w, ny);
  c64x_plan_add(plan, &first_loop[g], 1, ny);
  c64x_plan_add(plan, &position_loop[g], nx - 1u, ny);
}

void cm_roi_match_plan(int roi_x0, unsigned roi_w, unsigned roi_h, unsigned win_w, unsigned win_h, unsigned bin_shift,
                       unsigned model_bins, unsigned long dense_updates, c64x_kernel_plan *plan) {
  if (cm_roi_match_is_sparse(roi_x0, roi_w, win_h, bin_shift, model_bins))
    sparse_plan(roi_x0, roi_w, roi_h, win_w, win_h, bin_shift, model_bins, plan);
  else
    cm_roi_match_dense_plan(roi_x0, roi_w, roi_h, win_w, win_h, bin_shift, dense_updates, plan);
}
