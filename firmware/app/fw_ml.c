#include "firmware/app/fw_ml.h"

#include "firmware/app/fw_mathf.h"
#include "firmware/app/fw_platform.h"
#include "tuning/omninav_tuning.h"

#include <math.h>
#include <string.h>

#define FW_PI 3.14159265358979323846
#define FW_PI_F 3.14159265f
#define FW_2PI_F 6.28318531f
#define MAX_ITERATIONS 100 /* ml_estimator.cpp */
/* Converged when a proposed step is below 5e-4 (m and rad): it is then taken untried, and no
 * linearization is made at the pose it gives. Why that pose is as good as the reference's: near the
 * optimum a (nearly undamped: lambda <= 1e-4 after an accepted step) Gauss-Newton step s leaves an
 * error of about rate |s| + C |s|^2, the rate that of a small-residual problem (residual x the
 * projection's curvature / J^2 ~ 0.3 px x 50 px/m^2 / (110 px/m)^2 ~ 1.5e-3) and C ~ 0.5 /m (the
 * projection's second derivative over its first at ~2 m): under 1.5e-6 m and rad at |s| = 5e-4,
 * 700 times below the pose frame's 1 mm and 100 times below its 0.01 deg. The reference
 * iterates to a step of 1e-12; each linearization it makes beyond this one is every landmark's
 * projection and Jacobian again (the "converged" test's linearization: most frames one, some two).
 * A step tried is >= 5e-4, so its cost reduction, ~(110 px/m x 5e-4 m)^2 per coordinate, is 1e4
 * times the float rounding of the cost (fw_ml.h): the reference's acceptance test, next <= current,
 * decides it as in double. Only a step proposed with no rejection before it in its iteration is
 * taken untried: after a rejection the model is not trusted, and a proposed step below 1e-5 stops
 * the iterations where they are (a pose within ~1e-5 of the optimum, as the reference's
 * tolerance would leave it to within 1 mm / 0.01 deg). Compared squared. */
#define UNTRIED_STEP 5e-4f
#define STEP_TOLERANCE 1e-5f
/* Below this heading step (rad) a candidate's rotation is the current one's turned by the step,
 * with sin and cos of the step from their series (sin to d^5, cos to d^6: remainders below
 * d^7 / 7! = 1.6e-13 and d^8 / 8! = 1e-15 at 0.05 rad, far below the float rounding). */
#define SERIES_TURN 0.05f

/* Work since the last fw_ml_take_work (fw_ml.h). */
static fw_ml_work fw_ml_done;

void fw_ml_take_work(fw_ml_work *work) {
  *work = fw_ml_done;
  memset(&fw_ml_done, 0, sizeof fw_ml_done);
}

static int is_finite(double v) { return v == v && v - v == 0.0; }
static int is_finitef(float v) { return v == v && v - v == 0.0f; }

/* (-pi, pi] by whole turns, no trig (atan2(sin a, cos a) cost three RTS calls; the two agree to
 * rounding). Non-finite stays non-finite (NaN), as atan2 gives. */
double fw_ml_wrap(double a) {
  if (!is_finite(a)) return a - a;
  if (a > 64.0 * FW_PI || a < -64.0 * FW_PI) a = fmod(a, 2.0 * FW_PI);
  while (a > FW_PI) a -= 2.0 * FW_PI;
  while (a <= -FW_PI) a += 2.0 * FW_PI;
  return a;
}

/* The same in float, for headings within a few turns (the iterations' candidates: a wrapped heading
 * plus a solved step). */
static float wrapf(float a) {
  while (a > FW_PI_F) a -= FW_2PI_F;
  while (a <= -FW_PI_F) a += FW_2PI_F;
  return a;
}

/* ---- the equidistant camera (algo/camera/equidistant_fisheye.cpp) in float -------------------- */

/* The camera's constants in float, converted once per fix (8 double operations and a division). */
typedef struct camf {
  float cx, cy, aspect, inv_aspect, k, inv_k, max_off_axis, side_k, aspect_k;
  int mirror;
} camf;

static double k_px_per_rad(const fw_camera *c) { return c->k_px_per_deg * (180.0 / FW_PI); }

