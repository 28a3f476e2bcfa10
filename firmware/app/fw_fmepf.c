#include "firmware/app/fw_fmepf.h"

#include "dsp_kernels/fmepf/bhattacharyya.h"
#include "dsp_kernels/fmepf/fmepf_model.h"
#include "dsp_kernels/fmepf/fmepf_tables.h"
#include "dsp_kernels/fmepf/hist_uv_uyvy.h"
#include "dsp_kernels/fmepf/particle_weights.h"
#include "dsp_kernels/fmepf/propagate_cv.h"
#include "dsp_kernels/fmepf/resample_q31.h"
#include "dsp_kernels/fmepf/roi_match.h"
#include "dsp_kernels/measurement/distance_weights.h"
#include "dsp_kernels/measurement/particle_moments.h"
#include "dsp_kernels/measurement/weighted_centroid.h"
#include "firmware/app/fw_dma.h"
#include "firmware/app/fw_platform.h"
#include "firmware/app/fw_round.h"
#include "tuning/omninav_tuning.h"

#include <math.h>
#include <string.h>

#define BIN_SHIFT FW_HIST_BIN_SHIFT
/* The fixed formats, by their fraction bits (every conversion scale is a power of two, so the
 * conversions are integer work, fw_round.h). */
#define Q8_BITS 8
#define Q12_BITS 12
#define Q15_BITS 15
#define Q16_BITS 16
#define Q31_BITS 31
#define Q15_ONE 32768L
#define Q31_ONE 2147483648.0

typedef char fw_fmepf_window_fits_the_sqrt_table[FW_FMEPF_MAX_WINDOW * FW_FMEPF_MAX_WINDOW <= ROI_MATCH_MAX_WINDOW_PIXELS ? 1 : -1];
typedef char fw_fmepf_takes_the_widest_window[FW_ROI_MAX <= FW_FMEPF_MAX_WINDOW ? 1 : -1];
typedef char fw_fmepf_bins_are_the_trackers[(256 >> BIN_SHIFT) == TUNING_BINS_PER_AXIS ? 1 : -1];

/* Scratch shared by every track (they step one after another), in L2. */
#ifdef __TI_COMPILER_VERSION__
#pragma DATA_SECTION(fw_score_map, ".l2data")
#pragma DATA_SECTION(fw_kernel_scratch, ".l2data")
#pragma DATA_SECTION(fw_hist, ".l2data")
#pragma DATA_SECTION(fw_learn_hist, ".l2data")
#pragma DATA_SECTION(fw_particle_scratch, ".l2data")
#endif
static int16_t fw_score_map[FW_SCORE_MAP_POSITIONS] FW_ALIGNED(8);
static uint16_t fw_kernel_scratch[6 * FW_HIST_BINS] FW_ALIGNED(8);
static uint16_t fw_hist[FW_HIST_BINS] FW_ALIGNED(8);
static uint16_t fw_learn_hist[FW_HIST_BINS] FW_ALIGNED(8); /* re-learning: the grown rectangle's counts */
static struct {
  int32_t q16[4][FW_MAX_PARTICLES];
  uint32_t w_q31[FW_MAX_PARTICLES];
  int16_t rho_q15[FW_MAX_PARTICLES];
  int32_t d2_q8[FW_MAX_PARTICLES];
  uint16_t parent[FW_MAX_PARTICLES];
  float tmp[FW_MAX_PARTICLES];
  int x0[FW_MAX_PARTICLES], y0[FW_MAX_PARTICLES];
  float model[FW_HIST_BINS];   /* re-learning: the probabilities of the bins the window holds */
  int16_t model_q15[FW_HIST_BINS];
  uint16_t used_bin[FW_HIST_BINS];
} fw_particle_scratch;
#define S fw_particle_scratch

/* ---- the reference's random numbers ----------------------------------------------------------- */

void fw_rng64_seed(fw_rng64 *rng, uint64_t seed) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull; /* splitmix64 */
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  rng->state = (z ^ (z >> 31)) | 1u;
  rng->has_spare = 0;
  rng->spare = 0.0f;
}

static void rng64_step(fw_rng64 *rng) {
  rng->state ^= rng->state >> 12;
  rng->state ^= rng->state << 25;
  rng->state ^= rng->state >> 27;
}

