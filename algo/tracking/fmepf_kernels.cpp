#include "algo/tracking/fmepf_kernels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace omninav {

void FmepfKernels::window_coefficients(const uint8_t* uyvy, int stride_bytes, const int* x0s,
                                       const int* y0s, int n, int w, int h, float* rho) const {
  std::array<uint16_t, 64 * 64> hist;  // the largest histogram (bin_shift 2); no per-call allocation
  for (int i = 0; i < n; ++i) {
    hist_uv_uyvy(uyvy, stride_bytes, x0s[i], y0s[i], w, h, hist.data());
    rho[i] = bhattacharyya(hist.data(), w * h);
  }
}

void FmepfKernels::weigh_by_distance(const float* d2, int n, float inv_two_sigma_sq, float* w) const {
  thread_local std::vector<float> neg;  // grows to the largest set once, then no frame allocates
  if (neg.size() < static_cast<size_t>(n)) neg.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) neg[i] = -d2[i];
  weigh_particles(neg.data(), n, inv_two_sigma_sq, w);
}

CloudStatistics FmepfKernels::cloud_statistics(const float* x, const float* y, const float* vx, const float* vy,
                                               const float* w, int n) const {
  CloudStatistics c;
  float vel_x = 0.0f, vel_y = 0.0f, var_x = 0.0f, var_y = 0.0f;
  for (int i = 0; i < n; ++i) {
    c.mean_x += w[i] * x[i];
    c.mean_y += w[i] * y[i];
    vel_x += w[i] * vx[i];
    vel_y += w[i] * vy[i];
  }
  for (int i = 0; i < n; ++i) {
    const float dx = x[i] - c.mean_x, dy = y[i] - c.mean_y;
    var_x += w[i] * (dx * dx);
    var_y += w[i] * (dy * dy);
  }
  c.std_x = std::sqrt(var_x);
  c.std_y = std::sqrt(var_y);
  c.speed = std::sqrt(vel_x * vel_x + vel_y * vel_y);
  return c;
}

float FmepfKernels::squared_distances(const float* x, const float* y, int n, double mx, double my, float* d2) const {
  float nearest = INFINITY;
  for (int i = 0; i < n; ++i) {
    const float dx = x[i] - static_cast<float>(mx);
    const float dy = y[i] - static_cast<float>(my);
    d2[i] = dx * dx + dy * dy;
    nearest = std::min(nearest, d2[i]);
  }
  return nearest;
}

}  // namespace omninav