static double max_off_axis_rad(const fw_camera *c) {
  return (c->fov_deg > 0.0 ? c->fov_deg : 360.0) * (0.5 * FW_PI / 180.0);
}

static void camera_f(const fw_camera *c, camf *f) {
  f->cx = (float)c->cx;
  f->cy = (float)c->cy;
  f->aspect = (float)c->aspect;
  f->inv_aspect = 1.0f / f->aspect;
  f->k = (float)k_px_per_rad(c);
  f->inv_k = 1.0f / f->k;
  f->max_off_axis = (float)max_off_axis_rad(c);
  f->mirror = c->mirror;
  f->side_k = c->mirror ? f->k : -f->k; /* u = cx -+ k g a_y: a sign, no RTS call */
  f->aspect_k = f->aspect * f->k;
}

/* A pose with the cosine and sine of its heading, computed once for every landmark seen from it. */
typedef struct posef {
  float x, y, theta, ct, st;
} posef;

static void rotate(posef *p) { fw_sincosf(p->theta, &p->st, &p->ct); }

/* `to` (its x, y, theta set): its rotation is from's turned by d, the step from from's heading to
 * to's (wrapped or not: the rotation is the same); by the series for a small d, else rotate().
 * 20 float operations (fw_ml.h's count) instead of a sine and a cosine. */
static void turn(const posef *from, float d, posef *to) {
  float d2, sd, cd;
  if (!(d < SERIES_TURN && d > -SERIES_TURN)) {
    rotate(to);
    return;
  }
  d2 = d * d;
  /* d - d^3/3! + d^5/5! and 1 - d^2/2! + d^4/4! - d^6/6!, nested (constants fold at compile time) */
  sd = d * (1.0f - d2 * (1.0f / 6.0f - d2 * (1.0f / 120.0f)));
  cd = 1.0f - d2 * (0.5f - d2 * (1.0f / 24.0f - d2 * (1.0f / 720.0f)));
  to->ct = from->ct * cd - from->st * sd;
  to->st = from->st * cd + from->ct * sd;
}

/* The ray a = R(theta)^T (P - t) to a landmark at (lx, ly) and lh above the lens (pose_projection.cpp,
 * landmark_ray): 8 operations. */
static void landmark_ray(const posef *p, float lx, float ly, float lh, float a[3]) {
  const float dx = lx - p->x, dy = ly - p->y;
  a[0] = p->ct * dx + p->st * dy;
  a[1] = p->ct * dy - p->st * dx;
  a[2] = lh;
}

/* The ray's angle off the axis (Eq. 8's omega) and its distance from the axis; 0 for no pixel
 * (a zero or non-finite ray, or beyond the lens's field of view). */
static int off_axis(const camf *c, const float a[3], float *rho, float *rho2, float *omega) {
  *rho2 = a[0] * a[0] + a[1] * a[1];
  if (!(*rho2 + a[2] * a[2] > 0.0f) || !is_finitef(*rho2)) return 0;
  *rho = sqrtf(*rho2);
  *omega = fw_atan2f(*rho, a[2]);
  return !(*omega > c->max_off_axis);
}

/* Landmark predictions from a pose in float: each a projection as below without its Jacobian. */
void fw_ml_project_all(const fw_camera *camera, const fw_ml_pose *pose, const fw_landmark *landmarks, unsigned count,
                       double *u, double *v, int *listed) {
  camf c;
  posef p;
  unsigned l;
  const float u_lo = -0.5f, v_lo = -0.5f, u_hi = (float)camera->width - 0.5f, v_hi = (float)camera->height - 0.5f;
  camera_f(camera, &c);
  p.x = (float)pose->x;
  p.y = (float)pose->y;
  p.theta = (float)pose->theta;
  rotate(&p);
  for (l = 0; l < count; ++l) {
    float a[3], rho, rho2, omega, g, fu = 0.0f, fv = 0.0f;
    landmark_ray(&p, (float)landmarks[l].x_m, (float)landmarks[l].y_m, (float)(landmarks[l].z_m - camera->lens_height_m),
                 a);
    listed[l] = off_axis(&c, a, &rho, &rho2, &omega);
    if (listed[l]) {
      g = rho > 0.0f ? c.k * omega / rho : 0.0f; /* r / rho, r = k omega (Eq. 8, f(omega) = k omega) */
      fu = c.cx + (c.mirror ? g : -g) * a[1];
      fv = c.cy - c.aspect * g * a[0];
      listed[l] = !(fu < u_lo || fv < v_lo || fu > u_hi || fv > v_hi);
    }
    u[l] = (double)fu;
    v[l] = (double)fv;
  }
  fw_ml_done.predicted += count;
}

