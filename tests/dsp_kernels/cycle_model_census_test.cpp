// The cycle model's tables against the intrinsic census: for each of our kernels, at several
// sizes and data that fix the data-dependent work, every intrinsic's count in the plan
// (per-iteration count x iterations) must equal what the census build of the kernel executed.
// A table that forgets, adds or misnames an intrinsic fails here.
#include "dsp_kernels/c6x/c6x_census.h"
#include "dsp_kernels/c6x/c6x_census_names.h"  // the kernel names below mean their census builds
#include "dsp_kernels/cycle_model/fmepf_plans.h"
#include "dsp_kernels/cycle_model/recognition_plans.h"
#include "dsp_kernels/fmepf/bhattacharyya.h"
#include "dsp_kernels/fmepf/hist_uv_uyvy.h"
#include "dsp_kernels/fmepf/particle_weights.h"
#include "dsp_kernels/fmepf/propagate_cv.h"
#include "dsp_kernels/fmepf/resample_q31.h"
#include "dsp_kernels/fmepf/roi_match.h"
#include "dsp_kernels/recognition/box_counts.h"
#include "dsp_kernels/recognition/class_map_uyvy.h"
#include "tests/dsp_kernels/kernel_harness.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

using kernel_test::GuardedBuffer;

// Every census counter equals the plan's count, and every intrinsic the plan names is one the
// census knows (a misspelt name would otherwise count as zero on both sides).
// uses_intrinsics: false for a call too small to reach any intrinsic (a tail-only row): then the
// census is empty and so must the plan be.
void expect_plan_matches_census(const c64x_kernel_plan& plan, bool uses_intrinsics = true) {
  std::set<std::string> known;
  for (int op = 0; op < C6X_OP_COUNT; ++op) {
    const char* name = c6x_census_name(static_cast<c6x_op>(op));
    known.insert(name);
    EXPECT_EQ(c6x_census_get(static_cast<c6x_op>(op)), c64x_plan_op_count(&plan, name)) << plan.kernel << " " << name;
  }
  for (unsigned r = 0; r < plan.n_runs; ++r) {
    for (const c64x_loop_table* t : {plan.runs[r].loop, plan.runs[r].predicated}) {
      if (t == nullptr) continue;
      for (size_t i = 0; i < t->n_ops; ++i) {
        if (c64x_op_is_intrinsic(t->ops[i].op)) {
          EXPECT_TRUE(known.count(t->ops[i].op)) << t->name << ": " << t->ops[i].op;
        }
      }
    }
  }
  if (uses_intrinsics) {
    EXPECT_GT(c6x_census_total(), 0u);
  } else {
    EXPECT_EQ(c6x_census_total(), 0u);
  }
}

std::vector<uint8_t> random_frame(int width, int height, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<uint8_t> frame(static_cast<size_t>(2 * width * height));
  for (auto& b : frame) b = static_cast<uint8_t>(rng());
  return frame;
}

struct HistCase {
  int x0, w, h, shift;
};

class CensusHist : public ::testing::TestWithParam<HistCase> {};

TEST_P(CensusHist, PlanCountsEqualTheCensus) {
  const HistCase c = GetParam();
  const int width = 96, height = 40, nbins = (256 >> c.shift) * (256 >> c.shift);
  const std::vector<uint8_t> frame = random_frame(width, height, 7u + static_cast<uint32_t>(c.w));
  GuardedBuffer<uint16_t> hist(static_cast<size_t>(nbins)), scratch(4u * static_cast<size_t>(nbins));
  c6x_census_reset();
  ASSERT_EQ(hist_uv_uyvy(frame.data(), 2 * width, c.x0, 3, c.w, c.h, c.shift, hist.data(), scratch.data()), 0);
  c64x_kernel_plan plan;
  cm_hist_uv_uyvy_plan(c.x0, static_cast<unsigned>(c.w), static_cast<unsigned>(c.h), static_cast<unsigned>(c.shift), &plan);
  expect_plan_matches_census(plan);
}

// Even and odd x0, rows with and without tails and half pairs, every bin count.
INSTANTIATE_TEST_SUITE_P(Sizes, CensusHist,
                         ::testing::Values(HistCase{0, 30, 30, 4}, HistCase{1, 30, 30, 4}, HistCase{2, 16, 4, 4},
                                           HistCase{3, 7, 5, 3}, HistCase{4, 2, 1, 5}, HistCase{5, 31, 2, 2},
                                           HistCase{0, 64, 3, 6}));

