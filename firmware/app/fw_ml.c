#include "firmware/app/fw_ml.h"

#include "tuning/omninav_tuning.h"

#include <math.h>
#include <string.h>

#define FW_PI 3.14159265358979323846
#define MAX_ITERATIONS 100     /* ml_estimator.cpp */
/* Converged when a proposed step is below 1e-5 (m and rad: it is not tried), or an accepted step
 * below 1e-5 (the next would be ~1e-10, the iteration being quadratic there). Near the optimum a
 * (nearly undamped) Gauss-Newton step is the distance to it, so the pose left is within ~1e-5 m
 * and rad of the optimum: 100 times below the pose frame's 1 mm, 17 times below its 0.01 deg.
 * The reference goes on to 1e-12 / 1e-10, which costs the firmware one more linearization of
 * every landmark (a projection, its Jacobian, sqrt and atan2 in the RTS) in most frames, and
 * rejected steps at the rounding level (a candidate a rounding away from the optimum compares at
 * random). Compared squared: no square root per step. */
#define STEP_TOLERANCE 1e-5
#define SMALL_ACCEPTED_STEP 1e-5
/* Below this heading step (rad) a candidate's rotation is the current one's turned by the step,
 * with sin and cos of the step from their series (sin to d^7, cos to d^8: remainders below
 * d^9 / 9! and d^10 / 10!, under 1e-17 at 0.05 rad, i.e. below the rounding of a double), rather
 * than two RTS calls. */
#define SERIES_TURN 0.05

/* Landmark projections with their Jacobian since the last fw_ml_take_evaluations (the budget
 * model charges the double arithmetic of each, fw_ml.h). */
static uint32_t fw_ml_evaluations;

uint32_t fw_ml_take_evaluations(void) {
  const uint32_t n = fw_ml_evaluations;
  fw_ml_evaluations = 0;
  return n;
}

static int is_finite(double v) { return v == v && v - v == 0.0; }

/* (-pi, pi] by whole turns, no trig (atan2(sin a, cos a) cost three RTS calls; the two agree to
 * rounding). Non-finite stays non-finite (NaN), as atan2 gives. */
double fw_ml_wrap(double a) {
  if (!is_finite(a)) return a - a;
  if (a > 64.0 * FW_PI || a < -64.0 * FW_PI) a = fmod(a, 2.0 * FW_PI);
  while (a > FW_PI) a -= 2.0 * FW_PI;
  while (a <= -FW_PI) a += 2.0 * FW_PI;
  return a;
}

/* ---- the equidistant camera (algo/camera/equidistant_fisheye.cpp) ---------------------------- */

static double k_px_per_rad(const fw_camera *c) { return c->k_px_per_deg * 180.0 / FW_PI; }

static double max_off_axis_rad(const fw_camera *c) {
  return (c->fov_deg > 0.0 ? c->fov_deg : 360.0) * 0.5 * FW_PI / 180.0;
}

/* The pixel of a vehicle-frame ray; *rho_out, *omega_out: its distance from the axis and its angle
 * off the axis. */
static int project_ray(const fw_camera *c, const double ray[3], double *u, double *v, double *rho_out,
                       double *omega_out) {
  const double rho = sqrt(ray[0] * ray[0] + ray[1] * ray[1]);
  const double omega = atan2(rho, ray[2]);
  double r, cos_az, sin_az;
  *rho_out = rho;
  *omega_out = omega;
  if (!is_finite(ray[0]) || !is_finite(ray[1]) || !is_finite(ray[2]) || ray[0] * ray[0] + ray[1] * ray[1] + ray[2] * ray[2] == 0.0)
    return 0;
  if (omega > max_off_axis_rad(c)) return 0;
  r = k_px_per_rad(c) * omega; /* Eq. 8 with f(omega) = k omega */
  cos_az = rho > 0.0 ? ray[0] / rho : 1.0;
  sin_az = rho > 0.0 ? ray[1] / rho : 0.0;
  *u = c->cx + (c->mirror ? 1.0 : -1.0) * r * sin_az;
  *v = c->cy - r * cos_az * c->aspect;
  return 1;
}

/* The pixel's angle off the optical axis (Eq. 8 inverted: omega = r / k), with its radius r and the
 * image-plane offsets (dv already divided by the aspect); no trig. */
