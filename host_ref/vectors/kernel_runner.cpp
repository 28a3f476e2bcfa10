#include "host_ref/vectors/kernel_runner.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "algo/recognition/class_membership.hpp"
#include "algo/tracking/float_fmepf_kernels.hpp"

extern "C" {
#include "dsp_kernels/fmepf/bhattacharyya.h"
#include "dsp_kernels/fmepf/fmepf_tables.h"
#include "dsp_kernels/fmepf/hist_uv_uyvy.h"
#include "dsp_kernels/fmepf/particle_weights.h"
#include "dsp_kernels/fmepf/propagate_cv.h"
#include "dsp_kernels/fmepf/resample_q31.h"
#include "dsp_kernels/fmepf/roi_match.h"
#include "dsp_kernels/recognition/box_counts.h"
#include "dsp_kernels/recognition/class_map_uyvy.h"
}

namespace omninav::vectors {
namespace {

int p(const VectorCase& c, const char* key) { return c.params.at(key).get<int>(); }
int nbins_of(int bin_shift) { return (256 >> bin_shift) * (256 >> bin_shift); }

void require(int status, const VectorCase& c) {
  if (status != 0) throw std::runtime_error("kernel rejected vector " + c.kernel + "/" + c.name);
}

template <typename T>
VectorArray out(const std::string& name, ArrayRole role, const std::string& dtype, const std::vector<T>& v) {
  VectorCase tmp;
  tmp.add(name, role, dtype, v);
  return tmp.arrays.front();
}

// The standard normal inverse CDF by bisection on erfc (the definition of the kernels' table).
double inverse_normal_cdf(double prob) {
  double lo = -10.0, hi = 10.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < prob ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::vector<VectorArray> fixed_hist(const VectorCase& c, KernelForm form) {
  const auto frame = c.array("frame").as<uint8_t>();
  std::vector<uint16_t> hist(static_cast<size_t>(nbins_of(p(c, "bin_shift")))), scratch(4 * hist.size());
  auto kernel = form == KernelForm::kIntrinsic ? hist_uv_uyvy : hist_uv_uyvy_cn;
  require(kernel(frame.data(), p(c, "stride"), p(c, "x0"), p(c, "y0"), p(c, "w"), p(c, "h"), p(c, "bin_shift"), hist.data(),
                 scratch.data()), c);
  return {out("hist", ArrayRole::kExpected, "u16", hist)};
}

std::vector<VectorArray> fixed_bhattacharyya(const VectorCase& c, KernelForm form) {
  const auto hist = c.array("hist").as<uint16_t>();
  const auto model = c.array("model_q15").as<int16_t>();
  auto kernel = form == KernelForm::kIntrinsic ? bhattacharyya_q15 : bhattacharyya_q15_cn;
  int32_t acc = 0;
  const int32_t rho = kernel(hist.data(), model.data(), p(c, "nbins"), p(c, "total"), &acc);
  if (rho < 0) require(-1, c);
  return {out("rho_q15_acc", ArrayRole::kExpected, "i32", std::vector<int32_t>{rho, acc})};
}

std::vector<VectorArray> fixed_roi_match(const VectorCase& c, KernelForm form) {
  const auto frame = c.array("frame").as<uint8_t>();
  const auto model = c.array("model_q15").as<int16_t>();
  const int positions = (p(c, "roi_w") - p(c, "win_w") + 1) * (p(c, "roi_h") - p(c, "win_h") + 1);
  std::vector<int16_t> map(static_cast<size_t>(positions));
  std::vector<uint16_t> scratch(6 * static_cast<size_t>(nbins_of(p(c, "bin_shift"))));
  roi_match_result best{};
  auto kernel = form == KernelForm::kIntrinsic ? roi_match : roi_match_cn;
  require(kernel(frame.data(), p(c, "stride"), p(c, "roi_x0"), p(c, "roi_y0"), p(c, "roi_w"), p(c, "roi_h"), p(c, "win_w"),
                 p(c, "win_h"), p(c, "bin_shift"), model.data(), map.data(), &best, scratch.data()), c);
  return {out("best_x0_y0_rho_acc", ArrayRole::kExpected, "i32", std::vector<int32_t>{best.x0, best.y0, best.rho_q15, best.acc}),
          out("score_map_q15", ArrayRole::kExpected, "i16", map)};
}

std::vector<VectorArray> fixed_weights(const VectorCase& c, KernelForm form) {
  const auto rho = c.array("rho_q15").as<int16_t>();
  auto w = c.array("prior_q31").as<uint32_t>();
  auto kernel = form == KernelForm::kIntrinsic ? particle_weights : particle_weights_cn;
  require(kernel(rho.data(), p(c, "n"), p(c, "k_q8"), w.data()), c);
  return {out("w_q31", ArrayRole::kExpected, "u32", w)};
}

std::vector<VectorArray> fixed_resample(const VectorCase& c, KernelForm form) {
  const auto w = c.array("w_q31").as<uint32_t>();
  const auto u = c.array("u_q16").as<uint16_t>();
  std::vector<uint16_t> parent(static_cast<size_t>(p(c, "n")));
  auto kernel = form == KernelForm::kIntrinsic ? resample_q31 : resample_q31_cn;
  require(kernel(w.data(), p(c, "n"), u.data(), p(c, "u_stride"), parent.data()), c);
  return {out("parent", ArrayRole::kExpected, "u16", parent)};
}

std::vector<VectorArray> fixed_propagate(const VectorCase& c, KernelForm form) {
  auto x = c.array("x_q16").as<int32_t>(), y = c.array("y_q16").as<int32_t>();
  auto vx = c.array("vx_q16").as<int32_t>(), vy = c.array("vy_q16").as<int32_t>();
  auto state = c.array("rng_state").as<uint32_t>();
  auto kernel = form == KernelForm::kIntrinsic ? propagate_cv : propagate_cv_cn;
  require(kernel(x.data(), y.data(), vx.data(), vy.data(), p(c, "n"), p(c, "sigma_pos_q8"), p(c, "sigma_vel_q8"), state.data()), c);
  return {out("x_q16_out", ArrayRole::kExpected, "i32", x), out("y_q16_out", ArrayRole::kExpected, "i32", y),
          out("vx_q16_out", ArrayRole::kExpected, "i32", vx), out("vy_q16_out", ArrayRole::kExpected, "i32", vy),
          out("rng_state_out", ArrayRole::kExpected, "u32", state)};
}

// The class box of a class_map_uyvy case: box_u, box_v = lo | hi << 8.
std::array<uint8_t, 4> case_box(const VectorCase& c) {
  const int u = p(c, "box_u"), v = p(c, "box_v");
  return {static_cast<uint8_t>(u & 0xFF), static_cast<uint8_t>(u >> 8), static_cast<uint8_t>(v & 0xFF), static_cast<uint8_t>(v >> 8)};
}

std::vector<VectorArray> fixed_class_map(const VectorCase& c, KernelForm form) {
  const auto frame = c.array("frame").as<uint8_t>();
  const auto box = case_box(c);
  std::vector<uint8_t> map(static_cast<size_t>(p(c, "mask_stride") * p(c, "h")), 0xA5);  // bytes past w stay 0xA5
  auto kernel = form == KernelForm::kIntrinsic ? class_map_uyvy : class_map_uyvy_cn;
  require(kernel(frame.data(), p(c, "stride"), p(c, "x0"), p(c, "y0"), p(c, "w"), p(c, "h"), box.data(), map.data(),
                 p(c, "mask_stride")), c);
  return {out("map", ArrayRole::kExpected, "u8", map)};
}

std::vector<VectorArray> fixed_box_counts(const VectorCase& c, KernelForm form) {
  const auto map = c.array("map").as<uint8_t>();
  auto table = c.array("counts_in").as<int32_t>();
  auto kernel = form == KernelForm::kIntrinsic ? box_counts_rows : box_counts_rows_cn;
  require(kernel(map.data(), p(c, "map_stride"), p(c, "w"), p(c, "y_from"), p(c, "y_to"), table.data(), p(c, "counts_stride")), c);
  return {out("counts", ArrayRole::kExpected, "i32", table)};
}

FloatFmepfKernels float_with_model(const VectorCase& c, int bin_shift) {
  FloatFmepfKernels k;
  std::vector<float> prob;
  for (const VectorArray& a : c.arrays)
    if (a.name == "model_prob") prob = a.as<float>();
  if (prob.empty()) prob.assign(static_cast<size_t>(nbins_of(bin_shift)), 1.0f / static_cast<float>(nbins_of(bin_shift)));
  k.set_model(prob.data(), bin_shift);
  return k;
}

}  // namespace

std::vector<VectorArray> run_fixed(const VectorCase& c, KernelForm form) {
  if (c.kernel == "hist_uv_uyvy") return fixed_hist(c, form);
  if (c.kernel == "bhattacharyya") return fixed_bhattacharyya(c, form);
  if (c.kernel == "roi_match") return fixed_roi_match(c, form);
  if (c.kernel == "particle_weights") return fixed_weights(c, form);
  if (c.kernel == "resample") return fixed_resample(c, form);
  if (c.kernel == "propagate_cv") return fixed_propagate(c, form);
  if (c.kernel == "class_map_uyvy") return fixed_class_map(c, form);
  if (c.kernel == "box_counts_rows") return fixed_box_counts(c, form);
  throw std::runtime_error("unknown kernel '" + c.kernel + "'");
}

std::vector<VectorArray> run_float(const VectorCase& c) {
  if (c.kernel == "hist_uv_uyvy") {
    const auto frame = c.array("frame").as<uint8_t>();
    std::vector<uint16_t> hist(static_cast<size_t>(nbins_of(p(c, "bin_shift"))));
    float_with_model(c, p(c, "bin_shift")).hist_uv_uyvy(frame.data(), p(c, "stride"), p(c, "x0"), p(c, "y0"), p(c, "w"), p(c, "h"), hist.data());
    return {out("hist_float", ArrayRole::kFloat, "u16", hist)};
  }
  if (c.kernel == "bhattacharyya") {
    const auto hist = c.array("hist").as<uint16_t>();
    const int shift = p(c, "bin_shift");
    return {out("rho_float", ArrayRole::kFloat, "f32", std::vector<float>{float_with_model(c, shift).bhattacharyya(hist.data(), p(c, "total"))})};
  }
  if (c.kernel == "roi_match") {
    const auto frame = c.array("frame").as<uint8_t>();
    std::vector<float> map(static_cast<size_t>((p(c, "roi_w") - p(c, "win_w") + 1) * (p(c, "roi_h") - p(c, "win_h") + 1)));
    const RoiMatchResult r = float_with_model(c, p(c, "bin_shift")).roi_match(frame.data(), p(c, "stride"), p(c, "roi_x0"), p(c, "roi_y0"),
                                                                            p(c, "roi_w"), p(c, "roi_h"), p(c, "win_w"), p(c, "win_h"), map.data());
    return {out("best_x0_y0_score_float", ArrayRole::kFloat, "f32", std::vector<float>{static_cast<float>(r.x0), static_cast<float>(r.y0), r.score}),
            out("score_map_float", ArrayRole::kFloat, "f32", map)};
  }
  if (c.kernel == "particle_weights") {
    std::vector<float> rho, w;
    for (int16_t r : c.array("rho_q15").as<int16_t>()) rho.push_back(static_cast<float>(std::max<int16_t>(r, 0) / 32768.0));
    for (uint32_t v : c.array("prior_q31").as<uint32_t>()) w.push_back(static_cast<float>(v / 2147483648.0));
    FloatFmepfKernels().weigh_particles(rho.data(), p(c, "n"), static_cast<float>(p(c, "k_q8") / 256.0), w.data());
    return {out("w_float", ArrayRole::kFloat, "f32", w)};
  }
  if (c.kernel == "resample") {
    const auto wq = c.array("w_q31").as<uint32_t>();
    double total = 0.0;
    for (uint32_t v : wq) total += v;
    std::vector<float> w, u;
    for (uint32_t v : wq) w.push_back(total > 0.0 ? static_cast<float>(v / total) : 0.0f);
    for (uint16_t v : c.array("u_q16").as<uint16_t>()) u.push_back(static_cast<float>(v / 65536.0));
    std::vector<int> idx(static_cast<size_t>(p(c, "n")));
    if (p(c, "u_stride") == 0) FloatFmepfKernels().resample_systematic(w.data(), p(c, "n"), u[0], idx.data());
    else FloatFmepfKernels().resample_stratified(w.data(), p(c, "n"), u.data(), idx.data());
    return {out("parent_float", ArrayRole::kFloat, "i32", std::vector<int32_t>(idx.begin(), idx.end()))};
  }
  if (c.kernel == "propagate_cv") {
    const int n = p(c, "n");
    std::vector<float> s[4];
    const char* names[4] = {"x_q16", "y_q16", "vx_q16", "vy_q16"};
    for (int k = 0; k < 4; ++k)
      for (int32_t v : c.array(names[k]).as<int32_t>()) s[k].push_back(static_cast<float>(v / 65536.0));
    uint32_t state = c.array("rng_state").as<uint32_t>()[0];
    std::vector<uint16_t> index(PROPAGATE_CV_STREAMS * static_cast<size_t>(n));
    propagate_cv_draws(&state, n, index.data());  // the kernels' own draws
    std::vector<float> g(index.size());
    for (size_t i = 0; i < g.size(); ++i) g[i] = static_cast<float>(inverse_normal_cdf((index[i] + 0.5) / FMEPF_GAUSS_LUT_SIZE));
    FloatFmepfKernels().propagate_cv(s[0].data(), s[1].data(), s[2].data(), s[3].data(), n, g.data(),
                                     static_cast<float>(p(c, "sigma_pos_q8") / 256.0), static_cast<float>(p(c, "sigma_vel_q8") / 256.0));
    return {out("x_float", ArrayRole::kFloat, "f32", s[0]), out("y_float", ArrayRole::kFloat, "f32", s[1]),
            out("vx_float", ArrayRole::kFloat, "f32", s[2]), out("vy_float", ArrayRole::kFloat, "f32", s[3])};
  }
  if (c.kernel == "class_map_uyvy") {  // the float recognizer's member mask (ClassMembership), pixel by pixel
    auto bytes = c.array("frame").as<uint8_t>();
    const int stride = p(c, "stride"), w = p(c, "w"), h = p(c, "h");
    Frame frame;
    frame.uyvy = cv::Mat(static_cast<int>(bytes.size()) / stride, stride / 2, CV_8UC2, bytes.data()).clone();
    const auto box = case_box(c);
    ColorBox colour;
    colour.u_lo = box[0], colour.u_hi = box[1], colour.v_lo = box[2], colour.v_hi = box[3];
    const ClassMembership members(frame, colour, 0, cv::Rect(p(c, "x0"), p(c, "y0"), w, h));
    std::vector<uint8_t> map(static_cast<size_t>(w * h));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        map[static_cast<size_t>(y * w + x)] = static_cast<uint8_t>(members.count(cv::Rect(p(c, "x0") + x, p(c, "y0") + y, 1, 1)));
    return {out("map_float", ArrayRole::kFloat, "u8", map)};
  }
  if (c.kernel == "box_counts_rows") {  // the float recognizer's table: cv::integral, as ClassMembership::counts
    auto map = c.array("map").as<uint8_t>();
    const int w = p(c, "w"), rows = p(c, "y_to");
    cv::Mat sums;
    cv::integral(cv::Mat(rows, w, CV_8U, map.data(), static_cast<size_t>(p(c, "map_stride"))), sums, CV_32S);
    return {out("counts_float", ArrayRole::kFloat, "i32", std::vector<int32_t>(sums.begin<int32_t>(), sums.end<int32_t>()))};
  }
  throw std::runtime_error("unknown kernel '" + c.kernel + "'");
}

}  // namespace omninav::vectors
