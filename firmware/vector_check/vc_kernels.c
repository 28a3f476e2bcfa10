/* vc_kernels.h: per kernel, the call of both forms on one set of inputs (committed or random),
 * the byte comparison, and the cycle model's plan for the same sizes. */
#include "firmware/vector_check/vc_kernels.h"

#include <stdlib.h>
#include <string.h>

#include "dsp_kernels/cycle_model/fmepf_plans.h"
#include "dsp_kernels/cycle_model/recognition_plans.h"
#include "dsp_kernels/fmepf/bhattacharyya.h"
#include "dsp_kernels/fmepf/fmepf_model.h"
#include "dsp_kernels/fmepf/hist_uv_uyvy.h"
#include "dsp_kernels/fmepf/particle_weights.h"
#include "dsp_kernels/fmepf/propagate_cv.h"
#include "dsp_kernels/fmepf/resample_q31.h"
#include "dsp_kernels/fmepf/roi_match.h"
#include "dsp_kernels/recognition/box_counts.h"
#include "dsp_kernels/recognition/class_map_uyvy.h"
#include "firmware/vector_check/vc_clock.h"

const char *const vc_kernel_names[VC_KERNELS] = {"hist_uv_uyvy", "bhattacharyya", "roi_match",
                                                 "particle_weights", "resample", "propagate_cv",
                                                 "class_map_uyvy", "box_counts_rows"};

/* ---- the inputs of one call, whatever their source ---------------------------------------- */
typedef struct call_inputs {
  const unsigned char *frame;
  const uint16_t *hist;
  const int16_t *model_q15, *rho_q15;
  const uint32_t *weights;
  const uint16_t *u_q16;
  const int32_t *state[4];
  uint32_t rng_state;
  long p[8]; /* kernel parameters in the order of the calls below */
} call_inputs;

/* Output buffers of one form: one block, 8-byte aligned, poisoned before the call. */
typedef struct call_outputs {
  unsigned char *bytes;
  unsigned long size;
  int status;
} call_outputs;

static void *alloc_aligned(unsigned long n)
{
  void *p = malloc(n + 8);
  if (p) memset(p, 0xA5, n + 8);
  return p;
}

static unsigned long nbins_of(long shift) { return (unsigned long)((256 >> shift) * (256 >> shift)); }

static unsigned long lap(unsigned long start) { return VC_CLOCK() - start; }

