// One test vector: a kernel call's inputs, the natural-C outputs (the expected bytes every form
// must reproduce) and the float reference's outputs, as named little-endian arrays.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace omninav::vectors {

enum class ArrayRole { kInput, kExpected, kFloat };

struct VectorArray {
  std::string name;
  ArrayRole role = ArrayRole::kInput;
  std::string dtype;  // u8 u16 i16 i32 u32 f32
  std::vector<uint8_t> bytes;

  template <typename T>
  std::vector<T> as() const {
    std::vector<T> v(bytes.size() / sizeof(T));
    if (!v.empty()) std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
    return v;
  }
};

struct VectorCase {
  std::string kernel;  // hist_uv_uyvy, bhattacharyya, roi_match, particle_weights, resample, propagate_cv,
                      // class_map_uyvy, box_counts_rows
  std::string name;
  std::string source;  // "rendered:<scenario>" or "synthetic" or "edge"
  nlohmann::json params;  // scalar arguments and formats
  std::vector<VectorArray> arrays;

  template <typename T>
  void add(const std::string& array, ArrayRole role, const std::string& dtype, const std::vector<T>& values) {
    VectorArray a{array, role, dtype, std::vector<uint8_t>(values.size() * sizeof(T))};
    if (!values.empty()) std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
    arrays.push_back(std::move(a));
  }
  const VectorArray& array(const std::string& array_name) const;
};

std::string role_name(ArrayRole role);

}  // namespace omninav::vectors
