#include "algo/tracking/float_fmepf_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace omninav {
namespace {

int bins_per_axis(int bin_shift) { return 256 >> bin_shift; }

// The bin of pixel x in a UYVY row (U-major, fmepf_kernels.hpp).
inline int uv_bin(const uint8_t* row, int x, int shift, int bpa) {
  const uint8_t* pair = row + (x & ~1) * 2;
  return (pair[0] >> shift) * bpa + (pair[2] >> shift);
}

// One row of the sparse score map: the window's per-slot counts summed over the row's first
// window, then slid one column at a time, rho = sum_k sqrt(W_k) sqrt(q_k) / sqrt(area) at every
// position. SLOTS > 0 fixes the slot count at compile time (the counts stay in registers, the
// slot loops unroll); SLOTS = 0 reads it from the row. Every form adds in the same order, so all
// give the same floats.
struct SparseRow {
  const uint16_t* counts;  // per ROI column, `slots` counts of the window rows' pixels
  int slots, nx, win_w;
  const float* sqrt_count;
  const float* slot_weight;
  float inv_sqrt_area;
};

constexpr int kAnySlots = 32;  // the general form's room: FloatFmepfKernels::kMaxSparseSlots

template <int SLOTS>
void score_row(const SparseRow& r, float* map_row, int x0, int y, RoiMatchResult* best) {
  const int slots = SLOTS > 0 ? SLOTS : r.slots;
  int window[SLOTS > 0 ? SLOTS : kAnySlots] = {};
  for (int x = 0; x < r.win_w; ++x)
    for (int k = 0; k < slots; ++k) window[k] += r.counts[static_cast<size_t>(x) * slots + k];
  for (int i = 0; i < r.nx; ++i) {
    if (i > 0) {
      const uint16_t* c_out = r.counts + static_cast<size_t>(i - 1) * slots;
      const uint16_t* c_in = r.counts + static_cast<size_t>(i - 1 + r.win_w) * slots;
      for (int k = 0; k < slots; ++k) window[k] += c_in[k] - c_out[k];
    }
    float s = 0.0f;
    for (int k = 0; k < slots; ++k) s += r.sqrt_count[window[k]] * r.slot_weight[k];
    const float score = s * r.inv_sqrt_area;
    if (map_row) map_row[i] = score;
    if (score > best->score) *best = {x0 + i, y, score};
  }
}

using ScoreRow = void (*)(const SparseRow&, float*, int, int, RoiMatchResult*);
constexpr int kUnrolledSlots = 16;  // the committed models have 6-12 (dsp_kernels/PLANS.md)
constexpr ScoreRow kScoreRows[kUnrolledSlots] = {score_row<1>,  score_row<2>,  score_row<3>,  score_row<4>,
                                                 score_row<5>,  score_row<6>,  score_row<7>,  score_row<8>,
                                                 score_row<9>,  score_row<10>, score_row<11>, score_row<12>,
                                                 score_row<13>, score_row<14>, score_row<15>, score_row<16>};
constexpr ScoreRow score_row_any = score_row<0>;

}  // namespace

void FloatFmepfKernels::set_model(const float* model_prob, int bin_shift) {
  if (bin_shift < 2 || bin_shift > 6) throw std::invalid_argument("bin_shift must be in [2, 6]");
  bin_shift_ = bin_shift;
  const int n = bins_per_axis(bin_shift) * bins_per_axis(bin_shift);
  sqrt_model_.resize(static_cast<size_t>(n));
  for (int b = 0; b < n; ++b) sqrt_model_[b] = std::sqrt(std::max(0.0f, model_prob[b]));
  scratch_.assign(2 * static_cast<size_t>(n), 0);
  slot_of_bin_.assign(static_cast<size_t>(n), kNoSlot);
  slot_weight_.clear();
  for (int b = 0; b < n; ++b) {
    if (sqrt_model_[b] == 0.0f) continue;
    if (static_cast<int>(slot_weight_.size()) < kMaxSparseSlots)
      slot_of_bin_[static_cast<size_t>(b)] = static_cast<uint8_t>(slot_weight_.size());
    slot_weight_.push_back(sqrt_model_[b]);
  }
}