static uint64_t rng64_next(fw_rng64 *rng) {
  rng64_step(rng);
  return rng->state * 0x2545F4914F6CDD1Dull;
}

float fw_rng64_uniform(fw_rng64 *rng) { return (float)(rng64_next(rng) >> 40) * (1.0f / 16777216.0f); }

float fw_rng64_gaussian(fw_rng64 *rng) {
  double u1, u2, r, a;
  if (rng->has_spare) {
    rng->has_spare = 0;
    return rng->spare;
  }
  u1 = ((double)(rng64_next(rng) >> 11) + 1.0) * (1.0 / 9007199254740992.0);
  u2 = (double)(rng64_next(rng) >> 11) * (1.0 / 9007199254740992.0);
  r = sqrt(-2.0 * log(u1));
  a = 6.283185307179586 * u2;
  rng->spare = (float)(r * sin(a));
  rng->has_spare = 1;
  return (float)(r * cos(a));
}

float fw_rng64_quantized_gaussian(fw_rng64 *rng) {
  const int16_t q12 = fmepf_gauss_icdf_q12[rng64_next(rng) >> (64 - FMEPF_GAUSS_LUT_BITS)];
  return fw_float_of_fixed(q12, FMEPF_GAUSS_FRAC_BITS); /* exact: |q12| < 2^14 */
}

/* The stream after `count` Gaussian draws whose values are not needed. */
static void rng64_skip_gaussians(fw_rng64 *rng, int count) {
  if (count > 0 && rng->has_spare) {
    rng->has_spare = 0;
    --count;
  }
  for (; count >= 2; count -= 2) {
    rng64_step(rng);
    rng64_step(rng);
  }
  if (count == 1) (void)fw_rng64_gaussian(rng); /* leaves the pair's spare, as the reference */
}

/* ---- the fixed engine's conversions (fixed_fmepf_kernels.cpp) -------------------------------- */

/* round(v * 2^bits), half up, into [lo, hi]; non-finite -> 0 (fw_round.h: integer work, the same
 * bits as the fixed engine's floor(v * scale + 0.5) in double). */
static int32_t to_fixed(double v, int bits, int32_t lo, int32_t hi) { return (int32_t)fw_round_pow2(v, bits, lo, hi); }

static uint32_t to_q31(float v) { return (uint32_t)fw_round_pow2f(v, Q31_BITS, 0, (int64_t)1 << 31); }

/* The same conversions of a float, without the RTS's float -> double call (fw_round.h). */
static int32_t to_fixed_f(float v, int bits, int32_t lo, int32_t hi) { return (int32_t)fw_round_pow2f(v, bits, lo, hi); }

/* The particles' positions (and velocities, with `velocities`) as Q16.16 in S.q16's planes, as
 * the fixed engine's FixedFmepfKernels::positions_q16. */
static void state_q16(const fw_fmepf *t, int velocities) {
  const float *planes[4];
  int p, i;
  planes[0] = t->x;
  planes[1] = t->y;
  planes[2] = t->vx;
  planes[3] = t->vy;
  for (p = 0; p < (velocities ? 4 : 2); ++p)
    for (i = 0; i < t->n; ++i) S.q16[p][i] = to_fixed_f(planes[p][i], Q16_BITS, INT32_MIN, INT32_MAX);
}

static float minf(float a, float b) { return b < a ? b : a; }
static float maxf(float a, float b) { return a < b ? b : a; }

/* ---- geometry ------------------------------------------------------------------------------- */

/* Top-left of the window centred at (cx, cy), clamped inside the frame (pixel centres are integers,
 * so a window of w pixels centred at cx starts at cx - (w - 1) / 2). */
static int clamp_start(double c, int win, int size) {
  /* floor(c - (win - 1) / 2 + 1/2) = floor((floor(2c) + 2 - win) / 2), in integers */
  int finite;
  const int64_t twice = fw_floor_pow2(c, 1, &finite);
  const int64_t start = fw_floor_half(twice + 2 - win);
  if (!finite) return c > 0.0 ? size - win : 0; /* +inf clamps high, as floor() would */
  if (start < 0) return 0;
  return (int)(start < size - win ? start : size - win);
}

static void window_top_left(const fw_fmepf *t, const hal_frame *f, double cx, double cy, int *x0, int *y0) {
  *x0 = clamp_start(cx, t->win_w, f->width);
  *y0 = clamp_start(cy, t->win_h, f->height);
}