/* Inside the usable area (multi_landmark_tracker.cpp, inside_usable_area): on the sensor, and the
 * pixel's off-axis angle r / k (Eq. 8 inverted) within the field of view and max_off_axis_deg -
 * compared as squares, r^2 aspect^2 against (k limit aspect)^2, so no square root or division. */
int fw_ml_usable_pixel(const fw_camera *c, double u, double v) {
  const double a = c->aspect;
  double du, dv, limit, fov_limit;
  if (!is_finite(u) || !is_finite(v) || u < 0.0 || v < 0.0 || u > c->width - 1 || v > c->height - 1) return 0;
  du = (u - c->cx) * a;
  dv = v - c->cy; /* (v - cy) / aspect, times the aspect */
  limit = c->max_off_axis_deg * (FW_PI / 180.0);
  fov_limit = max_off_axis_rad(c) + 1e-12;
  if (fov_limit < limit) limit = fov_limit;
  if (limit < 0.0) return 0;
  limit *= k_px_per_rad(c) * a;
  return du * du + dv * dv <= limit * limit;
}

/* The pixel of a landmark and d pixel / d (x, y, theta), analytically (the reference takes central
 * differences): with the ray a = R(theta)^T (P - t), rho = |a_xy|, omega = atan2(rho, a_z), g = omega / rho,
 *   u = cx -+ k g a_y,  v = cy - aspect k g a_x          (Eq. 8 with f = k omega)
 *   dg/da_i = g' a_i / rho,  g' = (rho omega' - omega) / rho^2,  omega' = a_z / (rho^2 + a_z^2)
 *   da/dx = (-ct, st),  da/dy = (-st, -ct),  da/dtheta = (a_y, -a_x).
 * Above the lens (rho -> 0): g -> 1 / a_z, g' -> 0. Gives the pixel as its offset (du, dv) from
 * (cx, cy). Its float operations are counted in fw_ml.h. */
static int project_with_jacobian(const camf *c, const posef *p, float lx, float ly, float lh, float *du, float *dv,
                                 float j[2][3]) {
  float a[3], rho, rho2, omega, g, gr, p01, du0, du1, dv0, dv1;
  landmark_ray(p, lx, ly, lh, a);
  if (!off_axis(c, a, &rho, &rho2, &omega)) return 0;
  if (rho > 1e-9f * lh) { /* lh > 0: measure() keeps only landmarks above the lens */
    g = omega / rho;
    gr = (rho * a[2] / (rho2 + a[2] * a[2]) - omega) / (rho2 * rho); /* g' / rho */
  } else {
    g = 1.0f / a[2];
    gr = 0.0f;
  }
  *du = c->side_k * g * a[1]; /* u - cx and v - cy: the residual of offsets from the centre has no */
  *dv = -c->aspect_k * g * a[0]; /* rounding of a ~360 px sum (ulp 3e-5 px) */
  /* d(u, v) / d(a_x, a_y) */
  p01 = gr * a[0] * a[1];
  du0 = c->side_k * p01;
  du1 = c->side_k * (g + gr * a[1] * a[1]);
  dv0 = -c->aspect_k * (g + gr * a[0] * a[0]);
  dv1 = -c->aspect_k * p01;
  /* times da / d(x, y, theta) */
  j[0][0] = du1 * p->st - du0 * p->ct;
  j[0][1] = -(du0 * p->st + du1 * p->ct);
  j[0][2] = du0 * a[1] - du1 * a[0];
  j[1][0] = dv1 * p->st - dv0 * p->ct;
  j[1][1] = -(dv0 * p->st + dv1 * p->ct);
  j[1][2] = dv0 * a[1] - dv1 * a[0];
  ++fw_ml_done.evaluations;
  return 1;
}