void FloatFmepfKernels::hist_uv_uyvy(const uint8_t* uyvy, int stride_bytes, int x0, int y0, int w,
                                     int h, uint16_t* hist) const {
  const int bpa = bins_per_axis(bin_shift_);
  std::fill(hist, hist + bpa * bpa, uint16_t{0});
  const int x_end = x0 + w;
  const int pairs_from = (x0 + 1) & ~1;         // first even pixel in the window
  const int pairs_to = pairs_from + ((x_end - pairs_from) & ~1);  // end of the whole pairs
  for (int y = y0; y < y0 + h; ++y) {
    const uint8_t* row = uyvy + static_cast<std::ptrdiff_t>(y) * stride_bytes;
    if (pairs_from > x0) ++hist[uv_bin(row, x0, bin_shift_, bpa)];  // odd first pixel
    for (int x = pairs_from; x < pairs_to; x += 2) hist[uv_bin(row, x, bin_shift_, bpa)] += 2;
    if (pairs_to < x_end) ++hist[uv_bin(row, pairs_to, bin_shift_, bpa)];  // unpaired last pixel
  }
}

float FloatFmepfKernels::bhattacharyya(const uint16_t* hist, int total) const {
  const int n = static_cast<int>(sqrt_model_.size());
  grow_sqrt_table(total);
  const float* sc = sqrt_count_.data();
  float sum = 0.0f;
  for (int b = 0; b < n; ++b) sum += sc[hist[b]] * sqrt_model_[b];  // counts never exceed total
  return sum / sc[total];
}

void FloatFmepfKernels::grow_sqrt_table(int max_count) const {
  if (static_cast<int>(sqrt_count_.size()) > max_count) return;
  const size_t old = sqrt_count_.size();
  sqrt_count_.resize(static_cast<size_t>(max_count) + 1);
  for (size_t c = old; c < sqrt_count_.size(); ++c) sqrt_count_[c] = std::sqrt(static_cast<float>(c));
}

// The sparse score map (the float form of dsp_kernels/fmepf/roi_match_sparse.h): per ROI column
// the window rows' pixels of each slot, a running window count per slot along each row, and at
// every position rho = sum_k sqrt(W_k) sqrt(q_k) / sqrt(area) summed afresh (no drift along a row).
RoiMatchResult FloatFmepfKernels::roi_match_sparse(const uint8_t* uyvy, int stride_bytes, int roi_x0, int roi_y0,
                                                   int roi_w, int roi_h, int win_w, int win_h,
                                                   float* score_map) const {
  const int bpa = bins_per_axis(bin_shift_);
  const int slots = static_cast<int>(slot_weight_.size());
  grow_sqrt_table(win_w * win_h);
  const float* sc = sqrt_count_.data();
  const float* sq = slot_weight_.data();
  const float inv_sqrt_area = 1.0f / sc[win_w * win_h];
  const size_t roi_pixels = static_cast<size_t>(roi_w) * static_cast<size_t>(roi_h);
  if (slot_map_.size() < roi_pixels) slot_map_.resize(roi_pixels);
  for (int y = 0; y < roi_h; ++y) {  // one bin per pixel pair (both pixels share U and V)
    const uint8_t* row = uyvy + static_cast<std::ptrdiff_t>(roi_y0 + y) * stride_bytes;
    uint8_t* out = slot_map_.data() + static_cast<size_t>(y) * roi_w - roi_x0;
    int x = roi_x0;
    if (x & 1) out[x] = slot_of_bin_[static_cast<size_t>(uv_bin(row, x, bin_shift_, bpa))], ++x;
    for (; x + 1 < roi_x0 + roi_w; x += 2)
      out[x] = out[x + 1] = slot_of_bin_[static_cast<size_t>(uv_bin(row, x, bin_shift_, bpa))];
    if (x < roi_x0 + roi_w) out[x] = slot_of_bin_[static_cast<size_t>(uv_bin(row, x, bin_shift_, bpa))];
  }
  column_counts_.assign(static_cast<size_t>(roi_w) * static_cast<size_t>(slots), 0);
  uint16_t* counts = column_counts_.data();
  const uint8_t* slot_at = slot_map_.data();
  auto move_row = [&](const uint8_t* out_row, const uint8_t* in_row) {
    for (int x = 0; x < roi_w; ++x) {
      uint16_t* c = counts + static_cast<size_t>(x) * slots;
      if (in_row[x] != kNoSlot) ++c[in_row[x]];
      if (out_row && out_row[x] != kNoSlot) --c[out_row[x]];
    }
  };
  for (int y = 0; y < win_h; ++y) move_row(nullptr, slot_at + static_cast<size_t>(y) * roi_w);
  const int nx = roi_w - win_w + 1;
  const int ny = roi_h - win_h + 1;
  static_assert(kMaxSparseSlots <= kAnySlots, "score_row<0> holds every slot");
  const ScoreRow score_row = slots >= 1 && slots <= kUnrolledSlots ? kScoreRows[slots - 1] : score_row_any;
  RoiMatchResult best{roi_x0, roi_y0, -1.0f};
  for (int j = 0; j < ny; ++j) {
    if (j > 0) move_row(slot_at + static_cast<size_t>(j - 1) * roi_w, slot_at + static_cast<size_t>(j - 1 + win_h) * roi_w);
    score_row({counts, slots, nx, win_w, sc, sq, inv_sqrt_area}, score_map ? score_map + static_cast<size_t>(j) * nx : nullptr,
              roi_x0, roi_y0 + j, &best);
  }
  return best;
}