/* ---- kernels as the fixed engine calls them ------------------------------------------------- */

static float weighted_centroid(const fw_fmepf *t, const hal_frame *f, int x0, int y0, int w, int h, float *cx,
                               float *cy) {
  weighted_centroid_result r;
  if (weighted_centroid_cn(f->uyvy, (int)f->pitch_bytes, x0, y0, w, h, BIN_SHIFT, t->fg_q15, &r) != 0) {
    *cx = (float)x0 + 0.5f * (float)(w - 1);
    *cy = (float)y0 + 0.5f * (float)(h - 1);
    return 0.0f;
  }
  *cx = fw_float_of_fixed(r.cx_q16, Q16_BITS);
  *cy = fw_float_of_fixed(r.cy_q16, Q16_BITS);
  return fw_float_of_fixed(r.total, Q15_BITS);
}

/* A particle's rho in Q15 as particle_weights takes it, [0, 32767] (the fixed engine converts the
 * float rho = q / 2^15 back with the same clamp: no float in between). */
static int16_t rho_of(int32_t q15) { return (int16_t)(q15 < 0 ? 0 : q15 > 32767 ? 32767 : q15); }

/* rho of the window at (x0, y0), Q15; -1 when the kernels cannot take it. */
static int32_t window_rho_q15(const fw_fmepf *t, const hal_frame *f, int x0, int y0) {
  if (hist_uv_uyvy(f->uyvy, (int)f->pitch_bytes, x0, y0, t->win_w, t->win_h, BIN_SHIFT, fw_hist,
                   fw_kernel_scratch) != 0)
    return -1;
  return bhattacharyya_q15(fw_hist, t->model_q15, FW_HIST_BINS, t->win_w * t->win_h, 0);
}

static void weigh_particles(fw_fmepf *t, float inv_two_sigma_sq) {
  int i;
  for (i = 0; i < t->n; ++i) {
    S.w_q31[i] = to_q31(t->w[i]);
  }
  particle_weights(S.rho_q15, t->n, to_fixed(inv_two_sigma_sq, Q8_BITS, 0, 32767), S.w_q31);
  for (i = 0; i < t->n; ++i) t->w[i] = fw_float_of_fixed(S.w_q31[i], Q31_BITS);
}

/* ---- Step 1 ----------------------------------------------------------------------------------- */

/* color_particle_core.cpp, reseed: the draws are quantized normals, the arithmetic around them
 * single-precision float as there (RTS calls, charged per particle with the work mark). */
static void reseed(fw_fmepf *t, float cx, float cy, float vx, float vy) {
  const float inv_n = 1.0f / (float)t->n;
  int i;
  for (i = 0; i < t->n; ++i) {
    t->x[i] = cx + TUNING_INIT_SIGMA_POS_PX * fw_rng64_quantized_gaussian(&t->rng);
    t->y[i] = cy + TUNING_INIT_SIGMA_POS_PX * fw_rng64_quantized_gaussian(&t->rng);
    t->vx[i] = vx + TUNING_INIT_SIGMA_VEL_PX * fw_rng64_quantized_gaussian(&t->rng);
    t->vy[i] = vy + TUNING_INIT_SIGMA_VEL_PX * fw_rng64_quantized_gaussian(&t->rng);
    t->w[i] = inv_n;
  }
  hal_work_done(HAL_WORK_RESEED, (uint32_t)t->n, 0);
}

static int imax(int a, int b) { return a > b ? a : b; }
static int imin(int a, int b) { return a < b ? a : b; }

/* The rectangle re-learning counts (the window grown by its surround margin, <= 31 px a side)
 * fits hist_uv_uyvy's pixel limit, so neither count below can fail. */
typedef char fw_fmepf_learn_rectangle_fits_the_histogram[(FW_FMEPF_MAX_WINDOW + 2 * (FW_FMEPF_MAX_WINDOW / 2)) *
                                                                  (FW_FMEPF_MAX_WINDOW + 2 * (FW_FMEPF_MAX_WINDOW / 2)) <=
                                                              HIST_UV_MAX_PIXELS
                                                          ? 1
                                                          : -1];