static double off_axis_of_pixel(const fw_camera *c, double u, double v, double *du, double *dv, double *r) {
  *du = u - c->cx;
  *dv = (v - c->cy) / c->aspect;
  *r = sqrt(*du * *du + *dv * *dv);
  return *r / k_px_per_rad(c);
}

/* The unit ray of a pixel; 0 beyond the lens's field of view. *omega: its angle off the axis. */
static int unproject(const fw_camera *c, double u, double v, double ray[3], double *omega) {
  double du, dv, r, s;
  if (!is_finite(u) || !is_finite(v)) return 0;
  *omega = off_axis_of_pixel(c, u, v, &du, &dv, &r);
  if (*omega > max_off_axis_rad(c) + 1e-12) return 0;
  if (r == 0.0) {
    ray[0] = ray[1] = 0.0;
    ray[2] = 1.0;
    return 1;
  }
  s = sin(*omega);
  ray[0] = s * (-dv / r);
  ray[1] = s * ((c->mirror ? 1.0 : -1.0) * du / r);
  ray[2] = cos(*omega);
  return 1;
}

int fw_ml_usable_pixel(const fw_camera *c, double u, double v) {
  double du, dv, r, omega;
  if (!is_finite(u) || !is_finite(v) || u < 0 || v < 0 || u > c->width - 1 || v > c->height - 1) return 0;
  omega = off_axis_of_pixel(c, u, v, &du, &dv, &r); /* = the unprojected ray's off-axis angle */
  return omega <= max_off_axis_rad(c) + 1e-12 && omega * 180.0 / FW_PI <= c->max_off_axis_deg;
}

/* A pose with the cosine and sine of its heading, computed once for every landmark seen from it. */
typedef struct rotated_pose {
  fw_ml_pose p;
  double ct, st;
} rotated_pose;

static void rotate(const fw_ml_pose *p, rotated_pose *r) {
  r->p = *p;
  r->ct = cos(p->theta);
  r->st = sin(p->theta);
}

/* `to` = the pose `p`, whose heading is from's turned by d (wrapped or not: the rotation is the
 * same); by the series for a small d (SERIES_TURN), else by rotate(). ~29 double operations
 * instead of two transcendental calls, once per candidate pose, i.e. per linearization of its
 * n >= 2 landmarks (systemc_model charges 15 of them with each evaluation, an upper bound). */
static void turn(const rotated_pose *from, double d, const fw_ml_pose *p, rotated_pose *to) {
  double d2, sd, cd;
  if (!(d < SERIES_TURN && d > -SERIES_TURN)) {
    rotate(p, to);
    return;
  }
  d2 = d * d;
  /* d - d^3/3! + d^5/5! - d^7/7! and 1 - d^2/2! + ... + d^8/8!, nested (the reciprocals fold at
   * compile time: multiplications, no RTS division) */
  sd = d * (1.0 - d2 * (1.0 / 6.0) * (1.0 - d2 * (1.0 / 20.0) * (1.0 - d2 * (1.0 / 42.0))));
  cd = 1.0 - d2 * 0.5 * (1.0 - d2 * (1.0 / 12.0) * (1.0 - d2 * (1.0 / 30.0) * (1.0 - d2 * (1.0 / 56.0))));
  to->p = *p;
  to->ct = from->ct * cd - from->st * sd;
  to->st = from->st * cd + from->ct * sd;
}

/* The landmark's ray in the vehicle frame from the pose (pose_projection.cpp, landmark_ray). */
static void landmark_ray(const fw_camera *c, const rotated_pose *p, const fw_landmark *l, double ray[3]) {
  const double dx = l->x_m - p->p.x, dy = l->y_m - p->p.y;
  ray[0] = p->ct * dx + p->st * dy; /* R(theta)^T (P - t) */
  ray[1] = -p->st * dx + p->ct * dy;
  ray[2] = l->z_m - c->lens_height_m;
}

void fw_ml_project_all(const fw_camera *c, const fw_ml_pose *p, const fw_landmark *landmarks, unsigned count,
                       double *u, double *v, int *listed) {
  rotated_pose rp;
  unsigned l;
  rotate(p, &rp);
  for (l = 0; l < count; ++l) {
    double ray[3], rho, omega;
    landmark_ray(c, &rp, &landmarks[l], ray);
    listed[l] = project_ray(c, ray, &u[l], &v[l], &rho, &omega) &&
                !(u[l] < -0.5 || v[l] < -0.5 || u[l] > c->width - 0.5 || v[l] > c->height - 0.5);
  }
}