TEST(CensusBhattacharyya, PlanCountsEqualTheCensus) {
  for (int nbins : {16, 256, 1024}) {
    SCOPED_TRACE(nbins);
    std::mt19937 rng(3);
    GuardedBuffer<uint16_t> hist(static_cast<size_t>(nbins));
    GuardedBuffer<int16_t> model(static_cast<size_t>(nbins));
    for (int b = 0; b < nbins; ++b) {
      hist[static_cast<size_t>(b)] = static_cast<uint16_t>(rng() % 8);
      model[static_cast<size_t>(b)] = static_cast<int16_t>(rng() % 2048);
    }
    int32_t acc = 0;
    c6x_census_reset();
    ASSERT_GE(bhattacharyya_q15(hist.data(), model.data(), nbins, 900, &acc), 0);
    c64x_kernel_plan plan;
    cm_bhattacharyya_q15_plan(static_cast<unsigned>(nbins), &plan);
    expect_plan_matches_census(plan);
  }
}

// roi_match's dense form (a model of 255 non-zero bins): its column updates depend on the data: a
// flat image never updates (both pixels of a step share a bin); stripes of win_w columns make
// every step update.
TEST(CensusRoiMatch, DensePlanCountsEqualTheCensusWithNoneAndAllColumnUpdates) {
  const int width = 80, height = 64, roi = 40, win = 30, shift = 4, nbins = 256;
  for (bool stripes : {false, true}) {
    SCOPED_TRACE(stripes ? "stripes" : "flat");
    std::vector<uint8_t> frame(static_cast<size_t>(2 * width * height), 128);
    if (stripes) {
      for (int y = 0; y < height; ++y) {
        for (int pair = 0; pair < width / 2; ++pair) {
          frame[static_cast<size_t>(y * 2 * width + 4 * pair)] = (pair % win) < win / 2 ? 0 : 255;  // U of the pair
        }
      }
    }
    GuardedBuffer<int16_t> model(nbins);
    for (int b = 0; b < nbins; ++b) model[static_cast<size_t>(b)] = static_cast<int16_t>(b * 7);
    GuardedBuffer<uint16_t> scratch(6u * nbins);
    std::vector<int16_t> score((roi - win + 1) * (roi - win + 1));
    roi_match_result best{};
    c6x_census_reset();
    ASSERT_EQ(roi_match(frame.data(), 2 * width, 10, 6, roi, roi, win, win, shift, model.data(), score.data(), &best,
                        scratch.data()),
              0);
    c64x_kernel_plan plan;
    const unsigned long updates = stripes ? cm_roi_match_dense_max_updates(roi, roi, win, win) : 0;
    ASSERT_FALSE(cm_roi_match_is_sparse(10, roi, win, shift, 255));
    cm_roi_match_plan(10, roi, roi, win, win, shift, 255, updates, &plan);
    expect_plan_matches_census(plan);
  }
}

// The sparse form: its work depends on the number of non-zero model bins (slot groups) and the
// ROI's parity, not on the pixels: every group count 0..4, even and odd origins, random frames.
TEST(CensusRoiMatch, SparsePlanCountsEqualTheCensusForEveryGroupCount) {
  const int width = 96, height = 72, shift = 4, nbins = 256;
  const auto frame = random_frame(width, height, 77);
  struct Case {
    int roi_x0, roi, win, model_bins;
  };
  for (const Case& c : {Case{10, 40, 30, 12}, Case{11, 40, 30, 12}, Case{3, 23, 7, 1}, Case{4, 30, 9, 6},
                        Case{7, 33, 11, 16}, Case{0, 20, 5, 0}, Case{5, 60, 30, 9}}) {
    SCOPED_TRACE(testing::Message() << "x0 " << c.roi_x0 << " roi " << c.roi << " win " << c.win << " K "
                                    << c.model_bins);
    GuardedBuffer<int16_t> model(nbins);
    for (int b = 0; b < nbins; ++b) model[static_cast<size_t>(b)] = 0;
    for (int k = 0; k < c.model_bins; ++k) model[static_cast<size_t>(13 * k + 5)] = static_cast<int16_t>(1000 + k);
    GuardedBuffer<uint16_t> scratch(6u * nbins);
    std::vector<int16_t> score(static_cast<size_t>((c.roi - c.win + 1) * (c.roi - c.win + 1)));
    roi_match_result best{};
    ASSERT_TRUE(cm_roi_match_is_sparse(c.roi_x0, static_cast<unsigned>(c.roi), static_cast<unsigned>(c.win), shift,
                                       static_cast<unsigned>(c.model_bins)));
    c6x_census_reset();
    ASSERT_EQ(roi_match(frame.data(), 2 * width, c.roi_x0, 6, c.roi, c.roi, c.win, c.win, shift, model.data(),
                        score.data(), &best, scratch.data()),
              0);
    c64x_kernel_plan plan;
    cm_roi_match_plan(c.roi_x0, static_cast<unsigned>(c.roi), static_cast<unsigned>(c.roi), static_cast<unsigned>(c.win),
                      static_cast<unsigned>(c.win), shift, static_cast<unsigned>(c.model_bins), 0, &plan);
    if (c.model_bins == 0) {
      EXPECT_EQ(c6x_census_total(), 0u);  // no intrinsic at all: the map is filled with zeros
      for (int op = 0; op < C6X_OP_COUNT; ++op)
        EXPECT_EQ(c64x_plan_op_count(&plan, c6x_census_name(static_cast<c6x_op>(op))), 0u);
    } else {
      expect_plan_matches_census(plan);
    }
  }
}

