#pragma once
// Stable 64-bit hashing for cache keys (same input, same hash on every platform and run).
#include <cstdint>
#include <cstring>
#include <string_view>

namespace mm {

inline uint64_t mix64(uint64_t x) {
  // splitmix64 finalizer
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

class Hasher {
 public:
  explicit Hasher(uint64_t seed = 0x6d756c74696d6174ULL) : h_(mix64(seed)) {}
  Hasher& add_u64(uint64_t v) {
    h_ = mix64(h_ ^ (v + 0x9e3779b97f4a7c15ULL + (h_ << 6) + (h_ >> 2)));
    return *this;
  }
  Hasher& add_i64(int64_t v) { return add_u64(static_cast<uint64_t>(v)); }
  Hasher& add_float(float f) {
    uint32_t b;
    std::memcpy(&b, &f, 4);
    return add_u64(b);
  }
  Hasher& add_bytes(const void* p, size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    add_u64(n);
    while (n >= 8) {
      uint64_t v;
      std::memcpy(&v, c, 8);
      add_u64(v);
      c += 8;
      n -= 8;
    }
    uint64_t tail = 0;
    std::memcpy(&tail, c, n);
    return add_u64(tail);
  }
  Hasher& add_string(std::string_view s) { return add_bytes(s.data(), s.size()); }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_;
};

// Deterministic per-index random numbers from a seed (counter-based: no state, so results do
// not depend on evaluation order or threads).
inline uint64_t hash_u64(uint64_t seed, uint64_t index) {
  return mix64(mix64(seed ^ 0x853c49e6748fea9bULL) + index * 0x9e3779b97f4a7c15ULL);
}
// Uniform in [0, 1).
inline float hash_float(uint64_t seed, uint64_t index) {
  return static_cast<float>(hash_u64(seed, index) >> 40) * (1.0f / 16777216.0f);
}

}  // namespace mm
