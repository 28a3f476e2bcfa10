// Packed (SIMD) and saturating arithmetic of the C64x+ data path, one function per SPRU732
// operation that is more than a line of C. Halfword k of a word is bits 16k..16k+15, byte k bits
// 8k..8k+7. `sat` is set when a result saturates (the CSR.SAT bit of the instructions that set it).
#pragma once

#include <cstdint>

namespace omninav::c64x::packed {

inline int32_t hi_s(uint32_t x) { return int16_t(x >> 16); }
inline int32_t lo_s(uint32_t x) { return int16_t(x & 0xffffu); }
inline uint32_t hi_u(uint32_t x) { return x >> 16; }
inline uint32_t lo_u(uint32_t x) { return x & 0xffffu; }
inline uint32_t byte_u(uint32_t x, int k) { return (x >> (8 * k)) & 0xffu; }
inline int32_t byte_s(uint32_t x, int k) { return int8_t(byte_u(x, k)); }
inline uint32_t halves(int64_t hi, int64_t lo) { return uint32_t(hi) << 16 | (uint32_t(lo) & 0xffffu); }
inline uint32_t bytes(uint32_t b3, uint32_t b2, uint32_t b1, uint32_t b0) {
  return (b3 & 0xffu) << 24 | (b2 & 0xffu) << 16 | (b1 & 0xffu) << 8 | (b0 & 0xffu);
}

inline int64_t clamp(int64_t v, int64_t lo, int64_t hi) { return v < lo ? lo : v > hi ? hi : v; }
inline uint32_t sat32(int64_t v, bool& sat) {
  const int64_t c = clamp(v, INT32_MIN, INT32_MAX);
  if (c != v) sat = true;
  return uint32_t(int32_t(c));
}
inline int64_t sat16(int64_t v) { return clamp(v, -32768, 32767); }
inline int64_t satu16(int64_t v) { return clamp(v, 0, 65535); }
inline int64_t satu8(int64_t v) { return clamp(v, 0, 255); }

template <typename F>
uint32_t per_half(uint32_t a, uint32_t b, F f) { return halves(f(hi_s(a), hi_s(b)), f(lo_s(a), lo_s(b))); }
template <typename F>
uint32_t per_byte_u(uint32_t a, uint32_t b, F f) {
  return bytes(uint32_t(f(byte_u(a, 3), byte_u(b, 3))), uint32_t(f(byte_u(a, 2), byte_u(b, 2))),
               uint32_t(f(byte_u(a, 1), byte_u(b, 1))), uint32_t(f(byte_u(a, 0), byte_u(b, 0))));
}

// ABS / ABS2 saturate the most negative value (SPRU187 _abs, _abs2).
inline uint32_t abs32(uint32_t x) {
  const int64_t v = int32_t(x);
  return uint32_t(int32_t(clamp(v < 0 ? -v : v, 0, INT32_MAX)));
}
inline uint32_t abs2(uint32_t x) {
  auto f = [](int64_t v) { return sat16(v < 0 ? -v : v); };
  return halves(f(hi_s(x)), f(lo_s(x)));
}

inline uint32_t lmbd(uint32_t search, uint32_t x) {
  const uint32_t want = search & 1u;
  for (int i = 31; i >= 0; --i)
    if (((x >> i) & 1u) == want) return uint32_t(31 - i);
  return 32;
}
inline uint32_t clz(uint32_t x) {
  uint32_t n = 0;
  for (uint32_t bit = 1u << 31; bit && !(x & bit); bit >>= 1) ++n;
  return n;
}
inline uint32_t norm(uint32_t x) { return ((x >> 31) ? clz(~x) : clz(x)) - 1u; }

inline uint32_t subc(uint32_t a, uint32_t b) { return a >= b ? ((a - b) << 1) | 1u : a << 1; }

inline uint32_t sshl(uint32_t x, uint32_t count, bool& sat) {
  const int64_t v = int32_t(x);
  if (v == 0) return 0;
  if (count > 31) return sat32(v < 0 ? INT64_MIN / 2 : INT64_MAX / 2, sat);
  return sat32(v * (int64_t(1) << count), sat);
}
// SSHVL / SSHVR: signed shift count clamped to -31..31 (SPRU732 SSHVL).
inline uint32_t sshvl(uint32_t x, uint32_t count, bool& sat) {
  const int32_t c = int32_t(clamp(int32_t(count), -31, 31));
  if (c >= 0) return sshl(x, uint32_t(c), sat);
  return uint32_t(int32_t(x) >> -c);
}
inline uint32_t sshvr(uint32_t x, uint32_t count, bool& sat) {
  const int32_t c = int32_t(clamp(int32_t(count), -31, 31));
  if (c >= 0) return uint32_t(int32_t(x) >> c);
  return sshl(x, uint32_t(-c), sat);
}

inline uint32_t shl(uint32_t x, uint32_t count) { return count > 31 ? 0 : x << count; }
inline uint32_t shr(uint32_t x, uint32_t count) { return uint32_t(int32_t(x) >> (count > 31 ? 31 : count)); }
inline uint32_t shru(uint32_t x, uint32_t count) { return count > 31 ? 0 : x >> count; }
inline uint32_t shr2(uint32_t x, uint32_t count) {
  const uint32_t c = (count & 31u) > 15 ? 15 : (count & 31u);
  return halves(hi_s(x) >> c, lo_s(x) >> c);
}
inline uint32_t shru2(uint32_t x, uint32_t count) {
  const uint32_t c = count & 31u;
  return c > 15 ? 0 : halves(hi_u(x) >> c, lo_u(x) >> c);
}
inline uint32_t rotl(uint32_t x, uint32_t count) {
  const uint32_t c = count & 31u;
  return c ? (x << c) | (x >> (32 - c)) : x;
}

// EXT / EXTU / SET / CLR with csta in bits 9..5 and cstb in bits 4..0 of spec (SPRU732 EXT).
inline uint32_t ext(uint32_t x, uint32_t spec) {
  return uint32_t(int32_t(x << ((spec >> 5) & 31u)) >> (spec & 31u));
}
inline uint32_t extu(uint32_t x, uint32_t spec) { return (x << ((spec >> 5) & 31u)) >> (spec & 31u); }
inline uint32_t field_mask(uint32_t spec) {
  const uint32_t lsb = (spec >> 5) & 31u, msb = spec & 31u;
  if (msb < lsb) return 0;
  return uint32_t(((uint64_t(2) << (msb - lsb)) - 1u) << lsb);
}

inline uint32_t cmp_halves_eq(uint32_t a, uint32_t b) {
  return uint32_t(hi_u(a) == hi_u(b)) << 1 | uint32_t(lo_u(a) == lo_u(b));
}
inline uint32_t cmp_bytes_eq(uint32_t a, uint32_t b) {
  uint32_t r = 0;
  for (int k = 0; k < 4; ++k) r |= uint32_t(byte_u(a, k) == byte_u(b, k)) << k;
  return r;
}
inline uint32_t cmp_halves_gt(uint32_t a, uint32_t b) {
  return uint32_t(hi_s(a) > hi_s(b)) << 1 | uint32_t(lo_s(a) > lo_s(b));
}
inline uint32_t cmp_bytes_gtu(uint32_t a, uint32_t b) {
  uint32_t r = 0;
  for (int k = 0; k < 4; ++k) r |= uint32_t(byte_u(a, k) > byte_u(b, k)) << k;
  return r;
}

inline uint32_t spack2(uint32_t a, uint32_t b) { return halves(sat16(int32_t(a)), sat16(int32_t(b))); }
inline uint32_t spacku4(uint32_t a, uint32_t b) {
  return bytes(uint32_t(satu8(hi_s(a))), uint32_t(satu8(lo_s(a))), uint32_t(satu8(hi_s(b))), uint32_t(satu8(lo_s(b))));
}
inline uint32_t saddus2(uint32_t a, uint32_t b) {
  return halves(satu16(int64_t(hi_u(a)) + hi_s(b)), satu16(int64_t(lo_u(a)) + lo_s(b)));
}
inline uint32_t rpack2(uint32_t a, uint32_t b, bool& sat) {
  return (sshl(a, 1, sat) & 0xffff0000u) | (sshl(b, 1, sat) >> 16);
}

inline uint32_t bitc4(uint32_t x) {
  uint32_t r = 0;
  for (int k = 0; k < 4; ++k) {
    uint32_t v = byte_u(x, k), n = 0;
    for (; v; v >>= 1) n += v & 1u;
    r |= n << (8 * k);
  }
  return r;
}
inline uint32_t bitr(uint32_t x) {
  uint32_t r = 0;
  for (int i = 0; i < 32; ++i) r |= ((x >> i) & 1u) << (31 - i);
  return r;
}
// DEAL: even bits to the low half, odd bits to the high half; SHFL is its inverse (SPRU732).
inline uint32_t deal(uint32_t x) {
  uint32_t r = 0;
  for (int i = 0; i < 16; ++i) r |= ((x >> (2 * i)) & 1u) << i | ((x >> (2 * i + 1)) & 1u) << (16 + i);
  return r;
}
inline uint32_t shfl(uint32_t x) {
  uint32_t r = 0;
  for (int i = 0; i < 16; ++i) r |= ((x >> i) & 1u) << (2 * i) | ((x >> (16 + i)) & 1u) << (2 * i + 1);
  return r;
}
inline uint32_t xpnd2(uint32_t x) { return ((x & 2u) ? 0xffff0000u : 0u) | ((x & 1u) ? 0xffffu : 0u); }
inline uint32_t xpnd4(uint32_t x) {
  uint32_t r = 0;
  for (int k = 0; k < 4; ++k) r |= ((x >> k) & 1u) ? 0xffu << (8 * k) : 0u;
  return r;
}

inline uint32_t smpy(int32_t a16, int32_t b16, bool& sat) {
  const int64_t p = int64_t(a16) * b16 * 2;
  return sat32(p, sat);
}

}  // namespace omninav::c64x::packed