/* Runs kernel k in one form on `in`; fills `out` (allocated here); returns its TSCL cycles. */
static unsigned long call_kernel(int k, int intrinsic, const call_inputs *in, call_outputs *out)
{
  unsigned long t0 = 0, cycles = 0;
  out->status = -1;
  out->bytes = 0;
  out->size = 0;
  switch (k) {
    case 0: { /* hist_uv_uyvy: stride x0 y0 w h bin_shift */
      const unsigned long nb = nbins_of(in->p[5]);
      uint16_t *scratch = (uint16_t *)alloc_aligned(8 * nb);
      out->size = 2 * nb;
      out->bytes = (unsigned char *)alloc_aligned(out->size);
      if (!scratch || !out->bytes) break;
      t0 = VC_CLOCK();
      out->status = (intrinsic ? hist_uv_uyvy : hist_uv_uyvy_cn)(in->frame, (int)in->p[0], (int)in->p[1], (int)in->p[2],
                                                                 (int)in->p[3], (int)in->p[4], (int)in->p[5],
                                                                 (uint16_t *)out->bytes, scratch);
      cycles = lap(t0);
      free(scratch);
      break;
    }
    case 1: { /* bhattacharyya: nbins total */
      int32_t *rho_acc;
      out->size = 8;
      out->bytes = (unsigned char *)alloc_aligned(out->size);
      if (!out->bytes) break;
      rho_acc = (int32_t *)(void *)out->bytes;
      t0 = VC_CLOCK();
      rho_acc[0] = (intrinsic ? bhattacharyya_q15 : bhattacharyya_q15_cn)(in->hist, in->model_q15, (int)in->p[0],
                                                                          (int)in->p[1], &rho_acc[1]);
      cycles = lap(t0);
      out->status = rho_acc[0] < 0 ? -1 : 0;
      break;
    }
    case 2: { /* roi_match: stride roi_x0 roi_y0 roi_w roi_h win_w win_h bin_shift */
      const unsigned long positions = (unsigned long)((in->p[3] - in->p[5] + 1) * (in->p[4] - in->p[6] + 1));
      uint16_t *scratch = (uint16_t *)alloc_aligned(12 * nbins_of(in->p[7]));
      roi_match_result best;
      out->size = 16 + 2 * positions;
      out->bytes = (unsigned char *)alloc_aligned(out->size);
      if (!scratch || !out->bytes) break;
      t0 = VC_CLOCK();
      out->status = (intrinsic ? roi_match : roi_match_cn)(in->frame, (int)in->p[0], (int)in->p[1], (int)in->p[2],
                                                           (int)in->p[3], (int)in->p[4], (int)in->p[5], (int)in->p[6],
                                                           (int)in->p[7], in->model_q15,
                                                           (int16_t *)(void *)(out->bytes + 16), &best, scratch);
      cycles = lap(t0);
      memcpy(out->bytes, &best.x0, 4);
      memcpy(out->bytes + 4, &best.y0, 4);
      memcpy(out->bytes + 8, &best.rho_q15, 4);
      memcpy(out->bytes + 12, &best.acc, 4);
      free(scratch);
      break;
    }
    case 3: { /* particle_weights: n k_q8; the weights in place */
      out->size = 4 * (unsigned long)in->p[0];
      out->bytes = (unsigned char *)alloc_aligned(out->size);
      if (!out->bytes) break;
      memcpy(out->bytes, in->weights, out->size);
      t0 = VC_CLOCK();
      out->status = (intrinsic ? particle_weights : particle_weights_cn)(in->rho_q15, (int)in->p[0], (int)in->p[1],
                                                                         (uint32_t *)(void *)out->bytes);
      cycles = lap(t0);
      break;
    }
    case 4: { /* resample: n u_stride */
      out->size = 2 * (unsigned long)in->p[0];
      out->bytes = (unsigned char *)alloc_aligned(out->size);
      if (!out->bytes) break;
      t0 = VC_CLOCK();
      out->status = (intrinsic ? resample_q31 : resample_q31_cn)(in->weights, (int)in->p[0], in->u_q16, (int)in->p[1],
                                                                 (uint16_t *)(void *)out->bytes);
      cycles = lap(t0);
      break;
    }
    case 5: { /* propagate_cv: n sigma_pos_q8 sigma_vel_q8; x y vx vy and the state in place */
      const unsigned long n = (unsigned long)in->p[0];
      int32_t *s;
      uint32_t state = in->rng_state;
      int j;
      out->size = 16 * n + 4;
      out->bytes = (unsigned char *)alloc_aligned(out->size);
      if (!out->bytes) break;
      s = (int32_t *)(void *)out->bytes;
      for (j = 0; j < 4; ++j) memcpy(s + j * n, in->state[j], 4 * n);
      t0 = VC_CLOCK();
      out->status = (intrinsic ? propagate_cv : propagate_cv_cn)(s, s + n, s + 2 * n, s + 3 * n, (int)n, (int)in->p[1],
                                                                 (int)in->p[2], &state);
      cycles = lap(t0);
      memcpy(s + 4 * n, &state, 4);
      break;
    }
    case 6: { /* class_map_uyvy: stride x0 y0 w h mask_stride box_u box_v (lo | hi << 8 each) */
      uint8_t box[4];
      box[0] = (uint8_t)(in->p[6] & 0xFF);
      box[1] = (uint8_t)(in->p[6] >> 8);
      box[2] = (uint8_t)(in->p[7] & 0xFF);
      box[3] = (uint8_t)(in->p[7] >> 8);
      out->size = (unsigned long)(in->p[5] * in->p[4]);
      out->bytes = (unsigned char *)alloc_aligned(out->size);
      if (!out->bytes) break;
      t0 = VC_CLOCK();
      out->status = (intrinsic ? class_map_uyvy : class_map_uyvy_cn)(in->frame, (int)in->p[0], (int)in->p[1],
                                                                     (int)in->p[2], (int)in->p[3], (int)in->p[4], box,
                                                                     out->bytes, (int)in->p[5]);
      cycles = lap(t0);
      break;
    }
    case 7: { /* box_counts_rows: map_stride w y_from y_to counts_stride; the table (state[0]) in place */
      out->size = 4 * (unsigned long)(in->p[4] * (in->p[3] + 1));
      out->bytes = (unsigned char *)alloc_aligned(out->size);
      if (!out->bytes) break;
      memcpy(out->bytes, in->state[0], out->size);
      t0 = VC_CLOCK();
      out->status = (intrinsic ? box_counts_rows : box_counts_rows_cn)(in->frame, (int)in->p[0], (int)in->p[1],
                                                                       (int)in->p[2], (int)in->p[3],
                                                                       (int32_t *)(void *)out->bytes, (int)in->p[4]);
      cycles = lap(t0);
      break;
    }
    default:
      break;
  }
  return cycles;
}