TEST(CensusParticleWeights, PlanCountsEqualTheCensus) {
  for (int n : {1, 7, 100, 101}) {
    SCOPED_TRACE(n);
    std::mt19937 rng(5);
    GuardedBuffer<int16_t> rho(static_cast<size_t>(n) + 1);
    GuardedBuffer<uint32_t> w(static_cast<size_t>(n) + 1);
    // rho within 100 of each other: every exponent falls inside the likelihood table.
    for (int i = 0; i < n; ++i) {
      rho[static_cast<size_t>(i)] = static_cast<int16_t>(30000 + rng() % 100);
      w[static_cast<size_t>(i)] = 0x80000000u / static_cast<uint32_t>(n);
    }
    c6x_census_reset();
    ASSERT_EQ(particle_weights(rho.data(), n, 20 * 256, w.data()), 0);
    c64x_kernel_plan plan;
    cm_particle_weights_plan(static_cast<unsigned>(n), &plan);
    expect_plan_matches_census(plan);
  }
}

// Uniform weights and all weight on the first particle: the counting walk does the same work for
// both (the plan ignores the boundary steps the walk of resample_q31_cn.c would take).
TEST(CensusResample, PlanCountsEqualTheCensus) {
  for (int n : {1, 9, 100}) {
    for (bool uniform : {true, false}) {
      SCOPED_TRACE(std::to_string(n) + (uniform ? " uniform" : " one-hot"));
      GuardedBuffer<uint32_t> w(static_cast<size_t>(n));
      for (int i = 0; i < n; ++i) w[static_cast<size_t>(i)] = uniform ? 0x80000000u / static_cast<uint32_t>(n) : (i == 0 ? 0x80000000u : 0u);
      const uint16_t u = 12345;
      std::vector<uint16_t> parent(static_cast<size_t>(n));
      c6x_census_reset();
      ASSERT_EQ(resample_q31(w.data(), n, &u, 0, parent.data()), 0);
      c64x_kernel_plan plan;
      cm_resample_q31_plan(static_cast<unsigned>(n), uniform ? static_cast<unsigned long>(n - 1) : 0ul, &plan);
      expect_plan_matches_census(plan);
    }
  }
}

// Even and odd x0, rows with and without quads and tails.
TEST(CensusClassMap, PlanCountsEqualTheCensus) {
  const int width = 96, height = 12;
  const std::vector<uint8_t> frame = random_frame(width, height, 21u);
  const uint8_t box[4] = {60, 160, 70, 180};
  struct Case { int x0, w; bool uses_intrinsics; };
  for (const auto& [x0, w, uses_intrinsics] : std::vector<Case>{{0, 64, true}, {1, 61, true}, {3, 7, false}, {2, 1, false}, {5, 90, true}}) {
    SCOPED_TRACE(std::to_string(x0) + " " + std::to_string(w));
    std::vector<uint8_t> mask(static_cast<size_t>(w * 5));
    c6x_census_reset();
    ASSERT_EQ(class_map_uyvy(frame.data(), 2 * width, x0, 2, w, 5, box, mask.data(), w), 0);
    c64x_kernel_plan plan;
    cm_class_map_uyvy_plan(x0, static_cast<unsigned>(w), 5u, &plan);
    expect_plan_matches_census(plan, uses_intrinsics);
  }
}

TEST(CensusBoxCounts, PlanCountsEqualTheCensus) {
  for (int w : {1, 4, 30, 61}) {
    SCOPED_TRACE(w);
    std::vector<uint8_t> map(static_cast<size_t>(w * 6), 1);
    std::vector<int32_t> table(static_cast<size_t>((w + 1) * 7), 0);
    c6x_census_reset();
    ASSERT_EQ(box_counts_rows(map.data(), w, w, 0, 6, table.data(), w + 1), 0);
    c64x_kernel_plan plan;
    cm_box_counts_rows_plan(static_cast<unsigned>(w), 6u, &plan);
    expect_plan_matches_census(plan, w > 1);  // one column is all tail
  }
}

TEST(CensusPropagate, PlanCountsEqualTheCensus) {
  for (int n : {1, 100}) {
    SCOPED_TRACE(n);
    std::vector<int32_t> x(static_cast<size_t>(n), 1000), y(static_cast<size_t>(n), 2000), vx(static_cast<size_t>(n), 3),
        vy(static_cast<size_t>(n), -3);
    uint32_t state = 12345;
    c6x_census_reset();
    ASSERT_EQ(propagate_cv(x.data(), y.data(), vx.data(), vy.data(), n, 256, 64, &state), 0);
    c64x_kernel_plan plan;
    cm_propagate_cv_plan(static_cast<unsigned>(n), &plan);
    expect_plan_matches_census(plan);
  }
}

}  // namespace
