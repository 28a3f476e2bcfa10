// The intrinsic census: the census build of each kernel gives the same outputs as the normal one,
// counts the intrinsics its loops execute (closed-form counts for known sizes), and the normal
// build counts nothing.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "dsp_kernels/c6x/c6x_census.h"
#include "dsp_kernels/fmepf/bhattacharyya.h"
#include "dsp_kernels/fmepf/hist_uv_uyvy.h"
#include "tests/dsp_kernels/kernel_harness.hpp"

// The census variants (c6x_census_names.h renames hist_uv_uyvy -> hist_uv_uyvy_census, ...).
extern "C" {
int hist_uv_uyvy_census(const uint8_t*, int, int, int, int, int, int, uint16_t*, uint16_t*);
int32_t bhattacharyya_q15_census(const uint16_t*, const int16_t*, int, int, int32_t*);
}

namespace {

using kernel_test::GuardedBuffer;

TEST(C6xCensus, NamesTableCoversEveryOp) {
  for (int op = 0; op < C6X_OP_COUNT; ++op) {
    EXPECT_EQ(c6x_census_name(static_cast<c6x_op>(op))[0], '_') << op;
    EXPECT_STRNE(c6x_census_instruction(static_cast<c6x_op>(op)), "?");
  }
  EXPECT_STREQ(c6x_census_name(C6X_OP_DOTPU4), "_dotpu4");
  EXPECT_STREQ(c6x_census_instruction(C6X_OP_MEM8_CONST), "LDNDW");
  EXPECT_STREQ(c6x_census_name(C6X_OP_COUNT), "?");
  EXPECT_EQ(c6x_census_get(C6X_OP_COUNT), 0u);
}

TEST(C6xCensus, HistogramCountsMatchItsLoopStructure) {
  // 16-pixel rows from an even x0: 8 pairs = 2 iterations of 4 pairs per row, no tails
  const int w = 16, h = 4, shift = 4, nbins = 256;
  std::vector<uint8_t> frame(2 * 32 * 8);
  for (size_t i = 0; i < frame.size(); ++i) frame[i] = static_cast<uint8_t>(i * 37);
  GuardedBuffer<uint16_t> hist(nbins), census_hist(nbins), scratch(4 * nbins);
  ASSERT_EQ(hist_uv_uyvy(frame.data(), 64, 2, 1, w, h, shift, hist.data(), scratch.data()), 0);
  EXPECT_EQ(c6x_census_total(), 0u) << "the normal build must not count";
  c6x_census_reset();
  ASSERT_EQ(hist_uv_uyvy_census(frame.data(), 64, 2, 1, w, h, shift, census_hist.data(), scratch.data()), 0);
  EXPECT_TRUE(hist.same_bytes(census_hist));
  const unsigned long long quads = 2 * h;
  EXPECT_EQ(c6x_census_get(C6X_OP_MEM8_CONST), 2 * quads);
  EXPECT_EQ(c6x_census_get(C6X_OP_PACKL4), 2 * quads);
  EXPECT_EQ(c6x_census_get(C6X_OP_SHRU2), 2 * quads);
  EXPECT_EQ(c6x_census_get(C6X_OP_DOTPU4), 4 * quads);
  EXPECT_EQ(c6x_census_get(C6X_OP_MEM4_CONST), 0u);
  EXPECT_EQ(c6x_census_get(C6X_OP_AMEM8), static_cast<unsigned long long>(nbins + nbins / 4));  // zeroing + merged stores
  EXPECT_EQ(c6x_census_get(C6X_OP_AMEM8_CONST), static_cast<unsigned long long>(nbins));        // 4 sub-histograms
  EXPECT_EQ(c6x_census_get(C6X_OP_ADD2), static_cast<unsigned long long>(6 * nbins / 4));
  // odd x0 and a 3-pair tail: one half pair in front, 3 tail pairs, one half pair behind
  c6x_census_reset();
  ASSERT_EQ(hist_uv_uyvy_census(frame.data(), 64, 1, 0, 8, 1, shift, census_hist.data(), scratch.data()), 0);
  EXPECT_EQ(c6x_census_get(C6X_OP_MEM8_CONST), 0u);
  EXPECT_EQ(c6x_census_get(C6X_OP_MEM4_CONST), 5u);
}

TEST(C6xCensus, BhattacharyyaCountsFourBinsPerIteration) {
  const int nbins = 64;
  GuardedBuffer<uint16_t> hist(nbins);
  GuardedBuffer<int16_t> model(nbins);
  for (int b = 0; b < nbins; ++b) hist[static_cast<size_t>(b)] = static_cast<uint16_t>(b), model[static_cast<size_t>(b)] = 4096;
  c6x_census_reset();
  const int32_t rho = bhattacharyya_q15_census(hist.data(), model.data(), nbins, 2016, nullptr);
  EXPECT_EQ(rho, bhattacharyya_q15(hist.data(), model.data(), nbins, 2016, nullptr));
  EXPECT_EQ(c6x_census_get(C6X_OP_AMEM8_CONST), 16u);
  EXPECT_EQ(c6x_census_get(C6X_OP_MEM8_CONST), 16u);  // the model, 4 weights per non-aligned load
  EXPECT_EQ(c6x_census_get(C6X_OP_AMEM4_CONST), 0u);
  EXPECT_EQ(c6x_census_get(C6X_OP_EXTU), 64u);  // one masked table index per bin
  EXPECT_EQ(c6x_census_get(C6X_OP_DOTP2), 32u);
  EXPECT_EQ(c6x_census_get(C6X_OP_PACK2), 32u);
  c6x_census_reset();
  EXPECT_EQ(c6x_census_total(), 0u);
}

}  // namespace