/* The cycle model's prediction of the intrinsic call on these inputs (data-dependent work taken
 * from the inputs or, for resample, from the parents it produced). */
static unsigned long model_cycles(int k, const call_inputs *in, const call_outputs *out)
{
  c64x_kernel_plan plan;
  unsigned long b, nonzero = 0;
  switch (k) {
    case 0: cm_hist_uv_uyvy_plan((int)in->p[1], (unsigned)in->p[3], (unsigned)in->p[4], (unsigned)in->p[5], &plan); break;
    case 1:
      if (in->p[1] > 0) cm_bhattacharyya_q15_plan((unsigned)in->p[0], &plan);
      else cm_bhattacharyya_acc_plan((unsigned)in->p[0], &plan);
      break;
    case 2:
      for (b = 0; b < nbins_of(in->p[7]); ++b) nonzero += in->model_q15[b] != 0;
      cm_roi_match_plan((int)in->p[1], (unsigned)in->p[3], (unsigned)in->p[4], (unsigned)in->p[5], (unsigned)in->p[6],
                        (unsigned)in->p[7], (unsigned)nonzero,
                        cm_roi_match_dense_max_updates((unsigned)in->p[3], (unsigned)in->p[4], (unsigned)in->p[5],
                                                       (unsigned)in->p[6]),
                        &plan);
      break;
    case 3: cm_particle_weights_plan((unsigned)in->p[0], &plan); break;
    case 4: {
      const uint16_t *parent = (const uint16_t *)(const void *)out->bytes;
      cm_resample_q31_plan((unsigned)in->p[0], out->status == 0 ? parent[in->p[0] - 1] : 0, &plan);
      break;
    }
    case 5: cm_propagate_cv_plan((unsigned)in->p[0], &plan); break;
    case 6: cm_class_map_uyvy_plan((int)in->p[1], (unsigned)in->p[3], (unsigned)in->p[4], &plan); break;
    default: cm_box_counts_rows_plan((unsigned)in->p[1], (unsigned)(in->p[3] - in->p[2]), &plan); break;
  }
  return c64x_plan_cycles(&plan).modelled;
}

/* Both forms on `in`: 1 when they agree byte for byte (status included); the outputs kept in
 * *natural for the caller's comparison with expected bytes, freed by the caller. */
static int both_forms(int k, const call_inputs *in, call_outputs *natural, vc_result *r)
{
  call_outputs intrinsic;
  int same;
  r->cycles_cn = call_kernel(k, 0, in, natural);
  r->cycles_i = call_kernel(k, 1, in, &intrinsic);
  same = natural->bytes && intrinsic.bytes && natural->status == intrinsic.status &&
         memcmp(natural->bytes, intrinsic.bytes, natural->size) == 0;
  r->model = natural->bytes ? model_cycles(k, in, natural) : 0;
  if (!same) strcpy(r->why, "the intrinsic form differs from natural C");
  free(intrinsic.bytes);
  return same;
}

static int kernel_index(const char *name)
{
  int k;
  for (k = 0; k < VC_KERNELS; ++k)
    if (strcmp(vc_kernel_names[k], name) == 0) return k;
  return -1;
}