/* The model q (normalised UV counts of the window) and the foreground bin weights: a bin counts in
 * proportion to how much more of the window than of its surround ring it holds (uv_histogram.cpp,
 * foreground_bin_weights, with its surround penalty 3). The counts come from hist_uv_uyvy (the
 * ring's are the grown rectangle's minus the window's, the ring being that rectangle without the
 * window); the double arithmetic runs only for the bins the window holds (~10 of 256: a bin it
 * does not hold has p = 0, so weight 0 and model 0 by the reference's formula), and
 * fmepf_model_q15, which works bin by bin, takes those bins alone: the same bits as all 256 bins
 * through the float loop, without ~4000 RTS float additions and ~250 RTS square roots. */
static void learn_model(fw_fmepf *t, const hal_frame *f, double cx, double cy) {
  const int margin = imax(16, imax(t->win_w, t->win_h) / 2);
  double tt, ts;
  int x0, y0, b, k, used = 0, ox0, oy0, ox1, oy1;
  float mx, my;
  window_top_left(t, f, cx, cy, &x0, &y0);
  ox0 = imax(0, x0 - margin);
  oy0 = imax(0, y0 - margin);
  ox1 = imin(f->width, x0 + t->win_w + margin);
  oy1 = imin(f->height, y0 + t->win_h + margin);
  (void)hist_uv_uyvy(f->uyvy, (int)f->pitch_bytes, x0, y0, t->win_w, t->win_h, BIN_SHIFT, fw_hist, fw_kernel_scratch);
  (void)hist_uv_uyvy(f->uyvy, (int)f->pitch_bytes, ox0, oy0, ox1 - ox0, oy1 - oy0, BIN_SHIFT, fw_learn_hist,
                     fw_kernel_scratch);
  tt = (double)(t->win_w * t->win_h); /* every pixel of the window is counted once */
  ts = (double)((ox1 - ox0) * (oy1 - oy0)) - tt;
  for (b = 0; b < FW_HIST_BINS; ++b) {
    t->fg_q15[b] = 0;
    t->model_q15[b] = 0;
    if (fw_hist[b] != 0) S.used_bin[used++] = (uint16_t)b;
  }
  for (k = 0; k < used; ++k) {
    const int bin = S.used_bin[k];
    const double p = fw_hist[bin] / tt, s = ts > 0.0 ? (double)(fw_learn_hist[bin] - fw_hist[bin]) / ts : 0.0;
    const double wb = 1.0 - 3.0 * s / p; /* p > 0 */
    const float weight = (float)(wb > 0.0 ? wb : 0.0);
    t->fg_q15[bin] = (uint16_t)to_fixed(weight, Q15_BITS, 0, Q15_ONE); /* once per model, not per centroid */
    S.model[k] = (float)p;
  }
  fmepf_model_q15(S.model, used, S.model_q15);
  for (k = 0; k < used; ++k) t->model_q15[S.used_bin[k]] = S.model_q15[k];
  t->fg_total_init = weighted_centroid(t, f, x0, y0, t->win_w, t->win_h, &mx, &my);
  hal_work_done(HAL_WORK_LEARN_MODEL, (uint32_t)used, (uint32_t)(t->win_w * t->win_h));
}

int fw_fmepf_init(fw_fmepf *t, const hal_frame *frame, double cx, double cy, double w, double h, int particles,
                  double min_score, uint64_t seed) {
  const long ww = (long)fw_round_pow2(w, 0, 0, FW_FMEPF_MAX_WINDOW + 1); /* lround for w, h >= 0 (C89) */
  const long wh = (long)fw_round_pow2(h, 0, 0, FW_FMEPF_MAX_WINDOW + 1);
  t->ready = 0;
  t->win_w = ww > 2 ? (int)ww : 2;
  t->win_h = wh > 2 ? (int)wh : 2;
  if (t->win_w > FW_FMEPF_MAX_WINDOW || t->win_h > FW_FMEPF_MAX_WINDOW || frame->width < t->win_w ||
      frame->height < t->win_h || particles < 1 || particles > FW_MAX_PARTICLES)
    return 0;
  fw_rng64_seed(&t->rng, seed);
  if (!t->has_kernels) { /* the fixed kernel set of the reference is made at the first init */
    t->noise_state = 0x9E3779B9u;
    t->has_kernels = 1;
  }
  t->n = particles;
  t->min_score = (float)min_score;
  t->cx = cx;
  t->cy = cy;
  t->age = 0;
  t->misses = 0;
  t->roi_x = t->roi_y = t->roi_w = t->roi_h = 0;
  learn_model(t, frame, cx, cy);
  reseed(t, (float)cx, (float)cy, 0.0f, 0.0f);
  t->ready = 1;
  return 1;
}

