// The recognizer's kernels (dsp_kernels/recognition/): class map and summed-area table, intrinsic
// == natural on >= 5000 seeded random cases each (odd and even x0, every tail length, boxes empty,
// full and in between, guard bands intact), both checked against a brute-force definition written
// here, and their argument checks.
#include <gtest/gtest.h>

#include "dsp_kernels/recognition/box_counts.h"
#include "dsp_kernels/recognition/class_map_uyvy.h"
#include "tests/dsp_kernels/kernel_harness.hpp"

#include <vector>

namespace {

using kernel_test::GuardedBuffer;
using kernel_test::Rng;

constexpr int kFrameW = 96, kFrameH = 24, kStride = 2 * kFrameW;

struct MapCase {
  std::vector<uint8_t> frame;
  int x0, y0, w, h, mask_stride;
  uint8_t box[4];
};

MapCase random_map_case(Rng& rng) {
  MapCase c{std::vector<uint8_t>(static_cast<size_t>(kStride * kFrameH)), 0, 0, 0, 0, 0, {0, 0, 0, 0}};
  c.x0 = rng.uniform(0, 40);
  c.w = rng.uniform(1, kFrameW - c.x0);
  c.y0 = rng.uniform(0, 10);
  c.h = rng.uniform(1, kFrameH - c.y0);
  c.mask_stride = c.w + rng.uniform(0, 9);
  for (int k = 0; k < 4; ++k) c.box[k] = static_cast<uint8_t>(rng.next());
  if (rng.chance(60)) {  // a real box, its edges hit exactly by some pixels
    c.box[0] = static_cast<uint8_t>(rng.uniform(0, 200));
    c.box[1] = static_cast<uint8_t>(c.box[0] + rng.uniform(0, 55));
    c.box[2] = static_cast<uint8_t>(rng.uniform(0, 200));
    c.box[3] = static_cast<uint8_t>(c.box[2] + rng.uniform(0, 55));
  }
  for (auto& b : c.frame) {
    const int pick = rng.uniform(0, 9);
    b = static_cast<uint8_t>(pick < 4 ? c.box[pick] : (pick < 6 ? c.box[pick - 4] + 1 : rng.next()));
  }
  return c;
}

GuardedBuffer<uint8_t> run_map(decltype(&class_map_uyvy) kernel, const MapCase& c, int* status) {
  GuardedBuffer<uint8_t> mask(static_cast<size_t>(c.mask_stride * c.h), 3);  // any alignment
  mask.poison();
  *status = kernel(c.frame.data(), kStride, c.x0, c.y0, c.w, c.h, c.box, mask.data(), c.mask_stride);
  return mask;
}

TEST(ClassMapUyvy, IntrinsicEqualsNaturalEqualsDefinition) {
  Rng rng(7101);
  for (int i = 0; i < kernel_test::kRandomCases; ++i) {
    const MapCase c = random_map_case(rng);
    int sn = 1, si = 1;
    const auto mn = run_map(class_map_uyvy_cn, c, &sn);
    const auto mi = run_map(class_map_uyvy, c, &si);
    ASSERT_EQ(sn, 0);
    ASSERT_EQ(si, 0);
    ASSERT_TRUE(mn.same_bytes(mi)) << "case " << i << " x0 " << c.x0 << " w " << c.w;
    ASSERT_TRUE(mi.guards_intact());
    for (int y = 0; y < c.h; ++y) {
      for (int x = 0; x < c.mask_stride; ++x) {
        const uint8_t got = mn[static_cast<size_t>(y * c.mask_stride + x)];
        if (x >= c.w) {
          ASSERT_EQ(got, 0xCD) << "past the row";  // the stride's padding is not written
          continue;
        }
        const int px = c.x0 + x, row = (c.y0 + y) * kStride;
        const int u = c.frame[static_cast<size_t>(row + 4 * (px / 2))], v = c.frame[static_cast<size_t>(row + 4 * (px / 2) + 2)];
        const bool in = u >= c.box[0] && u <= c.box[1] && v >= c.box[2] && v <= c.box[3];
        ASSERT_EQ(got, in ? 1 : 0) << "case " << i << " pixel " << x << "," << y;
      }
    }
  }
}

TEST(ClassMapUyvy, RestrictionsRejected) {
  std::vector<uint8_t> frame(static_cast<size_t>(kStride * kFrameH), 0), mask(64, 9);
  const uint8_t box[4] = {0, 255, 0, 255};
  for (auto kernel : {class_map_uyvy_cn, class_map_uyvy}) {
    EXPECT_EQ(kernel(frame.data(), kStride, -1, 0, 4, 1, box, mask.data(), 4), -1);
    EXPECT_EQ(kernel(frame.data(), kStride, 0, 0, 0, 1, box, mask.data(), 4), -1);
    EXPECT_EQ(kernel(frame.data(), kStride, 0, 0, 8, 1, box, mask.data(), 4), -1);  // stride < w
    EXPECT_EQ(kernel(frame.data(), kStride, 0, 0, CLASS_MAP_MAX_SIDE + 1, 1, box, mask.data(), 8192), -1);
    EXPECT_EQ(mask[0], 9);
  }
}

TEST(BoxCountsRows, IntrinsicEqualsNaturalEqualsDefinition) {
  Rng rng(7102);
  for (int i = 0; i < kernel_test::kRandomCases; ++i) {
    const int w = rng.uniform(1, 80), h = rng.uniform(1, 30), map_stride = w + rng.uniform(0, 5);
    const int counts_stride = w + 1 + rng.uniform(0, 3), y_from = rng.uniform(0, h - 1), y_to = rng.uniform(y_from + 1, h);
    const int density = rng.uniform(0, 100);
    std::vector<uint8_t> map(static_cast<size_t>(map_stride * h));
    for (auto& b : map) b = rng.chance(density) ? 1 : 0;
    // The valid table up to row y_from (by definition), garbage below it.
    GuardedBuffer<int32_t> table_n(static_cast<size_t>(counts_stride * (h + 1)), 4);  // 4-byte aligned only
    for (size_t k = 0; k < table_n.size(); ++k) table_n[k] = static_cast<int32_t>(rng.next() % 1000);
    std::vector<int32_t> want(table_n.size());
    for (int r = 0; r <= h; ++r) {
      for (int col = 0; col <= w; ++col) {
        int32_t n = 0;
        for (int y = 0; y < r; ++y)
          for (int x = 0; x < col; ++x) n += map[static_cast<size_t>(y * map_stride + x)];
        want[static_cast<size_t>(r * counts_stride + col)] = n;
        if (r <= y_from) table_n[static_cast<size_t>(r * counts_stride + col)] = n;
      }
    }
    GuardedBuffer<int32_t> table_i(table_n.size(), 4);
    std::memcpy(table_i.data(), table_n.data(), table_n.size() * 4);
    ASSERT_EQ(box_counts_rows_cn(map.data(), map_stride, w, y_from, y_to, table_n.data(), counts_stride), 0);
    ASSERT_EQ(box_counts_rows(map.data(), map_stride, w, y_from, y_to, table_i.data(), counts_stride), 0);
    ASSERT_TRUE(table_n.same_bytes(table_i)) << "case " << i << " w " << w;
    ASSERT_TRUE(table_i.guards_intact());
    for (int r = y_from + 1; r <= y_to; ++r)
      for (int col = 0; col <= w; ++col)
        ASSERT_EQ(table_n[static_cast<size_t>(r * counts_stride + col)], want[static_cast<size_t>(r * counts_stride + col)])
            << "case " << i << " row " << r << " column " << col;
  }
}

TEST(BoxCountsRows, RestrictionsRejected) {
  std::vector<uint8_t> map(16, 1);
  std::vector<int32_t> table(32, 7);
  for (auto kernel : {box_counts_rows_cn, box_counts_rows}) {
    EXPECT_EQ(kernel(map.data(), 4, 0, 0, 1, table.data(), 5), -1);
    EXPECT_EQ(kernel(map.data(), 4, 4, 1, 1, table.data(), 5), -1);  // no rows
    EXPECT_EQ(kernel(map.data(), 4, 4, 0, 1, table.data(), 4), -1);  // stride < w + 1
    EXPECT_EQ(table[5], 7);
  }
}

}  // namespace