/* The pixel of a landmark and d pixel / d (x, y, theta), analytically (the reference takes central
 * differences, which cost the firmware 6 more projections, 24 RTS transcendentals, per landmark):
 * with the ray a = R(theta)^T (P - t), rho = |a_xy|, omega = atan2(rho, a_z), g = omega / rho,
 *   u = cx -+ k g a_y,  v = cy - aspect k g a_x          (project_ray, Eq. 8 with f = k omega)
 *   dg/da_i = g' a_i / rho,  g' = (rho omega' - omega) / rho^2,  omega' = a_z / (rho^2 + a_z^2)
 *   da/dx = (-ct, st),  da/dy = (-st, -ct),  da/dtheta = (a_y, -a_x).
 * Above the lens (rho -> 0): g -> 1 / a_z, g' -> 0. Counted, besides the projection's sqrt and
 * atan2: ~35 double operations for the projection, ~50 for the Jacobian, ~55 where linearize sums
 * it into the normal equations (systemc_model: localize_double_ops_per_evaluation). */
static int project_with_jacobian(const fw_camera *c, const rotated_pose *p, const fw_landmark *l, double *u, double *v,
                                 double j[2][3]) {
  const double side = c->mirror ? 1.0 : -1.0, k = k_px_per_rad(c);
  double a[3], rho, omega, g, gp, du_da[2], dv_da[2], da[3][2];
  int q;
  landmark_ray(c, p, l, a);
  if (!project_ray(c, a, u, v, &rho, &omega)) return 0;
  if (rho > 1e-9 * (a[2] > 0.0 ? a[2] : -a[2])) {
    g = omega / rho;
    gp = (rho * a[2] / (rho * rho + a[2] * a[2]) - omega) / (rho * rho);
  } else {
    if (!(a[2] > 0.0)) return 0; /* on the axis behind the lens: no projection to differentiate */
    g = 1.0 / a[2];
    gp = 0.0;
  }
  /* u = cx + side k g a_y, v = cy - aspect k g a_x */
  du_da[0] = side * k * (rho > 0.0 ? gp * a[0] / rho * a[1] : 0.0);
  du_da[1] = side * k * (g + (rho > 0.0 ? gp * a[1] / rho * a[1] : 0.0));
  dv_da[0] = -c->aspect * k * (g + (rho > 0.0 ? gp * a[0] / rho * a[0] : 0.0));
  dv_da[1] = -c->aspect * k * (rho > 0.0 ? gp * a[1] / rho * a[0] : 0.0);
  da[0][0] = -p->ct;
  da[0][1] = p->st;
  da[1][0] = -p->st;
  da[1][1] = -p->ct;
  da[2][0] = a[1];
  da[2][1] = -a[0];
  for (q = 0; q < 3; ++q) {
    j[0][q] = du_da[0] * da[q][0] + du_da[1] * da[q][1];
    j[1][q] = dv_da[0] * da[q][0] + dv_da[1] * da[q][1];
  }
  ++fw_ml_evaluations;
  return 1;
}

/* ---- measured landmarks and the closed-form seed ---------------------------------------------- */

typedef struct measured {
  const fw_landmark *landmark;
  double u, v;
  double ray[3];
} measured;

/* measured_landmarks.cpp: POSE_STATUS_OK or the reason there is no fix. */
static int measure(const fw_site *s, const fw_observation *obs, int n, measured *m) {
  int i, j, one_place = 1;
  if (n < 2) return POSE_STATUS_TOO_FEW_LANDMARKS;
  for (i = 0; i < n; ++i) {
    const fw_landmark *l;
    double du, dv, omega;
    if (!is_finite(obs[i].u) || !is_finite(obs[i].v) || obs[i].landmark >= s->landmark_count) return POSE_STATUS_NOT_CONVERGED;
    for (j = 0; j < i; ++j)
      if (obs[j].landmark == obs[i].landmark) return POSE_STATUS_DEGENERATE_GEOMETRY;
    l = &s->landmarks[obs[i].landmark];
    if (!(l->z_m > s->camera.lens_height_m)) return POSE_STATUS_DEGENERATE_GEOMETRY;
    du = obs[i].u - s->camera.cx;
    dv = obs[i].v - s->camera.cy;
    if (du * du + dv * dv < 1e-12) return POSE_STATUS_DEGENERATE_GEOMETRY; /* at the image centre (1e-6 px) */
    if (!unproject(&s->camera, obs[i].u, obs[i].v, m[i].ray, &omega)) return POSE_STATUS_DEGENERATE_GEOMETRY;
    if (!(omega < 0.5 * FW_PI)) return POSE_STATUS_DEGENERATE_GEOMETRY; /* the ray's off-axis angle */
    m[i].landmark = l;
    m[i].u = obs[i].u;
    m[i].v = obs[i].v;
  }
  for (i = 0; i < n; ++i)
    for (j = i + 1; j < n; ++j) {
      const double du = m[i].u - m[j].u, dv = m[i].v - m[j].v;
      const double dx = m[i].landmark->x_m - m[j].landmark->x_m, dy = m[i].landmark->y_m - m[j].landmark->y_m;
      if (du * du + dv * dv < 1e-12) return POSE_STATUS_DEGENERATE_GEOMETRY; /* 1e-6 px apart */
      if (dx * dx + dy * dy >= 1e-12) one_place = 0;                       /* 1e-6 m apart */
    }
  return one_place ? POSE_STATUS_DEGENERATE_GEOMETRY : POSE_STATUS_OK;
}