/* ---- measured landmarks and the closed-form seed ---------------------------------------------- */

typedef struct measured {
  float du, dv;     /* the pixel's offset from (cx, cy) */
  float lx, ly, lh; /* the landmark in the map, lh above the lens */
  float vx, vy;     /* its position in the vehicle frame from the pixel (Eq. 10) */
} measured;

/* measured_landmarks.cpp: POSE_STATUS_OK or the reason there is no fix. Its degenerate-case tests
 * in double on the inputs, as the reference's; the unprojection in float. */
static int measure(const fw_site *s, const camf *c, const fw_observation *obs, int n, measured *m) {
  int i, j, one_place = 1;
  if (n < 2) return POSE_STATUS_TOO_FEW_LANDMARKS;
  ++fw_ml_done.fixes;
  for (i = 0; i < n; ++i) {
    const fw_landmark *l;
    double du, dv;
    float fdu, fdv, r, omega, sn, cs, f;
    ++fw_ml_done.landmarks;
    if (!is_finite(obs[i].u) || !is_finite(obs[i].v) || obs[i].landmark >= s->landmark_count) return POSE_STATUS_NOT_CONVERGED;
    for (j = 0; j < i; ++j)
      if (obs[j].landmark == obs[i].landmark) return POSE_STATUS_DEGENERATE_GEOMETRY;
    l = &s->landmarks[obs[i].landmark];
    if (!(l->z_m > s->camera.lens_height_m)) return POSE_STATUS_DEGENERATE_GEOMETRY;
    du = obs[i].u - s->camera.cx;
    dv = obs[i].v - s->camera.cy;
    if (du * du + dv * dv < 1e-12) return POSE_STATUS_DEGENERATE_GEOMETRY; /* at the image centre (1e-6 px) */
    m[i].du = (float)du;
    m[i].dv = (float)dv;
    m[i].lx = (float)l->x_m;
    m[i].ly = (float)l->y_m;
    m[i].lh = (float)(l->z_m - s->camera.lens_height_m);
    /* the unit ray (sin omega (-dv, +-du) / r, cos omega), omega = r / k (Eq. 8 inverted) */
    fdu = m[i].du;
    fdv = m[i].dv * c->inv_aspect;
    r = sqrtf(fdu * fdu + fdv * fdv);
    omega = r * c->inv_k;
    if (omega > c->max_off_axis + 1e-7f || !(omega < 0.5f * FW_PI_F)) return POSE_STATUS_DEGENERATE_GEOMETRY;
    fw_sincosf(omega, &sn, &cs);
    /* scaled to the landmark's height (Eq. 10): lh tan(omega) along the ray's azimuth */
    f = r > 0.0f ? m[i].lh * sn / (cs * r) : 0.0f;
    m[i].vx = -fdv * f;
    m[i].vy = (c->mirror ? fdu : -fdu) * f;
  }
  for (i = 0; i < n; ++i)
    for (j = i + 1; j < n; ++j) {
      const double du = obs[i].u - obs[j].u, dv = obs[i].v - obs[j].v;
      const fw_landmark *a = &s->landmarks[obs[i].landmark], *b = &s->landmarks[obs[j].landmark];
      const double dx = a->x_m - b->x_m, dy = a->y_m - b->y_m;
      ++fw_ml_done.pairs;
      if (du * du + dv * dv < 1e-12) return POSE_STATUS_DEGENERATE_GEOMETRY; /* 1e-6 px apart */
      if (dx * dx + dy * dy >= 1e-12) one_place = 0;                       /* 1e-6 m apart */
    }
  return one_place ? POSE_STATUS_DEGENERATE_GEOMETRY : POSE_STATUS_OK;
}

/* corrected_closed_form.cpp: the rotation and translation that best carry the vehicle-frame
 * positions (Eq. 10) onto the map's, about their centroids. The rotation's cosine and sine are
 * those of atan2(cross, dot): dot / h and cross / h, h = |(cross, dot)|, no trig. */