/* ---- cloud statistics ------------------------------------------------------------------------- */

static void weighted_mean(const fw_fmepf *t, float *mx, float *my) {
  float x = 0.0f, y = 0.0f;
  int i;
  for (i = 0; i < t->n; ++i) {
    x += t->w[i] * t->x[i];
    y += t->w[i] * t->y[i];
  }
  *mx = x;
  *my = y;
}

/* What 4a reads of the propagated cloud: its weighted mean, standard deviations and mean speed,
 * in integer arithmetic (particle_moments.h: Q16.16 positions, Q31 weights), as the fixed
 * engine's FixedFmepfKernels::cloud_statistics. Computed once per frame (the cloud does not move
 * while the ROI widens). */
typedef struct cloud_stats {
  float mx, my, sx, sy, speed;
} cloud_stats;

static void cloud_statistics(const fw_fmepf *t, cloud_stats *c) {
  particle_moments m;
  int i;
  state_q16(t, 1);
  for (i = 0; i < t->n; ++i) S.w_q31[i] = to_q31(t->w[i]);
  (void)particle_cloud_moments_cn(S.q16[0], S.q16[1], S.q16[2], S.q16[3], S.w_q31, t->n, &m); /* n checked at init */
  c->mx = fw_float_of_fixed(m.mean_x_q16, Q16_BITS);
  c->my = fw_float_of_fixed(m.mean_y_q16, Q16_BITS);
  c->sx = fw_float_of_fixed(m.std_x_q8, Q8_BITS);
  c->sy = fw_float_of_fixed(m.std_y_q8, Q8_BITS);
  c->speed = fw_float_of_fixed(m.speed_q16, Q16_BITS);
}

/* ---- Steps 2, 4a ------------------------------------------------------------------------------ */

static void propagate(fw_fmepf *t) {
  float *planes[4];
  int p, i;
  planes[0] = t->x;
  planes[1] = t->y;
  planes[2] = t->vx;
  planes[3] = t->vy;
  rng64_skip_gaussians(&t->rng, 4 * t->n); /* the reference's float draws (its kernels ignore them) */
  state_q16(t, 1);
  propagate_cv(S.q16[0], S.q16[1], S.q16[2], S.q16[3], t->n, to_fixed(TUNING_SIGMA_POS_PX, Q8_BITS, 0, 32767),
               to_fixed(TUNING_SIGMA_VEL_PX, Q8_BITS, 0, 32767), &t->noise_state);
  for (p = 0; p < 4; ++p)
    for (i = 0; i < t->n; ++i) planes[p][i] = fw_float_of_fixed(S.q16[p][i], Q16_BITS);
}

static void region_of_interest(const fw_fmepf *t, const hal_frame *f, const cloud_stats *c, float scale, int *rx,
                               int *ry, int *rw, int *rh) {
  const float mx = c->mx, my = c->my, sx = c->sx * TUNING_FMEPF_CLOUD_SIGMAS, sy = c->sy * TUNING_FMEPF_CLOUD_SIGMAS;
  float margin, half_x, half_y;
  int lo_x, lo_y, hi_x, hi_y;
  margin = TUNING_FMEPF_MIN_MARGIN_PX + TUNING_FMEPF_VELOCITY_GAIN * c->speed +
           TUNING_FMEPF_MISS_GROWTH_PX * (float)t->misses;
  if (t->age < TUNING_FMEPF_ACQUIRE_FRAMES) margin += TUNING_FMEPF_ACQUIRE_MARGIN_PX;
  margin = minf(margin * scale, TUNING_FMEPF_MAX_MARGIN_PX);
  half_x = minf(maxf(sx, margin), TUNING_FMEPF_MAX_MARGIN_PX);
  half_y = minf(maxf(sy, margin), TUNING_FMEPF_MAX_MARGIN_PX);
  window_top_left(t, f, mx - half_x, my - half_y, &lo_x, &lo_y);
  window_top_left(t, f, mx + half_x, my + half_y, &hi_x, &hi_y);
  *rx = lo_x;
  *ry = lo_y;
  *rw = hi_x - lo_x + t->win_w;
  *rh = hi_y - lo_y + t->win_h;
}