RoiMatchResult FloatFmepfKernels::roi_match(const uint8_t* uyvy, int stride_bytes, int roi_x0,
                                            int roi_y0, int roi_w, int roi_h, int win_w, int win_h,
                                            float* score_map) const {
  if (static_cast<int>(slot_weight_.size()) <= kMaxSparseSlots)
    return roi_match_sparse(uyvy, stride_bytes, roi_x0, roi_y0, roi_w, roi_h, win_w, win_h, score_map);
  // a model of many non-zero bins: whole histograms slid column by column
  const int bpa = bins_per_axis(bin_shift_);
  const int n_bins = bpa * bpa;
  const int area = win_w * win_h;
  grow_sqrt_table(area);
  // every ROI pixel's bin, once: the sliding loops below then only read them
  const size_t roi_pixels = static_cast<size_t>(roi_w) * static_cast<size_t>(roi_h);
  if (bin_map_.size() < roi_pixels) bin_map_.resize(roi_pixels);
  for (int y = 0; y < roi_h; ++y) {
    const uint8_t* row = uyvy + static_cast<std::ptrdiff_t>(roi_y0 + y) * stride_bytes;
    uint16_t* bins = bin_map_.data() + static_cast<size_t>(y) * roi_w;
    for (int x = 0; x < roi_w; ++x) bins[x] = static_cast<uint16_t>(uv_bin(row, roi_x0 + x, bin_shift_, bpa));
  }
  const uint16_t* bin_at = bin_map_.data();
  uint16_t* row_hist = scratch_.data();
  uint16_t* hist = scratch_.data() + n_bins;
  const float* sq = sqrt_model_.data();
  const float* sc = sqrt_count_.data();
  const float inv_sqrt_area = 1.0f / sc[area];

  const int nx = roi_w - win_w + 1;
  const int ny = roi_h - win_h + 1;
  RoiMatchResult best{roi_x0, roi_y0, -1.0f};
  std::fill(row_hist, row_hist + n_bins, uint16_t{0});
  for (int y = 0; y < win_h; ++y) {
    for (int x = 0; x < win_w; ++x) ++row_hist[bin_at[y * roi_w + x]];
  }
  for (int j = 0; j < ny; ++j) {
    if (j > 0) {  // slide the row-start window down one row
      const uint16_t* out = bin_at + static_cast<size_t>(j - 1) * roi_w;
      const uint16_t* in = bin_at + static_cast<size_t>(j - 1 + win_h) * roi_w;
      for (int x = 0; x < win_w; ++x) {
        --row_hist[out[x]];
        ++row_hist[in[x]];
      }
    }
    std::copy(row_hist, row_hist + n_bins, hist);
    float s = 0.0f;  // exact once per row so that rounding never accumulates across rows
    for (int b = 0; b < n_bins; ++b) s += sc[hist[b]] * sq[b];
    const uint16_t* top = bin_at + static_cast<size_t>(j) * roi_w;
    for (int i = 0; i < nx; ++i) {
      if (i > 0) {  // one column out, one column in, rho updated bin by bin
        const uint16_t* col = top + (i - 1);
        for (int y = 0; y < win_h; ++y, col += roi_w) {
          const int b_out = col[0];
          const int b_in = col[win_w];
          if (b_out == b_in) continue;
          s += (sc[hist[b_out] - 1] - sc[hist[b_out]]) * sq[b_out];
          --hist[b_out];
          s += (sc[hist[b_in] + 1] - sc[hist[b_in]]) * sq[b_in];
          ++hist[b_in];
        }
      }
      const float score = s * inv_sqrt_area;
      if (score_map) score_map[j * nx + i] = score;
      if (score > best.score) best = {roi_x0 + i, roi_y0 + j, score};
    }
  }
  return best;
}