static int closed_form(const measured *m, int n, posef *p) {
  float mvx = 0.0f, mvy = 0.0f, mwx = 0.0f, mwy = 0.0f, cross = 0.0f, dot = 0.0f, h2, inv_n, inv_h;
  int i;
  for (i = 0; i < n; ++i) {
    mvx += m[i].vx;
    mvy += m[i].vy;
    mwx += m[i].lx;
    mwy += m[i].ly;
  }
  inv_n = 1.0f / (float)n;
  mvx *= inv_n;
  mvy *= inv_n;
  mwx *= inv_n;
  mwy *= inv_n;
  for (i = 0; i < n; ++i) {
    const float ax = m[i].vx - mvx, ay = m[i].vy - mvy, bx = m[i].lx - mwx, by = m[i].ly - mwy;
    cross += ax * by - ay * bx;
    dot += ax * bx + ay * by;
  }
  h2 = cross * cross + dot * dot;
  if (!(h2 >= 1e-24f)) return 0; /* |(cross, dot)| < 1e-12 */
  inv_h = 1.0f / sqrtf(h2);
  p->ct = dot * inv_h;
  p->st = cross * inv_h;
  p->theta = wrapf(fw_atan2f(cross, dot));
  p->x = mwx - (p->ct * mvx - p->st * mvy);
  p->y = mwy - (p->st * mvx + p->ct * mvy);
  return 1;
}

/* ---- maximum likelihood (ml_estimator.cpp) ---------------------------------------------------- */

typedef struct linearization {
  float normal[3][3], gradient[3], cost;
} linearization;

static int linearize(const camf *c, const measured *m, int n, const posef *p, linearization *lin) {
  int i, a;
  memset(lin, 0, sizeof *lin);
  for (i = 0; i < n; ++i) {
    float du, dv, j[2][3], r0, r1;
    if (!project_with_jacobian(c, p, m[i].lx, m[i].ly, m[i].lh, &du, &dv, j)) return 0;
    r0 = m[i].du - du;
    r1 = m[i].dv - dv;
    lin->cost += r0 * r0 + r1 * r1;
    for (a = 0; a < 3; ++a) lin->gradient[a] += j[0][a] * r0 + j[1][a] * r1;
    /* the normal matrix's upper triangle; the lower one mirrored below */
    lin->normal[0][0] += j[0][0] * j[0][0] + j[1][0] * j[1][0];
    lin->normal[0][1] += j[0][0] * j[0][1] + j[1][0] * j[1][1];
    lin->normal[0][2] += j[0][0] * j[0][2] + j[1][0] * j[1][2];
    lin->normal[1][1] += j[0][1] * j[0][1] + j[1][1] * j[1][1];
    lin->normal[1][2] += j[0][1] * j[0][2] + j[1][1] * j[1][2];
    lin->normal[2][2] += j[0][2] * j[0][2] + j[1][2] * j[1][2];
  }
  lin->normal[1][0] = lin->normal[0][1];
  lin->normal[2][0] = lin->normal[0][2];
  lin->normal[2][1] = lin->normal[1][2];
  return 1;
}

/* x = A^-1 b for a symmetric positive definite 3 x 3 (LDL^T); 0 if a pivot is not positive. */
static int solve3(float a[3][3], const float b[3], float x[3]) {
  float l10, l20, l21, d0, d1, d2, y1, y2;
  d0 = a[0][0];
  if (!(d0 > 0.0f)) return 0;
  l10 = a[1][0] / d0;
  l20 = a[2][0] / d0;
  d1 = a[1][1] - l10 * l10 * d0;
  if (!(d1 > 0.0f)) return 0;
  l21 = (a[2][1] - l20 * l10 * d0) / d1;
  d2 = a[2][2] - l20 * l20 * d0 - l21 * l21 * d1;
  if (!(d2 > 0.0f)) return 0;
  y1 = b[1] - l10 * b[0];
  y2 = b[2] - l20 * b[0] - l21 * y1;
  x[2] = y2 / d2;
  x[1] = y1 / d1 - l21 * x[2];
  x[0] = b[0] / d0 - l10 * x[1] - l20 * x[2];
  return is_finitef(x[0]) && is_finitef(x[1]) && is_finitef(x[2]);
}

