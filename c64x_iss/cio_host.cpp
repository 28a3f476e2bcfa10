#include "c64x_iss/cio_host.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

namespace omninav::c64x {

namespace {
// Commands (libgloss/tic6x/syscalls.c, TI's CIO command codes).
constexpr uint8_t kOpen = 0xf0, kClose = 0xf1, kRead = 0xf2, kWrite = 0xf3, kLseek = 0xf4;
constexpr uint32_t kMaxTransfer = 4096;  // newlib's BUFSIZ caps every read/write of the target

// The buffer's length words are in the target's (little-endian) order. The 16/32-bit parameters
// are big endian as newlib 3.3's libgloss/tic6x sends them: its SWAPSHORT/SWAPINT are compiled in
// by `#ifdef _BIG_ENDIAN`, which newlib always defines (to 4321, as a byte-order value), so a
// little-endian C64x+ swaps every parameter. The host follows the library that is linked.
int32_t le32(const uint8_t* p) { return int32_t(uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24); }
int16_t s16(const uint8_t* p) { return int16_t(p[0] << 8 | p[1]); }
int32_t s32(const uint8_t* p) { return int32_t(uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3])); }
}  // namespace

CioHost::CioHost(std::string root, std::ostream& out) : root_(std::move(root)), out_(out) {}

CioHost::~CioHost() {
  for (auto& [fd, f] : files_) std::fclose(f);
}

void CioHost::serve(Memory& memory, uint32_t buffer) {
  uint8_t head[13];
  memory.read_bytes(buffer, head, sizeof head);
  const uint32_t length = uint32_t(le32(head));
  const uint8_t command = head[4];
  const uint8_t* params = head + 5;
  std::vector<uint8_t> data(std::min(length, kMaxTransfer + 256));
  memory.read_bytes(buffer + 13, data.data(), data.size());

  uint8_t reply[12] = {};
  std::vector<uint8_t> reply_data;
  auto put16 = [&](int16_t v) { reply[4] = uint8_t(uint16_t(v) >> 8); reply[5] = uint8_t(v); };
  auto put32 = [&](int32_t v) { for (int i = 0; i < 4; ++i) reply[4 + i] = uint8_t(uint32_t(v) >> (24 - 8 * i)); };

  switch (command) {
    case kOpen: {
      const int fd = s16(params), flags = s16(params + 2);
      std::string path(reinterpret_cast<const char*>(data.data()), strnlen(reinterpret_cast<const char*>(data.data()), data.size()));
      if (!path.empty() && path[0] != '/') path = root_ + "/" + path;
      std::FILE* f = (flags & 3) == 0 ? std::fopen(path.c_str(), "rb") : nullptr;
      if (f) {
        if (files_.count(fd)) std::fclose(files_[fd]);
        files_[fd] = f;
      }
      put16(int16_t(f ? fd : -1));
      break;
    }
    case kClose: {
      const auto it = files_.find(s16(params));
      if (it != files_.end()) {
        std::fclose(it->second);
        files_.erase(it);
      }
      put16(it != files_.end() ? 0 : -1);
      break;
    }
    case kRead: {
      const auto it = files_.find(s16(params));
      const uint32_t want = std::min<uint32_t>(uint16_t(s16(params + 2)), kMaxTransfer);
      reply_data.resize(want);
      const size_t got = it != files_.end() ? std::fread(reply_data.data(), 1, want, it->second) : 0;
      reply_data.resize(got);
      put16(it != files_.end() ? int16_t(got) : int16_t(-1));
      break;
    }
    case kWrite: {
      const int fd = s16(params);
      const uint32_t n = std::min<uint32_t>(std::min<uint32_t>(uint16_t(s16(params + 2)), kMaxTransfer), uint32_t(data.size()));
      if (fd == 1 || fd == 2) out_.write(reinterpret_cast<const char*>(data.data()), n);
      put16(fd == 1 || fd == 2 ? int16_t(n) : int16_t(-1));
      break;
    }
    case kLseek: {
      const auto it = files_.find(s16(params));
      int32_t result = -1;
      if (it != files_.end() && std::fseek(it->second, s32(params + 2), s16(params + 6)) == 0)
        result = int32_t(std::ftell(it->second));
      put32(result);
      break;
    }
    default:
      put16(-1);
      break;
  }
  const uint32_t out_length = uint32_t(reply_data.size());
  for (int i = 0; i < 4; ++i) reply[i] = uint8_t(out_length >> (8 * i));
  memory.load_bytes(buffer, reply, sizeof reply);
  memory.load_bytes(buffer + sizeof reply, reply_data.data(), reply_data.size());
}

}  // namespace omninav::c64x
