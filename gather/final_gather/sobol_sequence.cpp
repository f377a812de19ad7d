#include "gather/final_gather/sobol_sequence.h"

#include <algorithm>

#include "lang/numerics/hash.h"

namespace thrifty::gather {
namespace {

constexpr float kToUnit = 1.0f / 4294967296.0f;  // 2^-32
constexpr float kOneBelow = 0x1.fffffep-1f;       // the largest float below 1

std::uint32_t reverse_bits(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
}

// Second Sobol' dimension (primitive polynomial x + 1): column i of the generator matrix is
// v_i = v_{i-1} ^ (v_{i-1} >> 1), starting from the top bit. The product with the index is linear over GF(2), so
// it is the xor of one table entry per index byte: table[b][x] = the xor of the columns 8b .. 8b + 7 that x selects.
struct SobolDimension1Table {
  std::uint32_t entry[4][256];
  SobolDimension1Table() {
    std::uint32_t column[32];
    column[0] = 0x80000000u;
    for (int i = 1; i < 32; ++i) column[i] = column[i - 1] ^ (column[i - 1] >> 1);
    for (int b = 0; b < 4; ++b)
      for (std::uint32_t x = 0; x < 256; ++x) {
        std::uint32_t r = 0;
        for (int i = 0; i < 8; ++i)
          if (x & (1u << i)) r ^= column[8 * b + i];
        entry[b][x] = r;
      }
  }
};

std::uint32_t sobol_dimension_1(std::uint32_t index) {
  static const SobolDimension1Table table;
  return table.entry[0][index & 0xffu] ^ table.entry[1][(index >> 8) & 0xffu] ^
         table.entry[2][(index >> 16) & 0xffu] ^ table.entry[3][index >> 24];
}

// Nested uniform scramble (the Laine-Karras hash construction): in bit-reversed order, each step lets a bit depend only on less significant bits of
// the reversed word (the more significant digits of the coordinate), so every elementary interval is permuted
// as a whole and the net property survives. Multiplications by even constants and an addition do that.
// The scramble in the bit-reversed domain: takes and returns reversed words.
std::uint32_t reversed_scramble(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

std::uint32_t nested_scramble(std::uint32_t x, std::uint32_t seed) {
  return reverse_bits(reversed_scramble(reverse_bits(x), seed));
}

float to_unit(std::uint32_t x) { return std::min(static_cast<float>(x) * kToUnit, kOneBelow); }

}  // namespace

glm::vec2 sobol_2d(std::uint32_t index) {
  return {to_unit(reverse_bits(index)), to_unit(sobol_dimension_1(index))};
}

ScrambledSobol::ScrambledSobol(std::uint64_t seed) {
  std::uint64_t h = numerics::hash_combine(seed, 0x5bd1e995u);
  scramble0_ = static_cast<std::uint32_t>(h);
  scramble1_ = static_cast<std::uint32_t>(h >> 32);
  shuffle_ = static_cast<std::uint32_t>(numerics::hash_combine(h, 0x2545f491u));
}

glm::vec2 ScrambledSobol::point(std::uint32_t index) const {
  // Shuffle the order inside every aligned block of 2^k indices, so that two senders do not pair up the same
  // sequence points (one top-level flip of the scramble would correlate them); prefixes keep their point sets.
  index = nested_scramble(index, shuffle_);
  // Dimension 0 is reverse_bits(index); its scramble reverses it back first, so the two reversals cancel.
  return {to_unit(reverse_bits(reversed_scramble(index, scramble0_))),
          to_unit(nested_scramble(sobol_dimension_1(index), scramble1_))};
}

glm::vec2 scrambled_sobol_2d(std::uint32_t index, std::uint64_t seed) { return ScrambledSobol(seed).point(index); }

std::uint32_t select_from_cdf(std::span<const float> cdf, float& u) {
  float total = cdf.back();
  float target = u * total;
  auto it = std::upper_bound(cdf.begin(), cdf.end(), target);
  auto i = static_cast<std::uint32_t>(std::min<std::ptrdiff_t>(it - cdf.begin(), cdf.size() - 1));
  float lo = i == 0 ? 0.0f : cdf[i - 1], hi = cdf[i];
  u = hi > lo ? std::clamp((target - lo) / (hi - lo), 0.0f, kOneBelow) : 0.5f;
  return i;
}

}  // namespace thrifty::gather