/* corrected_closed_form.cpp: the rotation and translation that best carry the vehicle-frame
 * positions (Eq. 10) onto the map's, about their centroids. */
static int closed_form(const fw_camera *c, const measured *m, int n, rotated_pose *rp) {
  double vx[FW_MAX_LANDMARKS], vy[FW_MAX_LANDMARKS], mvx = 0, mvy = 0, mwx = 0, mwy = 0, cross = 0, dot = 0, theta, ct, st;
  int i;
  for (i = 0; i < n; ++i) {
    const double scale = (m[i].landmark->z_m - c->lens_height_m) / m[i].ray[2];
    vx[i] = m[i].ray[0] * scale;
    vy[i] = m[i].ray[1] * scale;
    mvx += vx[i];
    mvy += vy[i];
    mwx += m[i].landmark->x_m;
    mwy += m[i].landmark->y_m;
  }
  mvx /= n;
  mvy /= n;
  mwx /= n;
  mwy /= n;
  for (i = 0; i < n; ++i) {
    const double ax = vx[i] - mvx, ay = vy[i] - mvy, bx = m[i].landmark->x_m - mwx, by = m[i].landmark->y_m - mwy;
    cross += ax * by - ay * bx;
    dot += ax * bx + ay * by;
  }
  if (cross * cross + dot * dot < 1e-24) return 0; /* |(cross, dot)| < 1e-12 */
  theta = atan2(cross, dot);
  ct = cos(theta);
  st = sin(theta);
  rp->p.x = mwx - (ct * mvx - st * mvy);
  rp->p.y = mwy - (st * mvx + ct * mvy);
  rp->p.theta = fw_ml_wrap(theta);
  rp->ct = ct; /* the seed's rotation, for its first linearization */
  rp->st = st;
  return 1;
}

/* ---- maximum likelihood (ml_estimator.cpp) ---------------------------------------------------- */

typedef struct linearization {
  double normal[3][3], gradient[3], cost;
} linearization;

static int linearize(const fw_camera *c, const measured *m, int n, const rotated_pose *rp, linearization *lin) {
  int i, a, b;
  memset(lin, 0, sizeof *lin);
  for (i = 0; i < n; ++i) {
    double u, v, j[2][3], r[2];
    if (!project_with_jacobian(c, rp, m[i].landmark, &u, &v, j)) return 0;
    r[0] = m[i].u - u;
    r[1] = m[i].v - v;
    lin->cost += r[0] * r[0] + r[1] * r[1];
    for (a = 0; a < 3; ++a) {
      lin->gradient[a] += j[0][a] * r[0] + j[1][a] * r[1];
      for (b = 0; b < 3; ++b) lin->normal[a][b] += j[0][a] * j[0][b] + j[1][a] * j[1][b];
    }
  }
  return 1;
}