/* The Cramer-Rao bound at the pose (crlb.cpp): the diagonal of (sum J^T J / sigma^2)^-1, the
 * variances of x, y and theta (the pose frame carries those alone); 0 when singular. The sum J^T J
 * is the normal matrix of the linearization at the fix (the reference projects every landmark again
 * for it: the same matrix to rounding). In double, as the reference's rank test (1e-12 relative)
 * is below float's resolution; the test is of degree 3 in the matrix, so it is made on J^T J itself
 * and sigma^2 applied to the inverse (one division instead of a scaling and six). Once per fix. */
static int crlb(float normal[3][3], double sigma, double var[3]) {
  double f[3][3], det, biggest = 0.0, c00, c01, c02, scale;
  int a, b;
  for (a = 0; a < 3; ++a)
    for (b = a; b < 3; ++b) {
      f[a][b] = f[b][a] = (double)normal[a][b];
      biggest = fabs(f[a][b]) > biggest ? fabs(f[a][b]) : biggest;
    }
  c00 = f[1][1] * f[2][2] - f[1][2] * f[1][2];
  c01 = f[0][2] * f[1][2] - f[0][1] * f[2][2];
  c02 = f[0][1] * f[1][2] - f[0][2] * f[1][1];
  det = f[0][0] * c00 + f[0][1] * c01 + f[0][2] * c02;
  /* rank below 3 relative to the largest entry (metres and radians are of one scale here) */
  if (!(fabs(det) > 1e-12 * biggest * biggest * biggest) || !is_finite(det)) return 0;
  scale = sigma * sigma / det;
  var[0] = c00 * scale;
  var[1] = (f[0][0] * f[2][2] - f[0][2] * f[0][2]) * scale;
  var[2] = (f[0][0] * f[1][1] - f[0][1] * f[0][1]) * scale;
  return is_finite(var[0]) && is_finite(var[1]) && is_finite(var[2]);
}

/* One ml fix from the measured landmarks: POSE_STATUS_*; *residual_sq: the reprojection residual's
 * mean square (pixels^2, the RMS squared: compared squared, no square root). */
static int ml_fix(const camf *c, const measured *m, int n, double sigma, fw_ml_pose *pose, double var[3],
                  float *residual_sq) {
  linearization current, next;
  posef at;
  float lambda = 1e-3f;
  int converged = 0, iteration;
  if (!closed_form(m, n, &at)) return POSE_STATUS_DEGENERATE_GEOMETRY;
  if (!linearize(c, m, n, &at, &current)) return POSE_STATUS_NOT_CONVERGED;
  for (iteration = 0; iteration < MAX_ITERATIONS && !converged; ++iteration) {
    int accepted = 0, rejected = 0;
    while (!accepted && lambda < 1e12f) {
      float damped[3][3], delta[3], norm_sq;
      const float damping = 1.0f + lambda;
      posef candidate;
      memcpy(damped, current.normal, sizeof damped);
      damped[0][0] *= damping;
      damped[1][1] *= damping;
      damped[2][2] *= damping;
      if (!solve3(damped, current.gradient, delta)) break;
      norm_sq = delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2];
      if (rejected == 0 && norm_sq < UNTRIED_STEP * UNTRIED_STEP) { /* the last step, untried */
        at.x += delta[0];
        at.y += delta[1];
        at.theta = wrapf(at.theta + delta[2]);
        converged = 1;
        break;
      }
      if (norm_sq < STEP_TOLERANCE * STEP_TOLERANCE) { /* after a rejection: not taken */
        converged = 1;
        break;
      }
      candidate.x = at.x + delta[0];
      candidate.y = at.y + delta[1];
      candidate.theta = wrapf(at.theta + delta[2]);
      turn(&at, delta[2], &candidate);
      if (linearize(c, m, n, &candidate, &next) && next.cost <= current.cost) {
        at = candidate;
        current = next;
        lambda *= 0.1f;
        if (lambda < 1e-9f) lambda = 1e-9f;
        accepted = 1;
      } else {
        lambda *= 10.0f;
        ++rejected;
      }
    }
    if (!accepted && !converged) break;
  }
  if (!converged) return POSE_STATUS_NOT_CONVERGED;
  if (!crlb(current.normal, sigma, var)) return POSE_STATUS_DEGENERATE_GEOMETRY;
  pose->x = (double)at.x;
  pose->y = (double)at.y;
  pose->theta = (double)at.theta;
  *residual_sq = current.cost / (float)(2 * n);
  return is_finitef(at.x) && is_finitef(at.y) && is_finitef(at.theta) ? POSE_STATUS_OK : POSE_STATUS_NOT_CONVERGED;
}

