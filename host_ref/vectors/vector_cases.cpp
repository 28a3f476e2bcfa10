#include "host_ref/vectors/vector_cases.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>

#include "algo/map/landmark_map.hpp"
#include "host_ref/vectors/rendered_inputs.hpp"

extern "C" {
#include "dsp_kernels/fmepf/fmepf_model.h"
#include "dsp_kernels/fmepf/hist_uv_uyvy.h"
#include "dsp_kernels/recognition/box_counts.h"
#include "dsp_kernels/recognition/class_map_uyvy.h"
}

namespace omninav::vectors {
namespace {

constexpr int kBinShift = 4;  // the trackers' default 16 x 16 bins
constexpr uint64_t kRenderSeed = 20261213;

uint32_t draw(std::mt19937& rng, uint32_t range) { return static_cast<uint32_t>(rng()) % range; }

VectorCase make(const std::string& kernel, const std::string& name, const std::string& source, nlohmann::json params) {
  VectorCase c;
  c.kernel = kernel;
  c.name = name;
  c.source = source;
  c.params = std::move(params);
  return c;
}

std::vector<uint16_t> histogram(const UyvyCrop& crop, int x0, int y0, int w, int h, int shift) {
  std::vector<uint16_t> hist(static_cast<size_t>((256 >> shift) * (256 >> shift)));
  hist_uv_uyvy_cn(crop.bytes.data(), crop.stride(), x0, y0, w, h, shift, hist.data(), nullptr);
  return hist;
}

// The model of a window: normalized histogram (float, for the reference) and its Q15 square roots.
void add_model(VectorCase& c, const std::vector<uint16_t>& hist) {
  double total = 0;
  for (uint16_t v : hist) total += v;
  std::vector<float> prob(hist.size());
  for (size_t b = 0; b < hist.size(); ++b) prob[b] = total > 0 ? static_cast<float>(hist[b] / total) : 0.0f;
  std::vector<int16_t> q15(hist.size());
  fmepf_model_q15(prob.data(), static_cast<int>(prob.size()), q15.data());
  c.add("model_q15", ArrayRole::kInput, "i16", q15);
  c.add("model_prob", ArrayRole::kInput, "f32", prob);
}

UyvyCrop synthetic_crop(std::mt19937& rng, int w, int h, bool flat) {
  UyvyCrop c;
  c.label = "synthetic";
  c.width = w;
  c.height = h;
  c.bytes.resize(static_cast<size_t>(2 * w * h));
  const uint8_t u = static_cast<uint8_t>(draw(rng, 256)), v = static_cast<uint8_t>(draw(rng, 256));
  for (size_t i = 0; i < c.bytes.size(); ++i) {
    const size_t phase = i % 4;
    c.bytes[i] = flat ? (phase == 0 ? u : phase == 2 ? v : 128) : static_cast<uint8_t>(draw(rng, 256));
  }
  return c;
}

void hist_cases(const std::vector<LandmarkTrack>& tracks, std::mt19937& rng, std::vector<VectorCase>& out) {
  auto add = [&](const std::string& name, const std::string& source, const UyvyCrop& crop, int x0, int y0, int w, int h, int shift) {
    VectorCase c = make("hist_uv_uyvy", name, source, {{"stride", crop.stride()}, {"x0", x0}, {"y0", y0}, {"w", w}, {"h", h},
                                                     {"bin_shift", shift}, {"format", "u16 pixel counts, U-major bins"}});
    c.add("frame", ArrayRole::kInput, "u8", crop.bytes);
    out.push_back(std::move(c));
  };
  for (const LandmarkTrack& t : tracks) {
    add(t.first.label, "rendered:" + t.scenario, t.first, 0, 0, t.window, t.window, kBinShift);
    if (!t.later.empty()) {
      const UyvyCrop& r = t.later.front();
      add(r.label + "_odd_x0", "rendered:" + t.scenario, r, r.target_x | 1, r.target_y, t.window - 1, t.window, kBinShift);
    }
  }
  for (int shift = HIST_UV_MIN_BIN_SHIFT; shift <= HIST_UV_MAX_BIN_SHIFT; ++shift) {
    const UyvyCrop noise = synthetic_crop(rng, 24, 6, false);
    add("noise_bin_shift_" + std::to_string(shift), "synthetic", noise, 1, 1, 21, 4, shift);
  }
  const UyvyCrop flat = synthetic_crop(rng, 16, 8, true);
  add("every_pixel_one_bin", "edge", flat, 0, 0, 16, 8, kBinShift);
  // windows on the frame border: the last pixel of the window is the last pixel of the frame
  const UyvyCrop frame = synthetic_crop(rng, 20, 10, false);
  add("border_top_left", "edge", frame, 0, 0, 7, 5, kBinShift);
  add("border_bottom_right_odd", "edge", frame, 13, 5, 7, 5, kBinShift);
  for (int tail = 0; tail < 8; ++tail) {  // pairs mod 4 = 0..3, with a half pair in front / behind
    const UyvyCrop noise = synthetic_crop(rng, 24, 2, false);
    add("tail_x0_" + std::to_string(tail & 1) + "_w" + std::to_string(8 + tail), "edge", noise, tail & 1, 0, 8 + tail, 2, kBinShift);
  }
  // 65535 pixels in one bin: 255 rows of one 257-pixel row (stride 0)
  UyvyCrop row = synthetic_crop(rng, 258, 1, true);
  VectorCase max = make("hist_uv_uyvy", "maximum_count_65535", "edge",
                        {{"stride", 0}, {"x0", 1}, {"y0", 0}, {"w", 257}, {"h", 255}, {"bin_shift", kBinShift}, {"format", "u16 pixel counts, U-major bins"}});
  max.add("frame", ArrayRole::kInput, "u8", row.bytes);
  out.push_back(std::move(max));
}

void bhattacharyya_cases(const std::vector<LandmarkTrack>& tracks, std::mt19937& rng, std::vector<VectorCase>& out) {
  auto add = [&](const std::string& name, const std::string& source, const std::vector<uint16_t>& hist,
                 const std::vector<uint16_t>& model_hist, int shift) {
    int total = 0;
    for (uint16_t v : hist) total += v;
    VectorCase c = make("bhattacharyya", name, source, {{"nbins", hist.size()}, {"total", total}, {"bin_shift", shift},
                                                       {"format", "hist u16 counts; model_q15 sqrt(q) Q15; out rho Q15 + acc (Q24 of sqrt(total) rho)"}});
    c.add("hist", ArrayRole::kInput, "u16", hist);
    add_model(c, model_hist);
    out.push_back(std::move(c));
  };
  for (const LandmarkTrack& t : tracks) {
    const auto model = histogram(t.first, 0, 0, t.window, t.window, kBinShift);
    add(t.first.label + "_self", "rendered:" + t.scenario, model, model, kBinShift);
    for (const UyvyCrop& r : t.later)
      add(r.label, "rendered:" + t.scenario, histogram(r, r.target_x, r.target_y, t.window, t.window, kBinShift), model, kBinShift);
  }
  for (int shift : {3, 4, 5}) {  // the 32 / 16 / 8 bins per axis
    const int nbins = (256 >> shift) * (256 >> shift);
    std::vector<uint16_t> a(static_cast<size_t>(nbins)), b(static_cast<size_t>(nbins));
    for (int i = 0; i < 900; ++i) a[draw(rng, static_cast<uint32_t>(nbins))]++, b[draw(rng, static_cast<uint32_t>(nbins))]++;
    add("random_bins_" + std::to_string(nbins), "synthetic", a, b, shift);
  }
  std::vector<uint16_t> one(256, 0), other(256, 0), full(256, 0);
  one[17] = 900;
  other[200] = 900;
  full[5] = 4095;
  add("disjoint_zero", "edge", one, other, kBinShift);
  add("one_hot_identical", "edge", one, one, kBinShift);
  add("maximum_count_4095", "edge", full, full, kBinShift);
}

void roi_cases(const std::vector<LandmarkTrack>& tracks, std::mt19937& rng, std::vector<VectorCase>& out) {
  auto add = [&](const std::string& name, const std::string& source, const UyvyCrop& region, int win, const std::vector<uint16_t>& model_hist) {
    VectorCase c = make("roi_match", name, source,
                        {{"stride", region.stride()}, {"roi_x0", 0}, {"roi_y0", 0}, {"roi_w", region.width}, {"roi_h", region.height},
                         {"win_w", win}, {"win_h", win}, {"bin_shift", kBinShift},
                         {"format", "best: x0, y0, rho Q15, acc; score map Q15 row-major"}});
    c.add("frame", ArrayRole::kInput, "u8", region.bytes);
    add_model(c, model_hist);
    out.push_back(std::move(c));
  };
  for (const LandmarkTrack& t : tracks) {
    const auto model = histogram(t.first, 0, 0, t.window, t.window, kBinShift);
    for (size_t k = 0; k < std::min<size_t>(2, t.later.size()); ++k) add(t.later[k].label, "rendered:" + t.scenario, t.later[k], t.window, model);
  }
  const UyvyCrop flat = synthetic_crop(rng, 20, 12, true);
  add("flat_region_ties_to_first", "edge", flat, 6, histogram(flat, 0, 0, 6, 6, kBinShift));
  const UyvyCrop noise = synthetic_crop(rng, 10, 10, false);
  add("window_equals_region", "edge", noise, 10, histogram(noise, 0, 0, 10, 10, kBinShift));
  // a search region in the bottom-right corner of the frame, odd-sized window
  const UyvyCrop frame = synthetic_crop(rng, 24, 16, false);
  VectorCase corner = make("roi_match", "border_bottom_right", "edge",
                           {{"stride", frame.stride()}, {"roi_x0", 11}, {"roi_y0", 6}, {"roi_w", 13}, {"roi_h", 10}, {"win_w", 7},
                            {"win_h", 5}, {"bin_shift", kBinShift}, {"format", "best: x0, y0, rho Q15, acc; score map Q15 row-major"}});
  corner.add("frame", ArrayRole::kInput, "u8", frame.bytes);
  add_model(corner, histogram(frame, 2, 2, 7, 5, kBinShift));
  out.push_back(std::move(corner));
}

void weight_cases(const std::vector<LandmarkTrack>& tracks, std::mt19937& rng, std::vector<VectorCase>& out) {
  auto add = [&](const std::string& name, const std::string& source, const std::vector<int16_t>& rho, const std::vector<uint32_t>& prior, int k_q8) {
    VectorCase c = make("particle_weights", name, source, {{"n", rho.size()}, {"k_q8", k_q8}, {"format", "rho Q15; weights Q31; k = 1/(2 sigma^2) UQ8.8"}});
    c.add("rho_q15", ArrayRole::kInput, "i16", rho);
    c.add("prior_q31", ArrayRole::kInput, "u32", prior);
    out.push_back(std::move(c));
  };
  const int k_sigma_01 = 12800;  // sigma = 0.1 -> k = 50
  // real: the coefficients of 100 particles scattered around a landmark's search region
  for (const LandmarkTrack& t : tracks) {
    if (t.later.empty()) continue;
    const UyvyCrop& r = t.later.front();
    const auto model = histogram(t.first, 0, 0, t.window, t.window, kBinShift);
    std::vector<float> prob(model.size());
    for (size_t b = 0; b < model.size(); ++b) prob[b] = static_cast<float>(model[b]) / static_cast<float>(t.window * t.window);
    std::vector<int16_t> m(model.size());
    fmepf_model_q15(prob.data(), static_cast<int>(prob.size()), m.data());
    std::vector<int16_t> rho(100);
    for (auto& v : rho) {
      const int x0 = static_cast<int>(draw(rng, static_cast<uint32_t>(r.width - t.window + 1)));
      const int y0 = static_cast<int>(draw(rng, static_cast<uint32_t>(r.height - t.window + 1)));
      const auto h = histogram(r, x0, y0, t.window, t.window, kBinShift);
      double s = 0;
      for (size_t b = 0; b < h.size(); ++b) s += std::sqrt(static_cast<double>(h[b])) * m[b] / 32768.0;
      v = static_cast<int16_t>(std::min(32767.0, std::floor(s / t.window * 32768.0 + 0.5)));
    }
    add(r.label + "_100_particles", "rendered:" + t.scenario, rho, std::vector<uint32_t>(100, 0x80000000u / 100), k_sigma_01);
  }
  for (int n : {1, 2, 3, 7, 100, 1024}) {  // odd / even tails and the maximum
    std::vector<int16_t> rho(static_cast<size_t>(n));
    std::vector<uint32_t> prior(static_cast<size_t>(n));
    for (auto& v : rho) v = static_cast<int16_t>(draw(rng, 32768));
    for (auto& v : prior) v = draw(rng, 0xC0000000u / static_cast<uint32_t>(n));
    add("random_n" + std::to_string(n), "synthetic", rho, prior, static_cast<int>(draw(rng, 32768)));
  }
  add("uniform_rho", "edge", std::vector<int16_t>(50, 20000), std::vector<uint32_t>(50, 0x80000000u / 50), k_sigma_01);
  std::vector<uint32_t> one_hot(50, 0);
  one_hot[13] = 0x80000000u;
  add("one_hot_prior", "edge", std::vector<int16_t>(50, 100), one_hot, k_sigma_01);
  add("all_zero_prior", "edge", std::vector<int16_t>(50, 100), std::vector<uint32_t>(50, 0), k_sigma_01);
  std::vector<int16_t> far(50, 0);
  far[0] = 32767;
  add("likelihood_underflow", "edge", far, std::vector<uint32_t>(50, 0x80000000u / 50), 32767);
}

void resample_cases(std::mt19937& rng, std::vector<VectorCase>& out) {
  auto add = [&](const std::string& name, const std::string& source, const std::vector<uint32_t>& w, const std::vector<uint16_t>& u) {
    VectorCase c = make("resample", name, source, {{"n", w.size()}, {"u_stride", u.size() == 1 ? 0 : 1},
                                                  {"format", "weights Q31 (any scale, sum < 2^32); offsets UQ0.16; parents u16"}});
    c.add("w_q31", ArrayRole::kInput, "u32", w);
    c.add("u_q16", ArrayRole::kInput, "u16", u);
    out.push_back(std::move(c));
  };
  for (int n : {1, 2, 7, 100, 1024}) {
    std::vector<uint32_t> w(static_cast<size_t>(n));
    for (auto& v : w) v = draw(rng, 0xFFFFFFFFu / static_cast<uint32_t>(n));
    add("systematic_n" + std::to_string(n), "synthetic", w, {static_cast<uint16_t>(draw(rng, 65536))});
    std::vector<uint16_t> u(static_cast<size_t>(n));
    for (auto& v : u) v = static_cast<uint16_t>(draw(rng, 65536));
    add("stratified_n" + std::to_string(n), "synthetic", w, u);
  }
  add("uniform_weights", "edge", std::vector<uint32_t>(100, 0x80000000u / 100), {0});
  std::vector<uint32_t> one_hot(100, 0);
  one_hot[99] = 0x80000000u;
  add("one_hot_last", "edge", one_hot, {65535});
  add("all_zero_weights", "edge", std::vector<uint32_t>(100, 0), {12345});
}

void propagate_cases(std::mt19937& rng, std::vector<VectorCase>& out) {
  auto add = [&](const std::string& name, const std::string& source, const std::vector<int32_t> (&s)[4], uint32_t state, int sp, int sv) {
    VectorCase c = make("propagate_cv", name, source, {{"n", s[0].size()}, {"sigma_pos_q8", sp}, {"sigma_vel_q8", sv},
                                                      {"format", "states Q16.16 px, px/frame; sigmas UQ8.8 px; xorshift32 state"}});
    const char* names[4] = {"x_q16", "y_q16", "vx_q16", "vy_q16"};
    for (int k = 0; k < 4; ++k) c.add(names[k], ArrayRole::kInput, "i32", s[k]);
    c.add("rng_state", ArrayRole::kInput, "u32", std::vector<uint32_t>{state});
    out.push_back(std::move(c));
  };
  for (int n : {1, 3, 100}) {
    std::vector<int32_t> s[4];
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < n; ++i) s[k].push_back(k < 2 ? static_cast<int32_t>(draw(rng, 700u << 16)) : static_cast<int32_t>(draw(rng, 40u << 16)) - (20 << 16));
    add("random_n" + std::to_string(n), "synthetic", s, static_cast<uint32_t>(rng()), 2 * 256, 256);  // the trackers' sigmas 2 px, 1 px
  }
  std::vector<int32_t> edge[4] = {{INT32_MAX - 10, INT32_MIN + 10}, {0, 0}, {INT32_MAX, INT32_MIN}, {0, 0}};
  add("saturation", "edge", edge, 7u, 32767, 32767);
  std::vector<int32_t> still[4] = {{100 << 16}, {50 << 16}, {3 << 15}, {-(1 << 16)}};
  add("zero_noise_zero_state", "edge", still, 0u, 0, 0);
}

// The class box bytes {u_lo, u_hi, v_lo, v_hi} the recognizer kernels take, clamped to 0..255.
std::array<uint8_t, 4> box_bytes(const ColorBox& b) {
  const auto level = [](int v) { return static_cast<uint8_t>(std::clamp(v, 0, 255)); };
  return {level(b.u_lo), level(b.u_hi), level(b.v_lo), level(b.v_hi)};
}

std::vector<uint8_t> class_map(const UyvyCrop& crop, const std::array<uint8_t, 4>& box) {
  std::vector<uint8_t> map(static_cast<size_t>(crop.width * crop.height));
  class_map_uyvy_cn(crop.bytes.data(), crop.stride(), 0, 0, crop.width, crop.height, box.data(), map.data(), crop.width);
  return map;
}

// The Table 1 class with the most members in the crop: the landmark's own colour, so the map
// holds the landmark's disc (ties: the first class).
std::array<uint8_t, 4> busiest_box(const UyvyCrop& crop) {
  std::array<uint8_t, 4> best{};
  long best_members = -1;
  for (const ColorBox& b : table1_color_boxes()) {
    const auto map = class_map(crop, box_bytes(b));
    const long members = std::accumulate(map.begin(), map.end(), 0L);
    if (members > best_members) best_members = members, best = box_bytes(b);
  }
  return best;
}

void class_map_cases(const std::vector<LandmarkTrack>& tracks, std::mt19937& rng, std::vector<VectorCase>& out) {
  auto add = [&](const std::string& name, const std::string& source, const UyvyCrop& crop, int x0, int y0, int w, int h,
                 const std::array<uint8_t, 4>& box, int mask_stride) {
    VectorCase c = make("class_map_uyvy", name, source,
                        {{"stride", crop.stride()}, {"x0", x0}, {"y0", y0}, {"w", w}, {"h", h}, {"mask_stride", mask_stride},
                         {"box_u", box[0] | box[1] << 8}, {"box_v", box[2] | box[3] << 8},
                         {"format", "map bytes 0/1, h rows of mask_stride (bytes past w: 0xA5, untouched); box_u, box_v = lo | hi << 8, inclusive"}});
    c.add("frame", ArrayRole::kInput, "u8", crop.bytes);
    out.push_back(std::move(c));
  };
  for (const LandmarkTrack& t : tracks) {
    if (t.later.empty()) continue;
    const UyvyCrop& r = t.later.front();
    const auto box = busiest_box(r);
    add(r.label, "rendered:" + t.scenario, r, 0, 0, r.width, r.height, box, r.width);
    // a half pair at both ends of every row (odd x0, even end), one row fewer
    add(r.label + "_odd_edges", "rendered:" + t.scenario, r, 1, 1, r.width - 2, r.height - 1, box, r.width);
  }
  const UyvyCrop noise = synthetic_crop(rng, 24, 4, false);
  add("empty_box", "edge", noise, 0, 0, 24, 4, {200, 100, 0, 255}, 24);
  add("full_box", "edge", noise, 0, 0, 24, 4, {0, 255, 0, 255}, 24);
  add("single_level_box", "edge", noise, 0, 0, 24, 4, {noise.bytes[0], noise.bytes[0], 0, 255}, 24);
  for (int tail = 0; tail < 8; ++tail) {  // pairs mod 4 = 0..3, a half pair in front or not, a wider mask stride
    const UyvyCrop strip = synthetic_crop(rng, 24, 2, false);
    add("tail_x0_" + std::to_string(tail & 1) + "_w" + std::to_string(8 + tail), "edge", strip, tail & 1, 0, 8 + tail, 2,
        {64, 192, 64, 192}, 8 + tail + 3);
  }
}

void box_counts_cases(const std::vector<LandmarkTrack>& tracks, std::mt19937& rng, std::vector<VectorCase>& out) {
  constexpr int32_t kUnwritten = 0x5A5A5A5A;  // table cells the call must not touch keep it
  // The table input: rows 0..y_from valid (row 0 zero, then the natural C's sums), the rest and
  // the columns past w the marker.
  auto add = [&](const std::string& name, const std::string& source, const std::vector<uint8_t>& map, int map_stride, int w,
                 int rows, int y_from, int counts_stride) {
    std::vector<int32_t> table(static_cast<size_t>(counts_stride * (rows + 1)), kUnwritten);
    std::fill(table.begin(), table.begin() + w + 1, 0);
    if (y_from > 0) box_counts_rows_cn(map.data(), map_stride, w, 0, y_from, table.data(), counts_stride);
    for (int r = y_from + 1; r <= rows; ++r) std::fill_n(table.begin() + r * counts_stride, w + 1, kUnwritten);
    VectorCase c = make("box_counts_rows", name, source,
                        {{"map_stride", map_stride}, {"w", w}, {"y_from", y_from}, {"y_to", rows}, {"counts_stride", counts_stride},
                         {"format", "map bytes 0/1; counts int32 summed-area table, y_to + 1 rows of counts_stride, rows <= y_from given"}});
    c.add("map", ArrayRole::kInput, "u8", map);
    c.add("counts_in", ArrayRole::kInput, "i32", table);
    out.push_back(std::move(c));
  };
  for (const LandmarkTrack& t : tracks) {
    if (t.later.empty()) continue;
    const UyvyCrop& r = t.later.front();
    const auto map = class_map(r, busiest_box(r));
    add(r.label, "rendered:" + t.scenario, map, r.width, r.width, r.height, 0, r.width + 1);
    // the rebuild after a suppression: from the middle row down
    add(r.label + "_from_row_" + std::to_string(r.height / 2), "rendered:" + t.scenario, map, r.width, r.width, r.height,
        r.height / 2, r.width + 1);
  }
  for (int w = 1; w <= 8; ++w) {  // every tail of the 4-pixel steps, wider strides on both sides
    std::vector<uint8_t> map(static_cast<size_t>((w + 2) * 5));
    for (auto& v : map) v = static_cast<uint8_t>(draw(rng, 2));
    add("tail_w" + std::to_string(w), "edge", map, w + 2, w, 5, 0, w + 3);
  }
  add("all_members_64x32", "edge", std::vector<uint8_t>(64 * 32, 1), 64, 64, 32, 0, 65);
}

}  // namespace

std::vector<VectorCase> build_vector_inputs() {
  std::mt19937 rng(6);
  std::vector<LandmarkTrack> tracks;
  for (const char* scenario : {"fast_motion", "paper_path"}) {
    auto t = rendered_landmark_tracks(scenario, 9, 4, 2, 30, 16, kRenderSeed);
    tracks.insert(tracks.end(), t.begin(), t.end());
  }
  std::vector<VectorCase> cases;
  hist_cases(tracks, rng, cases);
  bhattacharyya_cases(tracks, rng, cases);
  roi_cases(tracks, rng, cases);
  weight_cases(tracks, rng, cases);
  resample_cases(rng, cases);
  propagate_cases(rng, cases);
  class_map_cases(tracks, rng, cases);
  box_counts_cases(tracks, rng, cases);
  return cases;
}

}  // namespace omninav::vectors