/* ---- 4b with Step 3 -------------------------------------------------------------------------- */

/* roi_match over the whole ROI in bands of position rows whose score map fits fw_score_map; each
 * particle whose window lies in a band takes its rho from that band into S.rho (the score map
 * holds the very coefficient its window's histogram gives), the others get -1. Returns the best
 * window (ties: first in raster order, as one call over the whole ROI). */
static roi_match_result match_roi(fw_fmepf *t, const hal_frame *f, uint8_t *l2, uint32_t l2_bytes,
                                  uint32_t *positions) {
  const int nx = t->roi_w - t->win_w + 1, ny = t->roi_h - t->win_h + 1;
  const int band = FW_SCORE_MAP_POSITIONS / nx;
  roi_match_result best, part;
  const uint8_t *pixels;
  int py0, i, bx, bw, in_l2, pitch, ox, oy;
  best.x0 = t->roi_x;
  best.y0 = t->roi_y;
  best.rho_q15 = 0;
  best.acc = -1;
  *positions = (uint32_t)nx * (uint32_t)ny;
  for (i = 0; i < t->n; ++i) {
    window_top_left(t, f, t->x[i], t->y[i], &S.x0[i], &S.y0[i]);
    S.rho_q15[i] = -1; /* not in a band (yet) */
  }
  /* The ROI into L2 by EDMA when it fits the window buffer (always, but for widened ROIs); else
   * the kernels read it in DDR2. x from an even pixel, so the copy starts on a UYVY pair. */
  bx = t->roi_x & ~1;
  bw = (t->roi_x + t->roi_w - bx + 1) & ~1;
  in_l2 = l2 && (long)2 * bw * t->roi_h <= (long)l2_bytes && bx + bw <= f->width;
  pixels = in_l2 ? l2 : f->uyvy;
  pitch = in_l2 ? 2 * bw : (int)f->pitch_bytes;
  ox = in_l2 ? bx : 0;
  oy = in_l2 ? t->roi_y : 0;
  if (in_l2) {
    fw_dma_rect(0, f, bx, t->roi_y, bw, t->roi_h, l2);
    hal_edma_wait(0);
  }
  for (py0 = 0; py0 < ny; py0 += band) {
    const int rows = py0 + band <= ny ? band : ny - py0;
    if (roi_match(pixels, pitch, t->roi_x - ox, t->roi_y + py0 - oy, t->roi_w, rows + t->win_h - 1, t->win_w,
                  t->win_h, BIN_SHIFT, t->model_q15, fw_score_map, &part, fw_kernel_scratch) != 0)
      continue; /* cannot happen: fw_fmepf_init bounds the window, the ROI lies in the frame */
    part.x0 += ox;
    part.y0 += oy;
    if (part.acc > best.acc) best = part;
    for (i = 0; i < t->n; ++i) {
      const int px = S.x0[i] - t->roi_x, py = S.y0[i] - t->roi_y - py0;
      if (px >= 0 && px < nx && py >= 0 && py < rows) S.rho_q15[i] = rho_of(fw_score_map[py * nx + px]);
    }
  }
  if (best.acc < 0) best.acc = 0;
  return best;
}

/* Step 3 for the particles outside the final ROI: their own histogram. Returns how many. */
static uint32_t rho_outside_roi(const fw_fmepf *t, const hal_frame *f) {
  uint32_t outside = 0;
  int i;
  for (i = 0; i < t->n; ++i)
    if (S.rho_q15[i] < 0) {
      const int32_t r = window_rho_q15(t, f, S.x0[i], S.y0[i]);
      S.rho_q15[i] = rho_of(r < 0 ? 0 : r);
      ++outside;
    }
  return outside;
}

static float foreground_ratio_uncapped(const fw_fmepf *t, const hal_frame *f, int x0, int y0) {
  float cx, cy;
  if (!(t->fg_total_init > 0.0f)) return 1.0f;
  return weighted_centroid(t, f, x0, y0, t->win_w, t->win_h, &cx, &cy) / t->fg_total_init;
}

/* ---- 4c, 4d ----------------------------------------------------------------------------------- */