static int fix_of(const fw_site *s, const camf *c, const fw_observation *obs, int n, double sigma, fw_ml_pose *pose,
                  double var[3], float *residual_sq) {
  static measured m[FW_MAX_LANDMARKS]; /* static: off the 8 KB stack (the firmware is not re-entrant) */
  int status;
  if (n > FW_MAX_LANDMARKS) return POSE_STATUS_DEGENERATE_GEOMETRY;
  status = measure(s, c, obs, n, m);
  return status != POSE_STATUS_OK ? status : ml_fix(c, m, n, sigma, pose, var, residual_sq);
}

/* The consistency guard's limit, squared (a constant: no RTS call). */
static const float max_residual_sq = (float)(TUNING_MAX_RESIDUAL_PX * TUNING_MAX_RESIDUAL_PX);

int fw_ml_localize(const fw_site *s, const fw_observation *obs, int n, double sigma, pose_report *report,
                   int *used) {
  static fw_observation kept[FW_MAX_LANDMARKS], subset[FW_MAX_LANDMARKS]; /* off the stack */
  int index[FW_MAX_LANDMARKS];
  fw_ml_pose pose;
  camf c;
  double var[3];
  float residual_sq = 0.0f;
  int status, k, i, count = n;
  memset(report, 0, sizeof *report);
  if (used)
    for (i = 0; i < n; ++i) used[i] = 0;
  if (n > FW_MAX_LANDMARKS) count = n = FW_MAX_LANDMARKS;
  for (i = 0; i < n; ++i) {
    kept[i] = obs[i];
    index[i] = i;
  }
  camera_f(&s->camera, &c);
  status = fix_of(s, &c, kept, count, sigma, &pose, var, &residual_sq);
  /* the consistency guard: drop the landmark whose removal lowers the residual most */
  while (status == POSE_STATUS_OK && residual_sq > max_residual_sq && count > 2) {
    fw_ml_pose best_pose;
    double best_var[3];
    float best_residual_sq = 0.0f;
    int drop = count;
    for (k = 0; k < count; ++k) {
      fw_ml_pose p;
      double vr[3];
      float r = 0.0f;
      int j, m = 0;
      for (j = 0; j < count; ++j)
        if (j != k) subset[m++] = kept[j];
      if (fix_of(s, &c, subset, m, sigma, &p, vr, &r) == POSE_STATUS_OK && (drop == count || r < best_residual_sq)) {
        drop = k;
        best_pose = p;
        best_residual_sq = r;
        memcpy(best_var, vr, sizeof vr);
      }
    }
    if (drop == count) break;
    for (k = drop; k + 1 < count; ++k) {
      kept[k] = kept[k + 1];
      index[k] = index[k + 1];
    }
    --count;
    pose = best_pose;
    residual_sq = best_residual_sq;
    memcpy(var, best_var, sizeof var);
  }
  if (status == POSE_STATUS_OK && residual_sq > max_residual_sq) status = POSE_STATUS_NOT_CONVERGED;
  report->landmarks = (uint8_t)(status == POSE_STATUS_OK ? count : n);
  report->status = (uint8_t)status;
  if (status != POSE_STATUS_OK) return 0;
  report->x_m = pose.x;
  report->y_m = pose.y;
  report->theta_deg = pose.theta * (180.0 / FW_PI);
  report->sigma_x_m = (double)sqrtf((float)(var[0] > 0.0 ? var[0] : 0.0));
  report->sigma_y_m = (double)sqrtf((float)(var[1] > 0.0 ? var[1] : 0.0));
  report->sigma_theta_deg = (double)sqrtf((float)(var[2] > 0.0 ? var[2] : 0.0)) * (180.0 / FW_PI);
  if (used)
    for (i = 0; i < count; ++i) used[index[i]] = 1;
  return 1;
}
