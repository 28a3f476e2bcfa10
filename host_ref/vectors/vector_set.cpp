#include "host_ref/vectors/vector_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "dsp_kernels/kernels_version.h"
#include "host_ref/common/user_error.hpp"
#include "host_ref/vectors/kernel_runner.hpp"
#include "host_ref/vectors/vector_cases.hpp"

namespace omninav::vectors {
namespace fs = std::filesystem;
namespace {

size_t dtype_size(const std::string& dtype) {
  if (dtype == "u8") return 1;
  if (dtype == "u16" || dtype == "i16") return 2;
  if (dtype == "u32" || dtype == "i32" || dtype == "f32") return 4;
  throw std::runtime_error("unknown dtype '" + dtype + "'");
}

ArrayRole role_from(const std::string& name) {
  if (name == "input") return ArrayRole::kInput;
  if (name == "expected") return ArrayRole::kExpected;
  if (name == "float") return ArrayRole::kFloat;
  throw std::runtime_error("unknown array role '" + name + "'");
}

std::string relative_file(const VectorCase& c) { return c.kernel + "/" + c.name + ".bin"; }

std::vector<uint8_t> case_bytes(const VectorCase& c) {
  std::vector<uint8_t> bytes;
  for (const VectorArray& a : c.arrays) bytes.insert(bytes.end(), a.bytes.begin(), a.bytes.end());
  return bytes;
}

nlohmann::json manifest_of(const std::vector<VectorCase>& cases) {
  nlohmann::json list = nlohmann::json::array();
  for (const VectorCase& c : cases) {
    nlohmann::json arrays = nlohmann::json::array();
    size_t offset = 0;
    for (const VectorArray& a : c.arrays) {
      arrays.push_back({{"name", a.name}, {"role", role_name(a.role)}, {"dtype", a.dtype},
                        {"count", a.bytes.size() / dtype_size(a.dtype)}, {"offset", offset}});
      offset += a.bytes.size();
    }
    const auto bytes = case_bytes(c);
    list.push_back({{"kernel", c.kernel}, {"case", c.name}, {"source", c.source}, {"params", c.params},
                    {"file", relative_file(c)}, {"bytes", bytes.size()}, {"crc32", crc32_ieee(bytes)}, {"arrays", arrays}});
  }
  return {{"generator", "omninav vectors"}, {"kernels", omninav_kernels_version()},
          {"expected", "natural C (*_cn.c); the intrinsic forms must match byte for byte"},
          {"float", "FloatFmepfKernels (algo/tracking), the specification; bounds in each kernel header"},
          {"cases", list}};
}

// vectors/index.txt: the manifest again as whitespace-separated tokens, one case per line, for
// programs without a JSON parser (firmware/vector_check reads it with fscanf on the target).
// Integer parameters only (the manifest's strings are descriptions).
std::string index_of(const std::vector<VectorCase>& cases) {
  std::ostringstream out;
  out << "# omninav vectors index (generated with manifest.json; C readers use this file)\n"
         "# kernel case file bytes crc32 nparams {key value} narrays {name dtype role offset count}\n";
  for (const VectorCase& c : cases) {
    std::vector<std::pair<std::string, long long>> ints;
    for (const auto& [key, value] : c.params.items())
      if (value.is_number_integer()) ints.emplace_back(key, value.get<long long>());
    const auto bytes = case_bytes(c);
    out << c.kernel << " " << c.name << " " << relative_file(c) << " " << bytes.size() << " " << crc32_ieee(bytes) << " "
        << ints.size();
    for (const auto& [key, value] : ints) out << " " << key << " " << value;
    out << " " << c.arrays.size();
    size_t offset = 0;
    for (const VectorArray& a : c.arrays) {
      out << " " << a.name << " " << a.dtype << " " << role_name(a.role) << " " << offset << " " << a.bytes.size() / dtype_size(a.dtype);
      offset += a.bytes.size();
    }
    out << "\n";
  }
  return out.str();
}

std::vector<uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError("cannot read " + path.string());
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_bytes(const fs::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw UserError("cannot write " + path.string());
}

}  // namespace

uint32_t crc32_ieee(const std::vector<uint8_t>& bytes) {
  uint32_t crc = 0xFFFFFFFFu;
  for (uint8_t b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::vector<VectorCase> generate_vector_set() {
  std::vector<VectorCase> cases = build_vector_inputs();
  for (VectorCase& c : cases) {
    const auto expected = run_fixed(c, KernelForm::kNatural);
    const auto intrinsic = run_fixed(c, KernelForm::kIntrinsic);
    for (size_t i = 0; i < expected.size(); ++i)
      if (expected[i].bytes != intrinsic[i].bytes)
        throw std::runtime_error("intrinsic form differs from natural C on " + c.kernel + "/" + c.name + " (" + expected[i].name + ")");
    c.arrays.insert(c.arrays.end(), expected.begin(), expected.end());
    const auto reference = run_float(c);
    c.arrays.insert(c.arrays.end(), reference.begin(), reference.end());
  }
  return cases;
}

void write_vector_set(const std::vector<VectorCase>& cases, const std::string& dir, bool force) {
  const fs::path root(dir);
  if (!force && fs::exists(root / "manifest.json")) throw UserError(root.string() + "/manifest.json exists (use --force to replace)");
  // Nor into a folder of other files: nothing a user wrote gets vector files mixed in without --force.
  if (!force && fs::is_directory(root) && !fs::is_empty(root))
    throw UserError(root.string() + ": folder exists, is not empty and holds no vector set (use --force to write into it)");
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) throw UserError("cannot create " + root.string() + ": " + ec.message());
  for (const VectorCase& c : cases) {
    fs::create_directories(root / c.kernel);
    write_bytes(root / relative_file(c), case_bytes(c));
  }
  const std::string manifest = manifest_of(cases).dump(1) + "\n";
  write_bytes(root / "manifest.json", std::vector<uint8_t>(manifest.begin(), manifest.end()));
  const std::string index = index_of(cases);
  write_bytes(root / "index.txt", std::vector<uint8_t>(index.begin(), index.end()));
}

namespace {
std::vector<VectorCase> cases_of(const nlohmann::json& manifest, const fs::path& root);
}  // namespace

std::vector<VectorCase> read_vector_set(const std::string& dir) {
  const fs::path root(dir);
  const auto text = read_bytes(root / "manifest.json");
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    throw UserError(root.string() + "/manifest.json: " + e.what());
  }
  // A manifest of the wrong shape (a missing key, a string where a number goes, an unknown dtype or
  // role) is bad input, not a bug: one UserError naming the file (fuzz/vector_set found these).
  try {
    return cases_of(manifest, root);
  } catch (const nlohmann::json::exception& e) {
    throw UserError(root.string() + "/manifest.json: " + e.what());
  } catch (const UserError&) {
    throw;
  } catch (const std::runtime_error& e) {  // dtype_size, role_from
    throw UserError(root.string() + "/manifest.json: " + e.what());
  }
}

namespace {

std::vector<VectorCase> cases_of(const nlohmann::json& manifest, const fs::path& root) {
  std::vector<VectorCase> cases;
  for (const auto& entry : manifest.at("cases")) {
    VectorCase c;
    c.kernel = entry.at("kernel").get<std::string>();
    c.name = entry.at("case").get<std::string>();
    c.source = entry.at("source").get<std::string>();
    c.params = entry.at("params");
    const auto bytes = read_bytes(root / entry.at("file").get<std::string>());
    if (bytes.size() != entry.at("bytes").get<size_t>() || crc32_ieee(bytes) != entry.at("crc32").get<uint32_t>())
      throw UserError(entry.at("file").get<std::string>() + ": size or CRC-32 does not match the manifest");
    for (const auto& a : entry.at("arrays")) {
      const size_t offset = a.at("offset").get<size_t>(), count = a.at("count").get<size_t>();
      const size_t item = dtype_size(a.at("dtype").get<std::string>());
      // In this order so that no product or sum can wrap around (a huge count is past the end too).
      if (offset > bytes.size() || count > (bytes.size() - offset) / item)
        throw UserError(entry.at("file").get<std::string>() + ": array past the end of the file");
      const size_t size = count * item;
      c.arrays.push_back({a.at("name").get<std::string>(), role_from(a.at("role").get<std::string>()), a.at("dtype").get<std::string>(),
                          std::vector<uint8_t>(bytes.begin() + static_cast<std::ptrdiff_t>(offset),
                                               bytes.begin() + static_cast<std::ptrdiff_t>(offset + size))});
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace

namespace {

// Elements of one dtype that differ between two arrays of the same size, and the largest
// difference (as a number: float for f32, integer otherwise).
std::string array_change(const VectorArray& was, const VectorArray& now) {
  std::ostringstream msg;
  if (was.bytes.size() != now.bytes.size() || was.dtype != now.dtype) {
    msg << "size or type changed (" << was.bytes.size() << " " << was.dtype << " bytes -> " << now.bytes.size() << " " << now.dtype << ")";
    return msg.str();
  }
  const size_t width = dtype_size(now.dtype), n = now.bytes.size() / width;
  size_t differing = 0;
  double largest = 0.0;
  for (size_t i = 0; i < n; ++i) {
    if (std::memcmp(&was.bytes[i * width], &now.bytes[i * width], width) == 0) continue;
    ++differing;
    double a = 0.0, b = 0.0;
    if (now.dtype == "f32") {
      float fa, fb;
      std::memcpy(&fa, &was.bytes[i * width], 4);
      std::memcpy(&fb, &now.bytes[i * width], 4);
      a = fa, b = fb;
    } else {
      int64_t ia = 0, ib = 0;
      std::memcpy(&ia, &was.bytes[i * width], width);
      std::memcpy(&ib, &now.bytes[i * width], width);
      a = static_cast<double>(ia), b = static_cast<double>(ib);
    }
    largest = std::max(largest, std::fabs(a - b));
  }
  msg << differing << " of " << n << " values differ, max |diff| " << largest;
  return msg.str();
}

}  // namespace

std::vector<std::string> describe_vector_changes(const std::vector<VectorCase>& regenerated, const std::string& dir) {
  std::vector<std::string> lines;
  const std::vector<VectorCase> old = read_vector_set(dir);
  auto find = [](const std::vector<VectorCase>& set, const VectorCase& c) -> const VectorCase* {
    for (const VectorCase& o : set)
      if (o.kernel == c.kernel && o.name == c.name) return &o;
    return nullptr;
  };
  for (const VectorCase& c : regenerated) {
    const VectorCase* was = find(old, c);
    if (was == nullptr) {
      lines.push_back(c.kernel + "/" + c.name + ": new case");
      continue;
    }
    for (const VectorArray& a : c.arrays) {
      const VectorArray* before = nullptr;
      for (const VectorArray& b : was->arrays)
        if (b.name == a.name) before = &b;
      if (before == nullptr) lines.push_back(c.kernel + "/" + c.name + " " + a.name + " (" + role_name(a.role) + "): new array");
      else if (before->bytes != a.bytes)
        lines.push_back(c.kernel + "/" + c.name + " " + a.name + " (" + role_name(a.role) + "): " + array_change(*before, a));
    }
  }
  for (const VectorCase& o : old)
    if (find(regenerated, o) == nullptr) lines.push_back(o.kernel + "/" + o.name + ": removed");
  if (lines.empty()) {
    const std::string manifest = manifest_of(regenerated).dump(1) + "\n";
    if (read_bytes(fs::path(dir) / "manifest.json") != std::vector<uint8_t>(manifest.begin(), manifest.end()))
      lines.push_back("manifest.json: metadata changed (arrays identical)");
  }
  return lines;
}

std::optional<std::string> check_vector_set(const std::string& dir) {
  const fs::path root(dir);
  if (!fs::exists(root / "manifest.json")) throw UserError(root.string() + "/manifest.json not found");
  std::random_device device;
  const fs::path tmp = fs::temp_directory_path() / ("omninav-vectors-" + std::to_string(device()));
  const auto cases = generate_vector_set();
  write_vector_set(cases, tmp.string(), false);
  std::optional<std::string> difference;
  std::vector<std::string> files = {"manifest.json", "index.txt"};
  for (const VectorCase& c : cases) files.push_back(relative_file(c));
  for (const std::string& f : files) {
    if (!fs::exists(root / f)) {
      difference = (root / f).string() + " is missing";
      break;
    }
    const auto want = read_bytes(tmp / f), have = read_bytes(root / f);
    if (want != have) {
      size_t i = 0;
      while (i < want.size() && i < have.size() && want[i] == have[i]) ++i;
      std::ostringstream msg;
      msg << (root / f).string() << " differs from the regenerated file at byte " << i << " (sizes " << have.size() << " / " << want.size() << ")";
      difference = msg.str();
      break;
    }
  }
  fs::remove_all(tmp);
  return difference;
}

}  // namespace omninav::vectors