static void refine_centre(const fw_fmepf *t, const hal_frame *f, int x0, int y0, int grow, double *cx, double *cy) {
  const int rx0 = imax(0, x0 - grow), ry0 = imax(0, y0 - grow);
  const int rx1 = imin(f->width, x0 - grow + t->win_w + 2 * grow), ry1 = imin(f->height, y0 - grow + t->win_h + 2 * grow);
  float fx = 0.0f, fy = 0.0f;
  (void)weighted_centroid(t, f, rx0, ry0, rx1 - rx0, ry1 - ry0, &fx, &fy);
  *cx = fx;
  *cy = fy;
}

/* 4d: the squared distances in UQ23.8 from the Q16.16 positions (particle_moments.h), as the fixed
 * engine's FixedFmepfKernels::squared_distances; its floats d2_q8 / 2^8 are exact (d2_q8 < 2^24),
 * so distance_weights gets the same UQ23.8 in both. The reseed gate sqrt(nearest) > gate is
 * nearest > gate^2 on those exact values. */
#define RESEED_GATE_SQ_Q8 ((int32_t)(TUNING_FMEPF_RESEED_GATE_PX * TUNING_FMEPF_RESEED_GATE_PX * 256.0f))

static void reform_around(fw_fmepf *t, double mx, double my) {
  int32_t nearest;
  float inv_two_sigma_sq;
  int i;
  state_q16(t, 0);
  nearest = particle_squared_distances_cn(S.q16[0], S.q16[1], t->n, to_fixed(mx, Q16_BITS, INT32_MIN, INT32_MAX),
                                          to_fixed(my, Q16_BITS, INT32_MIN, INT32_MAX), S.d2_q8);
  if (nearest > RESEED_GATE_SQ_Q8) {
    reseed(t, (float)mx, (float)my, (float)(mx - t->cx), (float)(my - t->cy));
    return;
  }
  inv_two_sigma_sq = 1.0f / (2.0f * TUNING_FMEPF_MATCH_SIGMA_PX * TUNING_FMEPF_MATCH_SIGMA_PX);
  for (i = 0; i < t->n; ++i) S.w_q31[i] = to_q31(t->w[i]);
  distance_weights_cn(S.d2_q8, t->n, (uint32_t)to_fixed(inv_two_sigma_sq, Q12_BITS, 0, 65535), S.w_q31);
  for (i = 0; i < t->n; ++i) t->w[i] = fw_float_of_fixed(S.w_q31[i], Q31_BITS);
}

/* ---- Step 5 ----------------------------------------------------------------------------------- */

static void resample(fw_fmepf *t) {
  float *planes[4];
  uint16_t u0;
  int p, j;
  planes[0] = t->x;
  planes[1] = t->y;
  planes[2] = t->vx;
  planes[3] = t->vy;
  { /* floor(u * 2^16) in [0, 65535] */
    int finite;
    const int64_t u = fw_floor_pow2(fw_rng64_uniform(&t->rng), Q16_BITS, &finite);
    u0 = (uint16_t)(u < 0 ? 0 : u > 65535 ? 65535 : u);
  }
  for (j = 0; j < t->n; ++j) S.w_q31[j] = to_q31(t->w[j]);
  resample_q31(S.w_q31, t->n, &u0, 0, S.parent);
  for (p = 0; p < 4; ++p) {
    memcpy(S.tmp, planes[p], (size_t)t->n * sizeof(float));
    for (j = 0; j < t->n; ++j) planes[p][j] = S.tmp[S.parent[j]];
  }
  {
    const float uniform = 1.0f / (float)t->n; /* one division, not one per particle */
    for (j = 0; j < t->n; ++j) t->w[j] = uniform;
  }
}

/* ---- one frame -------------------------------------------------------------------------------- */

