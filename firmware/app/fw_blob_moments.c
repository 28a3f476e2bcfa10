#include "firmware/app/fw_blob_moments.h"

#include <math.h>

void fw_blob_moments_clear(fw_blob_moments *m) { m->n = m->sx = m->sy = m->sxx = m->syy = m->sxy = 0; }

void fw_blob_moments_add(fw_blob_moments *m, int dx, int dy) {
  m->n += 1;
  m->sx += dx;
  m->sy += dy;
  m->sxx += (int64_t)dx * dx;
  m->syy += (int64_t)dy * dy;
  m->sxy += (int64_t)dx * dy;
}

double fw_blob_major_extent(const fw_blob_moments *m) {
  const double n = (double)m->n;
  double mx, my, cxx, cyy, cxy, half_trace, det_part, lambda;
  if (m->n < 2) return 0.0;
  mx = (double)m->sx / n;
  my = (double)m->sy / n;
  cxx = (double)m->sxx / n - mx * mx;
  cyy = (double)m->syy / n - my * my;
  cxy = (double)m->sxy / n - mx * my;
  /* the larger eigenvalue of [[cxx, cxy], [cxy, cyy]] */
  half_trace = 0.5 * (cxx + cyy);
  det_part = sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
  lambda = half_trace + det_part + 1.0 / 12.0;
  return 4.0 * sqrt(lambda > 0.0 ? lambda : 0.0);
}
