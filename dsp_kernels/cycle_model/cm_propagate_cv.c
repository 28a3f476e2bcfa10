#include "dsp_kernels/cycle_model/fmepf_plans.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* The two sigmas packed once (_pack2). */
static const c64x_op setup_ops[] = {{"_pack2", C64X_UNITS_LS, 2}};
static const char *const setup_path[] = {"_pack2"};
static const c64x_loop_table setup_loop = {
    "propagate: setup", setup_ops, COUNT(setup_ops), 0, NULL, 0, 0, setup_path, COUNT(setup_path), 0};

/* One particle per iteration: one xorshift32 step of each of the four streams (SHL, XOR, SHRU,
 * XOR, SHL, XOR each), four table indices (_extu) and LDH of the Gaussian table, two _pack2
 * pairs, two _mpy2ll against the sigmas, four rounded shifts (ADD, _ext), six _sadd, the four
 * state words loaded and stored. Each stream's state carries to the next particle: one step's 6
 * single-cycle operations is the recurrence (the four streams run side by side). */
static const c64x_op particle_ops[] = {
    {"SHL", C64X_UNITS_S, 8},       {"SHRU", C64X_UNITS_S, 4},      {"XOR", C64X_UNITS_LSD, 12},
    {"_extu", C64X_UNITS_S, 4},     {"LDH", C64X_UNITS_D, 4},       {"_pack2", C64X_UNITS_LS, 2},
    {"_mpy2ll", C64X_UNITS_M, 2},   {"_loll", C64X_UNITS_NONE, 2},  {"_hill", C64X_UNITS_NONE, 2},
    {"ADD", C64X_UNITS_LSD, 4},     {"_ext", C64X_UNITS_S, 4},      {"_sadd", C64X_UNITS_LS, 6},
    {"LDW", C64X_UNITS_D, 4},       {"STW", C64X_UNITS_D, 4},
};
static const char *const xorshift[] = {"SHL", "XOR", "SHRU", "XOR", "SHL", "XOR"};
static const char *const particle_path[] = {"SHL",  "XOR",     "SHRU", "XOR",     "SHL", "XOR",  "_extu", "LDH",
                                            "_pack2", "_mpy2ll", "ADD", "_ext", "_sadd", "_sadd", "STW"};
static const c64x_loop_table particle_loop = {
    "propagate: one particle, four streams", particle_ops, COUNT(particle_ops), 0,
    xorshift, COUNT(xorshift), 1, particle_path, COUNT(particle_path), 1};

/* Straight-line code: the call's seeding of streams 1..3 (propagate_cv_seed_streams, a call: ADD,
 * then SHRU/XOR, MPY32, SHRU/XOR, MPY32, SHRU/XOR and the zero test, 15 cycles of dependent
 * chain; the three streams side by side on the two .M units: 17), its call (6) and the state's
 * final store (1). */
#define PROPAGATE_STRAIGHT_CYCLES (17u + C64X_CALL_OVERHEAD_CYCLES + 1u)

void cm_propagate_cv_plan(unsigned n, c64x_kernel_plan *plan) {
  c64x_plan_init(plan, "propagate_cv", "(N + stages - 1)*ii (four generator streams: ii = resource bound) + seeding + call",
                 PROPAGATE_STRAIGHT_CYCLES);
  c64x_plan_add(plan, &setup_loop, 1, 1);
  c64x_plan_add(plan, &particle_loop, n, 1);
}