/* ---- committed vectors ---------------------------------------------------------------------- */
static const char *const param_names[VC_KERNELS][8] = {
    {"stride", "x0", "y0", "w", "h", "bin_shift", 0, 0},
    {"nbins", "total", 0, 0, 0, 0, 0, 0},
    {"stride", "roi_x0", "roi_y0", "roi_w", "roi_h", "win_w", "win_h", "bin_shift"},
    {"n", "k_q8", 0, 0, 0, 0, 0, 0},
    {"n", "u_stride", 0, 0, 0, 0, 0, 0},
    {"n", "sigma_pos_q8", "sigma_vel_q8", 0, 0, 0, 0, 0},
    {"stride", "x0", "y0", "w", "h", "mask_stride", "box_u", "box_v"},
    {"map_stride", "w", "y_from", "y_to", "counts_stride", 0, 0, 0},
};
/* The expected arrays, in the order call_kernel lays out its output block. */
static const char *const expected_names[VC_KERNELS][5] = {
    {"hist", 0, 0, 0, 0},
    {"rho_q15_acc", 0, 0, 0, 0},
    {"best_x0_y0_rho_acc", "score_map_q15", 0, 0, 0},
    {"w_q31", 0, 0, 0, 0},
    {"parent", 0, 0, 0, 0},
    {"x_q16_out", "y_q16_out", "vx_q16_out", "vy_q16_out", "rng_state_out"},
    {"map", 0, 0, 0, 0},
    {"counts", 0, 0, 0, 0},
};

int vc_run_case(const vc_case *c, vc_result *r)
{
  const int k = kernel_index(c->kernel);
  call_inputs in;
  call_outputs natural;
  void *copies[8];
  int n_copies = 0, ok = 1, i, status = 0;
  unsigned long offset = 0;
  memset(r, 0, sizeof *r);
  memset(&in, 0, sizeof in);
  if (k < 0) {
    printf("vector_check: unknown kernel %s\n", c->kernel);
    return -1;
  }
  for (i = 0; i < 8 && param_names[k][i]; ++i) in.p[i] = vc_param(c, param_names[k][i], &ok);
  if (!ok) return -1;
#define COPY(field, type, name, pad) \
  ((copies[n_copies] = vc_array_copy(c, name, pad, 0)) != 0 ? (in.field = (type)copies[n_copies++], 1) : 0)
  switch (k) {
    case 0: ok = COPY(frame, const unsigned char *, "frame", 0); break;
    case 1: ok = COPY(hist, const uint16_t *, "hist", 0) && COPY(model_q15, const int16_t *, "model_q15", 0); break;
    case 2: ok = COPY(frame, const unsigned char *, "frame", 0) && COPY(model_q15, const int16_t *, "model_q15", 0); break;
    case 3: ok = COPY(rho_q15, const int16_t *, "rho_q15", 0) && COPY(weights, const uint32_t *, "prior_q31", 0); break;
    case 4: ok = COPY(weights, const uint32_t *, "w_q31", 0) && COPY(u_q16, const uint16_t *, "u_q16", 0); break;
    case 6: ok = COPY(frame, const unsigned char *, "frame", 0); break;
    case 7: ok = COPY(frame, const unsigned char *, "map", 0) && COPY(state[0], const int32_t *, "counts_in", 0); break;
    default: { /* propagate_cv */
      const unsigned char *state = vc_array_at(c, "rng_state", 0);
      ok = COPY(state[0], const int32_t *, "x_q16", 0) && COPY(state[1], const int32_t *, "y_q16", 0) &&
           COPY(state[2], const int32_t *, "vx_q16", 0) && COPY(state[3], const int32_t *, "vy_q16", 0) && state != 0;
      if (state) memcpy(&in.rng_state, state, 4);
      break;
    }
  }
#undef COPY
  if (ok) {
    r->pass = both_forms(k, &in, &natural, r);
    for (i = 0; r->pass && i < 5 && expected_names[k][i]; ++i) { /* and the committed bytes */
      unsigned long n = 0;
      const unsigned char *want = vc_array_at(c, expected_names[k][i], &n);
      if (!want || offset + n > natural.size || memcmp(natural.bytes + offset, want, n) != 0) {
        r->pass = 0;
        sprintf(r->why, "%.60s differs from the committed bytes", expected_names[k][i]);
      }
      offset += n;
    }
    if (r->pass && offset != natural.size) {
      r->pass = 0;
      strcpy(r->why, "output size differs from the committed arrays");
    }
    free(natural.bytes);
  } else {
    status = -1;
  }
  for (i = 0; i < n_copies; ++i) free(copies[i]);
  return status;
}