fw_fmepf_result fw_fmepf_update(fw_fmepf *t, const hal_frame *f, uint8_t *l2, uint32_t l2_bytes) {
  fw_fmepf_result result;
  roi_match_result match;
  cloud_stats cloud;
  float score = 0.0f, scale = 1.0f, inv_two_sigma_sq;
  uint32_t positions = 0, tried = 0;
  int pass;
  result.cx = t->cx;
  result.cy = t->cy;
  result.score = 0.0;
  result.valid = 0;
  if (!t->ready || f->width < t->win_w || f->height < t->win_h) return result;
  propagate(t); /* Step 2 */
  cloud_statistics(t, &cloud);
  hal_work_done(HAL_WORK_PROPAGATION, (uint32_t)t->n, 0);
  for (pass = 0;; ++pass) { /* 4a-4b, widened while weak or on the ROI's inner border */
    int wx, wy, ww, wh, on_inner_border;
    float rho;
    region_of_interest(t, f, &cloud, scale, &t->roi_x, &t->roi_y, &t->roi_w, &t->roi_h);
    match = match_roi(t, f, l2, l2_bytes, &positions); /* also Step 3's rho of the particles in this ROI */
    tried += positions;
    rho = fw_float_of_fixed(match.rho_q15, Q15_BITS);
    score = minf(rho, minf(1.0f, foreground_ratio_uncapped(t, f, match.x0, match.y0)));
    on_inner_border = (match.x0 == t->roi_x && t->roi_x > 0) || (match.y0 == t->roi_y && t->roi_y > 0) ||
                      (match.x0 == t->roi_x + t->roi_w - t->win_w && t->roi_x + t->roi_w < f->width) ||
                      (match.y0 == t->roi_y + t->roi_h - t->win_h && t->roi_y + t->roi_h < f->height);
    if ((score >= t->min_score && !on_inner_border) || pass >= TUNING_FMEPF_MAX_EXPANSIONS) break;
    region_of_interest(t, f, &cloud, 1e6f, &wx, &wy, &ww, &wh);
    if (wx == t->roi_x && wy == t->roi_y && ww == t->roi_w && wh == t->roi_h) break;
    scale *= TUNING_FMEPF_EXPANSION_FACTOR;
  }
  hal_work_done(HAL_WORK_ROI_MATCH, tried, (uint32_t)(t->win_w * t->win_h));
  /* Step 3 from the final ROI's score map; the particles outside it get their own histogram */
  inv_two_sigma_sq = 1.0f / (2.0f * TUNING_LIKELIHOOD_SIGMA * TUNING_LIKELIHOOD_SIGMA);
  { /* size: the pixels histogrammed per particle, on average (only those outside the ROI are) */
    const uint32_t pixels = rho_outside_roi(t, f) * (uint32_t)(t->win_w * t->win_h);
    hal_work_done(HAL_WORK_WEIGHTING, (uint32_t)t->n, (pixels + (uint32_t)t->n - 1u) / (uint32_t)t->n);
  }
  weigh_particles(t, inv_two_sigma_sq);
  ++t->age;
  result.score = score;
  if (score >= t->min_score) {
    double cx, cy;
    int it, cx0, cy0;
    refine_centre(t, f, match.x0, match.y0, TUNING_FMEPF_CENTROID_GROW_PX, &cx, &cy); /* 4c */
    for (it = 0; it < TUNING_FMEPF_CENTROID_ITERATIONS; ++it) {
      int wx, wy, settled;
      double nx, ny;
      window_top_left(t, f, cx, cy, &wx, &wy);
      refine_centre(t, f, wx, wy, TUNING_FMEPF_CENTROID_GROW_PX, &nx, &ny);
      settled = (nx - cx) * (nx - cx) + (ny - cy) * (ny - cy) < 0.05 * 0.05; /* moved < 0.05 px */
      cx = nx;
      cy = ny;
      if (settled) break;
    }
    reform_around(t, cx, cy); /* 4d */
    t->cx = cx;
    t->cy = cy;
    window_top_left(t, f, cx, cy, &cx0, &cy0);
    if (foreground_ratio_uncapped(t, f, cx0, cy0) > TUNING_FMEPF_RELEARN_RATIO) learn_model(t, f, cx, cy);
    hal_work_done(HAL_WORK_CENTROID, (uint32_t)(it + 2), (uint32_t)((t->win_w + 4) * (t->win_h + 4)));
    t->misses = 0;
    result.valid = 1;
  } else {
    float mx, my;
    ++t->misses;
    weighted_mean(t, &mx, &my);
    t->cx = mx;
    t->cy = my;
  }
  resample(t); /* Step 5 */
  hal_work_done(HAL_WORK_RESAMPLING, (uint32_t)t->n, 0);
  result.cx = t->cx;
  result.cy = t->cy;
  return result;
}
