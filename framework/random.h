#pragma once
// Counter-based random numbers: a sample is a pure function of (stream, index), so a random
// block keeps no generator state at all — nothing in the block, nothing to share between
// contexts or threads — and any sample can be recomputed. The stream of a leaf in a context is
// derived from the context's seed (Context::SetRandomSeed) and the leaf's path in the diagram
// (LeafContext::random_stream), so the same seed gives the same run on any thread, and two random
// blocks of one diagram draw independent streams.
#include <cmath>
#include <cstdint>
#include <string_view>

namespace blocksim {

/// SplitMix64's finalizer (Steele, Lea, Flood 2014): a bijective 64-bit mix whose outputs pass
/// BigCrush when fed a counter.
inline std::uint64_t Mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// A stable 64-bit id of a name (FNV-1a, then mixed): a leaf's path → its stream within a seed.
inline std::uint64_t StreamId(std::string_view name) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001B3ull;
  return Mix64(h);
}

/// Uniform on [0, 1), 53 random bits, sample `index` of `stream`.
inline double UniformAt(std::uint64_t stream, std::uint64_t index) {
  return static_cast<double>(Mix64(stream ^ Mix64(index)) >> 11) * 0x1.0p-53;
}

/// Standard normal, sample `index` of `stream` (Box–Muller on two uniforms of their own).
inline double GaussianAt(std::uint64_t stream, std::uint64_t index) {
  const double u1 = UniformAt(stream, 2 * index), u2 = UniformAt(stream, 2 * index + 1);
  return std::sqrt(-2.0 * std::log1p(-u1)) * std::cos(2.0 * M_PI * u2);  // 1 − u1 ∈ (0, 1]
}

}  // namespace blocksim