/* ---- seeded random cases -------------------------------------------------------------------- */
static unsigned long rng_next(unsigned long *s)
{
  *s = (*s * 1664525UL + 1013904223UL) & 0xFFFFFFFFUL;
  return *s >> 8;
}
static long rng_range(unsigned long *s, long lo, long hi)
{
  return hi <= lo ? lo : lo + (long)(rng_next(s) % (unsigned long)(hi - lo + 1));
}

/* A frame of noise with one block of a colour the noise never has (so windows hold few bins). */
static unsigned char *random_frame(unsigned long *s, int width, int height)
{
  unsigned char *f = (unsigned char *)alloc_aligned((unsigned long)(2 * width * height) + 8);
  int x, y, bx, by, bw, bh;
  if (!f) return 0;
  for (x = 0; x < 2 * width * height + 8; ++x) f[x] = (unsigned char)rng_range(s, 90, 160);
  bw = (int)rng_range(s, 1, width / 2 + 1);
  bh = (int)rng_range(s, 1, height / 2 + 1);
  bx = (int)rng_range(s, 0, width - bw);
  by = (int)rng_range(s, 0, height - bh);
  for (y = by; y < by + bh; ++y)
    for (x = bx & ~1; x < bx + bw; x += 2) {
      f[y * 2 * width + 2 * x] = (unsigned char)rng_range(s, 30, 36);
      f[y * 2 * width + 2 * x + 2] = (unsigned char)rng_range(s, 200, 206);
    }
  return f;
}

/* A Q15 model: the normalized histogram of a window of the frame, or (one case in four) a few
 * random bins, so that both roi_match forms (sparse and dense) run. */
static int16_t *random_model(unsigned long *s, const unsigned char *frame, int width, int height, int shift)
{
  const unsigned long nb = nbins_of(shift);
  int16_t *m = (int16_t *)alloc_aligned(2 * nb);
  float *q = (float *)malloc(4 * nb);
  uint16_t *hist = (uint16_t *)alloc_aligned(2 * nb);
  unsigned long b;
  if (!m || !q || !hist) {
    free(m), free(q), free(hist);
    return 0;
  }
  if (rng_range(s, 0, 3) == 0) {
    const long picks = rng_range(s, 0, 20);
    long i;
    for (b = 0; b < nb; ++b) q[b] = 0.0f;
    for (i = 0; i < picks; ++i) q[rng_next(s) % nb] += 1.0f / (float)(picks > 0 ? picks : 1);
  } else {
    const int w = (int)rng_range(s, 1, width), h = (int)rng_range(s, 1, height);
    const int x0 = (int)rng_range(s, 0, width - w), y0 = (int)rng_range(s, 0, height - h);
    hist_uv_uyvy_cn(frame, 2 * width, x0, y0, w, h, shift, hist, 0);
    for (b = 0; b < nb; ++b) q[b] = (float)hist[b] / (float)(w * h);
  }
  fmepf_model_q15(q, (int)nb, m);
  free(q);
  free(hist);
  return m;
}

