#include "firmware/app/fw_site.h"

#include "tuning/omninav_tuning.h"

#include <string.h>

void fw_tracker_tuning_default(fw_tracker_tuning *t) {
  t->particles = TUNING_PARTICLES; /* paper sec. 6.3 */
  t->roi_px = TUNING_WINDOW_PX;
  t->auto_window = 1; /* as the reference's default --window auto */
  t->seed = 1u; /* as the reference's default --seed */
}

static void set_box(fw_color_box *b, int u_lo, int u_hi, int v_lo, int v_hi) {
  b->u_lo = (uint8_t)u_lo;
  b->u_hi = (uint8_t)u_hi;
  b->v_lo = (uint8_t)v_lo;
  b->v_hi = (uint8_t)v_hi;
}

static void set_landmark(fw_landmark *l, int32_t id, int color, double x, double y, double z) {
  l->id = id;
  l->color = (uint8_t)color;
  l->x_m = x;
  l->y_m = y;
  l->z_m = z;
}

void fw_site_paper(fw_site *s) {
  memset(s, 0, sizeof *s);
  s->camera.width = 720;
  s->camera.height = 576;
  s->camera.cx = 359.5;
  s->camera.cy = 287.5;
  s->camera.k_px_per_deg = 3.2;
  s->camera.aspect = 1.0;
  s->camera.mirror = 0;
  s->camera.lens_height_m = 0.87;
  s->camera.max_off_axis_deg = TUNING_MAX_OMEGA_DEG; /* the usable area (Fig. 9) */
  s->camera.fov_deg = 185.0;
  /* Table 1 in its order: green, yellow, red, purple, blue, orange. */
  s->color_count = 6;
  set_box(&s->colors[0], 90, 100, 100, 110);
  set_box(&s->colors[1], 60, 70, 125, 135);
  set_box(&s->colors[2], 110, 120, 160, 170);
  set_box(&s->colors[3], 135, 145, 130, 140);
  set_box(&s->colors[4], 140, 150, 90, 110);
  set_box(&s->colors[5], 100, 115, 135, 145);
  s->landmark_count = 2;
  set_landmark(&s->landmarks[0], 1, 2, 0.0, 0.0, 2.56);  /* A, red */
  set_landmark(&s->landmarks[1], 2, 1, 2.65, 0.0, 2.49); /* B, yellow */
  s->pair_count = 1;
  s->pairs[0][0] = 0;
  s->pairs[0][1] = 1;
  fw_tracker_tuning_default(&s->tuning);
  s->tuning.roi_px = 30; /* sec. 6.3: 30 x 30 at 720 x 576 (its landmarks are larger than the renderer's) */
  s->tuning.auto_window = 0; /* the paper's fixed 30 x 30 */
}

int fw_site_check(const fw_site *s) {
  unsigned i;
  const fw_camera *c = &s->camera;
  if (c->width < FW_SEARCH_W || c->height < FW_SEARCH_H || c->width > FW_FRAME_MAX_W ||
      c->height > FW_FRAME_MAX_H || (c->width & 1u) || !(c->k_px_per_deg > 0.0) ||
      !(c->aspect > 0.0) || !(c->lens_height_m >= 0.0) || !(c->max_off_axis_deg > 0.0) ||
      !(c->max_off_axis_deg < 90.0) || !(c->chroma_delay_px > -16.0 && c->chroma_delay_px < 16.0))
    return FW_SITE_BAD_CAMERA;
  if (s->landmark_count > FW_MAP_MAX_LANDMARKS || s->color_count > FW_MAX_COLORS ||
      s->pair_count > FW_MAX_PAIRS || s->tuning.particles > FW_MAX_PARTICLES)
    return FW_SITE_TOO_MANY;
  for (i = 0; i < s->color_count; ++i)
    if (s->colors[i].u_lo > s->colors[i].u_hi || s->colors[i].v_lo > s->colors[i].v_hi)
      return FW_SITE_BAD_COLOR;
  for (i = 0; i < s->landmark_count; ++i) {
    if (s->landmarks[i].color >= s->color_count) return FW_SITE_BAD_COLOR;
    /* A landmark must hang above the lens, or range from elevation is meaningless (Eq. 10). */
    if (!(s->landmarks[i].z_m > c->lens_height_m)) return FW_SITE_BAD_PAIR;
  }
  for (i = 0; i < s->pair_count; ++i) {
    unsigned a = s->pairs[i][0], b = s->pairs[i][1];
    if (a >= s->landmark_count || b >= s->landmark_count || a == b) return FW_SITE_BAD_PAIR;
    if (s->landmarks[a].color == s->landmarks[b].color) return FW_SITE_BAD_PAIR;
  }
  if (s->tuning.roi_px < FW_ROI_MIN || s->tuning.roi_px > FW_ROI_MAX || (s->tuning.roi_px & 1u))
    return FW_SITE_BAD_TUNING;
  if (s->tuning.particles < 4 || s->tuning.seed == 0 || s->tuning.auto_window > 1) return FW_SITE_BAD_TUNING;
  return FW_SITE_OK;
}

const char *fw_site_problem_name(int problem) {
  switch (problem) {
    case FW_SITE_OK: return "ok";
    case FW_SITE_BAD_CAMERA: return "camera: size outside the firmware's frame limits, or a bad k, aspect, lens height or usable angle";
    case FW_SITE_TOO_MANY: return "more landmarks, colours, pairs or particles than the firmware's limits";
    case FW_SITE_BAD_COLOR: return "a landmark's colour class or a colour box is out of range";
    case FW_SITE_BAD_PAIR: return "a pair names a missing landmark, or its landmarks share a colour, or a landmark is not above the lens";
    case FW_SITE_BAD_TUNING: return "tracker tuning out of range";
    default: return "unknown problem";
  }
}