/* x = A^-1 b for a symmetric positive definite 3 x 3 (LDL^T); 0 if a pivot is not positive. */
static int solve3(double a[3][3], const double b[3], double x[3]) {
  double l[3][3] = {{0}}, d[3], y[3];
  int i, j, k;
  for (j = 0; j < 3; ++j) {
    double s = a[j][j];
    for (k = 0; k < j; ++k) s -= l[j][k] * l[j][k] * d[k];
    d[j] = s;
    if (!(s > 0.0)) return 0;
    l[j][j] = 1.0;
    for (i = j + 1; i < 3; ++i) {
      double t = a[i][j];
      for (k = 0; k < j; ++k) t -= l[i][k] * l[j][k] * d[k];
      l[i][j] = t / d[j];
    }
  }
  for (i = 0; i < 3; ++i) {
    y[i] = b[i];
    for (k = 0; k < i; ++k) y[i] -= l[i][k] * y[k];
  }
  for (i = 2; i >= 0; --i) {
    x[i] = y[i] / d[i];
    for (k = i + 1; k < 3; ++k) x[i] -= l[k][i] * x[k];
  }
  return is_finite(x[0]) && is_finite(x[1]) && is_finite(x[2]);
}

/* The Cramer-Rao bound at the pose (crlb.cpp): (sum J^T J / sigma^2)^-1; 0 when singular. The
 * sum J^T J is the normal matrix of the linearization at the fix, which ml_fix already has (the
 * reference projects every landmark again for it: the same matrix to rounding). */
static int crlb(double normal[3][3], double sigma, double cov[3][3]) {
  double f[3][3], det, biggest = 0.0;
  const double inv_var = 1.0 / (sigma * sigma);
  int a, b;
  for (a = 0; a < 3; ++a)
    for (b = 0; b < 3; ++b) f[a][b] = normal[a][b] * inv_var;
  for (a = 0; a < 3; ++a)
    for (b = 0; b < 3; ++b) biggest = fabs(f[a][b]) > biggest ? fabs(f[a][b]) : biggest;
  det = f[0][0] * (f[1][1] * f[2][2] - f[1][2] * f[2][1]) - f[0][1] * (f[1][0] * f[2][2] - f[1][2] * f[2][0]) +
        f[0][2] * (f[1][0] * f[2][1] - f[1][1] * f[2][0]);
  /* rank below 3 relative to the largest entry (metres and radians are of one scale here) */
  if (!(fabs(det) > 1e-12 * biggest * biggest * biggest) || !is_finite(det)) return 0;
  cov[0][0] = (f[1][1] * f[2][2] - f[1][2] * f[2][1]) / det;
  cov[0][1] = (f[0][2] * f[2][1] - f[0][1] * f[2][2]) / det;
  cov[0][2] = (f[0][1] * f[1][2] - f[0][2] * f[1][1]) / det;
  cov[1][1] = (f[0][0] * f[2][2] - f[0][2] * f[2][0]) / det;
  cov[1][2] = (f[0][2] * f[1][0] - f[0][0] * f[1][2]) / det;
  cov[2][2] = (f[0][0] * f[1][1] - f[0][1] * f[1][0]) / det;
  cov[1][0] = cov[0][1];
  cov[2][0] = cov[0][2];
  cov[2][1] = cov[1][2];
  return is_finite(cov[0][0]) && is_finite(cov[1][1]) && is_finite(cov[2][2]);
}

/* One ml fix from the measured landmarks: POSE_STATUS_*; *residual_rms in pixels. */
static int ml_fix(const fw_camera *c, const measured *m, int n, double sigma, fw_ml_pose *pose, double cov[3][3],
                  double *residual_rms) {
  linearization current, next;
  rotated_pose at;
  double lambda = 1e-3;
  int converged = 0, iteration;
  if (!closed_form(c, m, n, &at)) return POSE_STATUS_DEGENERATE_GEOMETRY;
  *pose = at.p;
  if (!linearize(c, m, n, &at, &current)) return POSE_STATUS_NOT_CONVERGED;
  for (iteration = 0; iteration < MAX_ITERATIONS && !converged; ++iteration) {
    int accepted = 0;
    while (!accepted && lambda < 1e12) {
      double damped[3][3], delta[3], norm_sq;
      rotated_pose candidate;
      int a, b;
      for (a = 0; a < 3; ++a)
        for (b = 0; b < 3; ++b) damped[a][b] = current.normal[a][b] * (a == b ? 1.0 + lambda : 1.0);
      if (!solve3(damped, current.gradient, delta)) break;
      norm_sq = delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2];
      if (norm_sq < STEP_TOLERANCE * STEP_TOLERANCE) {
        converged = 1;
        break;
      }
      {
        fw_ml_pose p;
        p.x = pose->x + delta[0];
        p.y = pose->y + delta[1];
        p.theta = fw_ml_wrap(pose->theta + delta[2]);
        turn(&at, delta[2], &p, &candidate);
      }
      if (linearize(c, m, n, &candidate, &next) && next.cost <= current.cost) {
        *pose = candidate.p;
        at = candidate;
        current = next;
        lambda = lambda * 0.1 > 1e-9 ? lambda * 0.1 : 1e-9;
        accepted = 1;
        if (norm_sq < SMALL_ACCEPTED_STEP * SMALL_ACCEPTED_STEP) converged = 1;
      } else {
        lambda *= 10.0;
      }
    }
    if (!accepted && !converged) break;
  }
  if (!converged) return POSE_STATUS_NOT_CONVERGED;
  if (!crlb(current.normal, sigma, cov)) return POSE_STATUS_DEGENERATE_GEOMETRY;
  *residual_rms = sqrt(current.cost / (2.0 * n));
  return is_finite(pose->x) && is_finite(pose->y) && is_finite(pose->theta) ? POSE_STATUS_OK : POSE_STATUS_NOT_CONVERGED;
}

