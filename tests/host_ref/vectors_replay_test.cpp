// The committed vectors (vectors/manifest.json): both kernel forms reproduce every expected
// array byte for byte; the float arrays agree with the fixed ones within the stated bounds; the
// set is small; and the regeneration check passes (`omninav vectors --out vectors --check`).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "host_ref/vectors/kernel_runner.hpp"
#include "host_ref/vectors/vector_set.hpp"

namespace omninav::vectors {
namespace {

const std::string kVectors = std::string(OMNINAV_SOURCE_DIR) + "/vectors";

TEST(VectorsReplay, BothFormsReproduceEveryCommittedVector) {
  const auto cases = read_vector_set(kVectors);
  ASSERT_GE(cases.size(), 60u);
  for (const VectorCase& c : cases) {
    for (KernelForm form : {KernelForm::kNatural, KernelForm::kIntrinsic}) {
      for (const VectorArray& got : run_fixed(c, form)) {
        const VectorArray& want = c.array(got.name);
        ASSERT_EQ(want.role, ArrayRole::kExpected);
        ASSERT_EQ(got.bytes, want.bytes) << c.kernel << "/" << c.name << " " << got.name
                                         << (form == KernelForm::kIntrinsic ? " (intrinsic)" : " (natural)");
      }
    }
  }
}

TEST(VectorsReplay, FloatOutputsAgreeWithTheFixedOnes) {
  int rounding_ties = 0, recognizer_cases = 0;
  for (const VectorCase& c : read_vector_set(kVectors)) {
    if (c.kernel == "hist_uv_uyvy") {
      EXPECT_EQ(c.array("hist").bytes, c.array("hist_float").bytes) << c.name;  // identical
    } else if (c.kernel == "bhattacharyya") {
      const auto fixed = c.array("rho_q15_acc").as<int32_t>();
      const auto hist = c.array("hist").as<uint16_t>();
      int k = 0;
      for (uint16_t v : hist) k += v != 0;
      const int total = c.params.at("total").get<int>();
      const double bound = std::ldexp(std::sqrt(static_cast<double>(k) / total), -10) + std::ldexp(std::sqrt(k), -16) + std::ldexp(1.0, -15) + 1e-6;
      EXPECT_NEAR(fixed[0] / 32768.0, c.array("rho_float").as<float>()[0], bound) << c.name;
    } else if (c.kernel == "resample") {
      // identical except where the float32 reference's running sum rounds across a boundary: there
      // the pointer must sit within float rounding (n * 2^-24 of the total) of that boundary
      const auto fixed = c.array("parent").as<uint16_t>();
      const auto ref = c.array("parent_float").as<int32_t>();
      const auto w = c.array("w_q31").as<uint32_t>();
      const auto u = c.array("u_q16").as<uint16_t>();
      const double n = static_cast<double>(fixed.size());
      double total = 0;
      for (uint32_t v : w) total += v;
      for (size_t j = 0; j < fixed.size(); ++j) {
        if (fixed[j] == ref[j] || total == 0) continue;
        ++rounding_ties;
        const double pointer = (static_cast<double>(j) + u[u.size() == 1 ? 0 : j] / 65536.0) / n;
        double boundary = 0;  // the cumulative weight between the two answers
        for (int i = 0; i <= std::min<int>(fixed[j], ref[j]); ++i) boundary += w[static_cast<size_t>(i)] / total;
        EXPECT_LE(std::abs(pointer - boundary), n * std::ldexp(1.0, -24)) << c.name << " pointer " << j;
      }
    } else if (c.kernel == "roi_match") {
      const auto fixed = c.array("best_x0_y0_rho_acc").as<int32_t>();
      const auto ref = c.array("best_x0_y0_score_float").as<float>();
      EXPECT_NEAR(fixed[2] / 32768.0, ref[2], 1e-3) << c.name;
    } else if (c.kernel == "class_map_uyvy") {
      // identical: the float recognizer's member mask (ClassMembership), its w x h area row by row
      const auto map = c.array("map").as<uint8_t>();
      const int w = c.params.at("w").get<int>(), h = c.params.at("h").get<int>(), stride = c.params.at("mask_stride").get<int>();
      std::vector<uint8_t> area;
      for (int y = 0; y < h; ++y) area.insert(area.end(), map.begin() + y * stride, map.begin() + y * stride + w);
      EXPECT_EQ(area, c.array("map_float").as<uint8_t>()) << c.name;
      ++recognizer_cases;
    } else if (c.kernel == "box_counts_rows") {
      // identical: cv::integral's table (ClassMembership::counts), columns 0..w of rows 0..y_to
      const auto table = c.array("counts").as<int32_t>();
      const int w = c.params.at("w").get<int>(), rows = c.params.at("y_to").get<int>(), stride = c.params.at("counts_stride").get<int>();
      std::vector<int32_t> sums;
      for (int y = 0; y <= rows; ++y) sums.insert(sums.end(), table.begin() + y * stride, table.begin() + y * stride + w + 1);
      EXPECT_EQ(sums, c.array("counts_float").as<int32_t>()) << c.name;
      ++recognizer_cases;
    }
  }
  EXPECT_GE(recognizer_cases, 30);  // the committed class map and box count cases were all seen
  std::printf("resampling: %d pointers where the float32 reference rounds across a boundary tie\n", rounding_ties);
}

TEST(VectorsReplay, CommittedSetIsSmall) {
  uintmax_t total = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kVectors))
    if (entry.is_regular_file()) total += entry.file_size();
  EXPECT_LT(total, 2u * 1024 * 1024);
}

TEST(VectorsRegeneration, CommittedVectorsRegenerateByteForByte) {
  const auto difference = check_vector_set(kVectors);
  EXPECT_FALSE(difference.has_value()) << *difference;
}

TEST(VectorsRegeneration, CheckNamesTheFirstDifference) {
  // Per process: a shared /tmp name let two checkouts' test runs delete each other's copy.
  const auto tmp = std::filesystem::temp_directory_path() / ("omninav-vectors-tamper-test-" + std::to_string(getpid()));
  std::filesystem::remove_all(tmp);
  std::filesystem::copy(kVectors, tmp, std::filesystem::copy_options::recursive);
  {  // flip one byte of one expected output
    std::fstream f(tmp / "resample" / "systematic_n100.bin", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-1, std::ios::end);
    f.put('\x7F');
  }
  const auto difference = check_vector_set(tmp.string());
  ASSERT_TRUE(difference.has_value());
  EXPECT_NE(difference->find("resample/systematic_n100.bin differs"), std::string::npos) << *difference;
  std::filesystem::remove_all(tmp);
}

}  // namespace
}  // namespace omninav::vectors