unsigned long vc_random_cases(int k, unsigned long cases, unsigned long seed, long *first_bad)
{
  unsigned long s = seed * 2654435761UL + (unsigned long)k, c, bad = 0;
  *first_bad = -1;
  for (c = 0; c < cases; ++c) {
    call_inputs in;
    call_outputs natural;
    vc_result r;
    void *owned[6];
    int n_owned = 0, i;
    memset(&in, 0, sizeof in);
    memset(owned, 0, sizeof owned);
    switch (k) {
      case 0: {
        const int width = 2 * (int)rng_range(&s, 2, 40), height = (int)rng_range(&s, 1, 30);
        in.p[5] = rng_range(&s, 2, 6);
        in.p[3] = rng_range(&s, 1, width);
        in.p[4] = rng_range(&s, 1, height);
        in.p[1] = rng_range(&s, 0, width - in.p[3]);
        in.p[2] = rng_range(&s, 0, height - in.p[4]);
        in.p[0] = 2 * width;
        in.frame = (const unsigned char *)(owned[n_owned++] = random_frame(&s, width, height));
        break;
      }
      case 1: {
        const int shift = (int)rng_range(&s, 2, 6);
        const unsigned long nb = nbins_of(shift);
        unsigned char *frame = random_frame(&s, 32, 16);
        uint16_t *hist = (uint16_t *)alloc_aligned(2 * nb);
        unsigned long b;
        owned[n_owned++] = frame;
        owned[n_owned++] = hist;
        in.p[0] = (long)nb;
        in.p[1] = rng_range(&s, -2, 4095);
        for (b = 0; hist && b < nb; ++b) hist[b] = (uint16_t)(rng_range(&s, 0, 3) == 0 ? rng_range(&s, 0, 4095) : 0);
        in.hist = hist;
        in.model_q15 = (const int16_t *)(owned[n_owned++] = random_model(&s, frame, 32, 16, shift));
        break;
      }
      case 2: {
        const int width = 2 * (int)rng_range(&s, 4, 20), height = (int)rng_range(&s, 6, 28);
        const int shift = (int)rng_range(&s, 3, 5);
        unsigned char *frame = random_frame(&s, width, height);
        owned[n_owned++] = frame;
        in.p[5] = rng_range(&s, 1, width < 12 ? width : 12);
        in.p[6] = rng_range(&s, 1, height < 12 ? height : 12);
        in.p[3] = rng_range(&s, in.p[5], width < in.p[5] + 12 ? width : in.p[5] + 12);
        in.p[4] = rng_range(&s, in.p[6], height < in.p[6] + 10 ? height : in.p[6] + 10);
        in.p[1] = rng_range(&s, 0, width - in.p[3]);
        in.p[2] = rng_range(&s, 0, height - in.p[4]);
        in.p[0] = 2 * width;
        in.p[7] = shift;
        in.frame = frame;
        in.model_q15 = (const int16_t *)(owned[n_owned++] = random_model(&s, frame, width, height, shift));
        break;
      }
      case 3: {
        const long n = rng_range(&s, 1, 200), base = rng_range(&s, 0, 32767);
        int16_t *rho = (int16_t *)alloc_aligned(2 * (unsigned long)n);
        uint32_t *w = (uint32_t *)alloc_aligned(4 * (unsigned long)n);
        const unsigned long cap = (3UL << 30) / (unsigned long)n;
        for (i = 0; rho && w && i < n; ++i) {
          const long r0 = base - rng_range(&s, 0, rng_range(&s, 0, 3) == 0 ? 32767 : 300);
          rho[i] = (int16_t)(r0 < -100 ? -100 : r0);
          w[i] = (uint32_t)(rng_next(&s) % (cap + 1));
        }
        owned[n_owned++] = rho;
        owned[n_owned++] = w;
        in.p[0] = n;
        in.p[1] = rng_range(&s, 0, 32767);
        in.rho_q15 = rho;
        in.weights = w;
        break;
      }
      case 4: {
        const long n = rng_range(&s, 1, 300);
        uint32_t *w = (uint32_t *)alloc_aligned(4 * (unsigned long)n);
        uint16_t *u = (uint16_t *)alloc_aligned(2 * (unsigned long)n);
        const unsigned long cap = 0xFFFFFFFFUL / (unsigned long)n;
        /* One case in three puts boundaries on pointers (w_i = k_i m, the k_i summing to n: every
         * C_i n / T an integer, u mostly 0) or, with 1 added to w_0, just past them: where the
         * intrinsic form's counting walk estimates its quotient one short. */
        const long tie = rng_range(&s, 0, 2) == 0 ? 1 + rng_range(&s, 0, 1) : 0;
        long left = n;
        for (i = 0; w && u && i < n; ++i) {
          if (tie) {
            const long draw = rng_range(&s, 0, 2), k_i = i == n - 1 ? left : (draw < left ? draw : left);
            left -= k_i;
            w[i] = (uint32_t)((cap - 1UL) * (unsigned long)k_i);
            u[i] = (uint16_t)(rng_range(&s, 0, 3) == 0 ? rng_next(&s) & 0xFFFF : 0);
          } else {
            w[i] = (uint32_t)(rng_range(&s, 0, 4) == 0 ? 0 : (rng_next(&s) * 256UL + rng_next(&s)) % (cap + 1));
            u[i] = (uint16_t)(rng_next(&s) & 0xFFFF);
          }
        }
        if (w && tie == 2) w[0] += 1u;
        owned[n_owned++] = w;
        owned[n_owned++] = u;
        in.p[0] = n;
        in.p[1] = rng_range(&s, 0, 1);
        in.weights = w;
        in.u_q16 = u;
        break;
      }
      case 5: {
        const long n = rng_range(&s, 1, 100);
        int j;
        for (j = 0; j < 4; ++j) {
          int32_t *v = (int32_t *)alloc_aligned(4 * (unsigned long)n);
          for (i = 0; v && i < n; ++i) v[i] = (int32_t)rng_range(&s, -(1L << 24), 1L << 24) * (j < 2 ? 64 : 1);
          owned[n_owned++] = v;
          in.state[j] = v;
        }
        in.p[0] = n;
        in.p[1] = rng_range(&s, 0, 32767);
        in.p[2] = rng_range(&s, 0, 32767);
        in.rng_state = (uint32_t)(rng_range(&s, 0, 9) == 0 ? 0 : (rng_next(&s) << 8) ^ rng_next(&s));
        break;
      }
      case 6: { /* a box around the frame's 90..160 levels: its edges hit, sometimes empty */
        const int width = 2 * (int)rng_range(&s, 2, 40), height = (int)rng_range(&s, 1, 20);
        const long u_lo = rng_range(&s, 85, 160), v_lo = rng_range(&s, 85, 160);
        const long u_hi = u_lo + rng_range(&s, -4, 40), v_hi = v_lo + rng_range(&s, -4, 40);
        in.frame = (const unsigned char *)(owned[n_owned++] = random_frame(&s, width, height));
        in.p[0] = 2 * width;
        in.p[1] = rng_range(&s, 0, width - 1);
        in.p[3] = rng_range(&s, 1, width - in.p[1]);
        in.p[2] = rng_range(&s, 0, height - 1);
        in.p[4] = rng_range(&s, 1, height - in.p[2]);
        in.p[5] = in.p[3] + rng_range(&s, 0, 5);
        in.p[6] = u_lo | (u_hi > 255 ? 255 : u_hi) << 8; /* 16 bits a parameter: long is 32 bits on the C6000 EABI */
        in.p[7] = v_lo | (v_hi > 255 ? 255 : v_hi) << 8;
        break;
      }
      default: { /* a 0/1 map of any density, a table whose rows up to y_from are any counts */
        const long w = rng_range(&s, 1, 70), rows = rng_range(&s, 1, 30), map_stride = w + rng_range(&s, 0, 5);
        const long counts_stride = w + 1 + rng_range(&s, 0, 3), density = rng_range(&s, 0, 100);
        unsigned char *map = (unsigned char *)alloc_aligned((unsigned long)(map_stride * rows));
        int32_t *table = (int32_t *)alloc_aligned(4 * (unsigned long)(counts_stride * (rows + 1)));
        owned[n_owned++] = map;
        owned[n_owned++] = table;
        for (i = 0; map && i < map_stride * rows; ++i) map[i] = (unsigned char)(rng_range(&s, 0, 99) < density);
        for (i = 0; table && i < counts_stride * (rows + 1); ++i) table[i] = (int32_t)rng_range(&s, 0, 100000);
        in.frame = map;
        in.state[0] = table;
        in.p[0] = map_stride;
        in.p[1] = w;
        in.p[2] = rng_range(&s, 0, rows - 1);
        in.p[3] = rng_range(&s, in.p[2] + 1, rows);
        in.p[4] = counts_stride;
        break;
      }
    }
    for (i = 0; i < n_owned; ++i)
      if (!owned[i]) break;
    if (i < n_owned || !both_forms(k, &in, &natural, &r)) {
      if (*first_bad < 0) *first_bad = (long)c;
      ++bad;
    }
    if (i == n_owned) free(natural.bytes);
    for (i = 0; i < n_owned; ++i) free(owned[i]);
  }
  return bad;
}