static int fix_of(const fw_site *s, const fw_observation *obs, int n, double sigma, fw_ml_pose *pose, double cov[3][3],
                  double *residual) {
  static measured m[FW_MAX_LANDMARKS]; /* static: off the 8 KB stack (the firmware is not re-entrant) */
  int status;
  if (n > FW_MAX_LANDMARKS) return POSE_STATUS_DEGENERATE_GEOMETRY;
  status = measure(s, obs, n, m);
  return status != POSE_STATUS_OK ? status : ml_fix(&s->camera, m, n, sigma, pose, cov, residual);
}

int fw_ml_localize(const fw_site *s, const fw_observation *obs, int n, double sigma, pose_report *report,
                   int *used) {
  static fw_observation kept[FW_MAX_LANDMARKS], subset[FW_MAX_LANDMARKS]; /* off the stack */
  int index[FW_MAX_LANDMARKS];
  fw_ml_pose pose;
  double cov[3][3], residual = 0.0;
  int status, k, i, count = n;
  memset(report, 0, sizeof *report);
  if (used)
    for (i = 0; i < n; ++i) used[i] = 0;
  if (n > FW_MAX_LANDMARKS) count = n = FW_MAX_LANDMARKS;
  for (i = 0; i < n; ++i) {
    kept[i] = obs[i];
    index[i] = i;
  }
  status = fix_of(s, kept, count, sigma, &pose, cov, &residual);
  /* the consistency guard: drop the landmark whose removal lowers the residual most */
  while (status == POSE_STATUS_OK && residual > TUNING_MAX_RESIDUAL_PX && count > 2) {
    fw_ml_pose best_pose;
    double best_cov[3][3], best_residual = 0.0;
    int drop = count;
    for (k = 0; k < count; ++k) {
      fw_ml_pose p;
      double cv[3][3], r = 0.0;
      int j, m = 0;
      for (j = 0; j < count; ++j)
        if (j != k) subset[m++] = kept[j];
      if (fix_of(s, subset, m, sigma, &p, cv, &r) == POSE_STATUS_OK && (drop == count || r < best_residual)) {
        drop = k;
        best_pose = p;
        best_residual = r;
        memcpy(best_cov, cv, sizeof cv);
      }
    }
    if (drop == count) break;
    for (k = drop; k + 1 < count; ++k) {
      kept[k] = kept[k + 1];
      index[k] = index[k + 1];
    }
    --count;
    pose = best_pose;
    residual = best_residual;
    memcpy(cov, best_cov, sizeof cov);
  }
  if (status == POSE_STATUS_OK && residual > TUNING_MAX_RESIDUAL_PX) status = POSE_STATUS_NOT_CONVERGED;
  report->landmarks = (uint8_t)(status == POSE_STATUS_OK ? count : n);
  report->status = (uint8_t)status;
  if (status != POSE_STATUS_OK) return 0;
  report->x_m = pose.x;
  report->y_m = pose.y;
  report->theta_deg = pose.theta * 180.0 / FW_PI;
  report->sigma_x_m = sqrt(cov[0][0] > 0.0 ? cov[0][0] : 0.0);
  report->sigma_y_m = sqrt(cov[1][1] > 0.0 ? cov[1][1] : 0.0);
  report->sigma_theta_deg = sqrt(cov[2][2] > 0.0 ? cov[2][2] : 0.0) * 180.0 / FW_PI;
  if (used)
    for (i = 0; i < count; ++i) used[index[i]] = 1;
  return 1;
}