float FloatFmepfKernels::weighted_centroid(const uint8_t* uyvy, int stride_bytes, int x0, int y0,
                                           int w, int h, const float* bin_weight, float* cx,
                                           float* cy) const {
  const int bpa = bins_per_axis(bin_shift_);
  float sw = 0.0f, sx = 0.0f, sy = 0.0f;
  const int x_end = x0 + w;
  const int pairs_from = (x0 + 1) & ~1;                           // first even pixel in the window
  const int pairs_to = pairs_from + ((x_end - pairs_from) & ~1);  // end of the whole pairs
  for (int y = y0; w > 0 && y < y0 + h; ++y) {  // (an empty window has no pixel, not an odd first one)
    const uint8_t* row = uyvy + static_cast<std::ptrdiff_t>(y) * stride_bytes;
    float row_w = 0.0f;
    // Pixel by pixel in x order, as the definition reads; the two pixels of a UYVY pair share U and
    // V, so their bin is looked up once (the same additions in the same order: the same floats).
    auto add = [&](float wb, int x) {
      row_w += wb;
      sx += wb * static_cast<float>(x);
    };
    if (pairs_from > x0) add(bin_weight[uv_bin(row, x0, bin_shift_, bpa)], x0);  // odd first pixel
    for (int x = pairs_from; x < pairs_to; x += 2) {
      const float wb = bin_weight[uv_bin(row, x, bin_shift_, bpa)];
      add(wb, x);
      add(wb, x + 1);
    }
    if (pairs_to < x_end) add(bin_weight[uv_bin(row, pairs_to, bin_shift_, bpa)], pairs_to);  // last, unpaired
    sw += row_w;
    sy += row_w * static_cast<float>(y);
  }
  if (sw > 0.0f) {
    *cx = sx / sw;
    *cy = sy / sw;
  } else {
    *cx = static_cast<float>(x0) + 0.5f * static_cast<float>(w - 1);
    *cy = static_cast<float>(y0) + 0.5f * static_cast<float>(h - 1);
  }
  return sw;
}

float FloatFmepfKernels::weigh_particles(const float* rho, int n, float inv_two_sigma_sq,
                                         float* w) const {
  if (n <= 0) return 0.0f;
  const float rho_max = *std::max_element(rho, rho + n);
  float sum = 0.0f;
  for (int i = 0; i < n; ++i) {
    w[i] *= std::exp(-(rho_max - rho[i]) * inv_two_sigma_sq);  // exp(-(1-rho)/2s^2) up to a constant
    sum += w[i];
  }
  if (!(sum > 0.0f) || !std::isfinite(sum)) {
    std::fill(w, w + n, 1.0f / static_cast<float>(n));
    return static_cast<float>(n);
  }
  float sum_sq = 0.0f;
  for (int i = 0; i < n; ++i) {
    w[i] /= sum;
    sum_sq += w[i] * w[i];
  }
  return 1.0f / sum_sq;
}

namespace {
// The shared walk of both schemes: pointers increase with j, so one pass over the cumulative sum.
template <typename PointerFn>
void resample_walk(const float* w, int n, PointerFn pointer, int* idx) {
  int i = 0;
  float cumulative = w[0];
  for (int j = 0; j < n; ++j) {
    const float p = pointer(j);
    while (p >= cumulative && i < n - 1) cumulative += w[++i];
    idx[j] = i;
  }
}
}  // namespace

void FloatFmepfKernels::resample_systematic(const float* w, int n, float u0, int* idx) const {
  if (n <= 0) return;
  const float inv_n = 1.0f / static_cast<float>(n);
  resample_walk(w, n, [&](int j) { return (u0 + static_cast<float>(j)) * inv_n; }, idx);
}

void FloatFmepfKernels::resample_stratified(const float* w, int n, const float* u, int* idx) const {
  if (n <= 0) return;
  const float inv_n = 1.0f / static_cast<float>(n);
  resample_walk(w, n, [&](int j) { return (static_cast<float>(j) + u[j]) * inv_n; }, idx);
}

void FloatFmepfKernels::propagate_cv(float* x, float* y, float* vx, float* vy, int n, const float* g,
                                     float sigma_pos, float sigma_vel) const {
  for (int i = 0; i < n; ++i) {
    vx[i] += sigma_vel * g[4 * i];
    vy[i] += sigma_vel * g[4 * i + 1];
    x[i] += vx[i] + sigma_pos * g[4 * i + 2];
    y[i] += vy[i] + sigma_pos * g[4 * i + 3];
  }
}

}  // namespace omninav
