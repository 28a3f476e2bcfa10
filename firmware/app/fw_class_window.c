#include "firmware/app/fw_class_window.h"

#include "firmware/app/fw_blob_moments.h"
#include "firmware/app/fw_round.h"
#include "tuning/omninav_tuning.h"
#include "tuning/window_size_rule.h"

#include <math.h>

static fw_rect in_frame(const hal_frame *f, fw_rect r) {
  fw_rect whole;
  whole.x = whole.y = 0;
  whole.w = f->width;
  whole.h = f->height;
  return fw_rect_intersect(r, whole);
}

static int member(const hal_frame *f, const fw_color_box *b, int x, int y) {
  const uint8_t *pair = f->uyvy + (long)y * f->pitch_bytes + 4L * (x / 2);
  const int t = TUNING_RECOGNIZER_BOX_TOLERANCE;
  return pair[0] >= b->u_lo - t && pair[0] <= b->u_hi + t && pair[2] >= b->v_lo - t && pair[2] <= b->v_hi + t;
}

fw_rect fw_class_window_at(double cu, double cv, int side) {
  fw_rect r;
  r.x = (int)fw_round_half_away(cu - 0.5 * (side - 1));
  r.y = (int)fw_round_half_away(cv - 0.5 * (side - 1));
  r.w = r.h = side;
  return r;
}

/* The square of 2 side + 1 pixels around the rounded centre: "within one window". */
static fw_rect reach_of(double cu, double cv, int side) {
  fw_rect r;
  r.x = (int)fw_round_half_away(cu) - side;
  r.y = (int)fw_round_half_away(cv) - side;
  r.w = r.h = 2 * side + 1;
  return r;
}

int fw_class_count(const hal_frame *f, const fw_color_box *box, fw_rect rect) {
  const fw_rect r = in_frame(f, rect);
  int n = 0, x, y;
  for (y = r.y; y < r.y + r.h; ++y)
    for (x = r.x; x < r.x + r.w; ++x) n += member(f, box, x, y);
  return n;
}

void fw_class_centroid(const hal_frame *f, const fw_color_box *box, int side, double *cu, double *cv) {
  const fw_rect area = in_frame(f, reach_of(*cu, *cv, side));
  double u = *cu, v = *cv;
  int i;
  for (i = 0; i < TUNING_RECOGNIZER_MEAN_SHIFT_ITERATIONS; ++i) {
    const fw_rect r = fw_rect_intersect(fw_class_window_at(u, v, side), area);
    int64_t sx = 0, sy = 0; /* integer sums: the reference's double ones exactly (fw_blob_moments.h) */
    double nu, nv;
    int n = 0, x, y, settled;
    for (y = r.y; y < r.y + r.h; ++y) {
      int row_n = 0;
      for (x = r.x; x < r.x + r.w; ++x)
        if (member(f, box, x, y)) {
          sx += x;
          ++row_n;
        }
      n += row_n;
      sy += (int64_t)row_n * y;
    }
    if (n == 0) break;
    nu = (double)sx / n;
    nv = (double)sy / n;
    settled = (nu - u) * (nu - u) + (nv - v) * (nv - v) < 0.05 * 0.05; /* squared: no RTS sqrt */
    u = nu;
    v = nv;
    if (settled) break;
  }
  *cu = u;
  *cv = v;
}

int fw_class_fitted_side(const hal_frame *f, const fw_color_box *box, int side, double cu, double cv) {
  const fw_rect r = in_frame(f, reach_of(cu, cv, side));
  fw_blob_moments m;
  int x, y;
  fw_blob_moments_clear(&m);
  for (y = r.y; y < r.y + r.h; ++y)
    for (x = r.x; x < r.x + r.w; ++x)
      if (member(f, box, x, y)) fw_blob_moments_add(&m, x - r.x, y - r.y);
  return tuning_window_side(fw_round_half_away(fw_blob_major_extent(&m)));
}
