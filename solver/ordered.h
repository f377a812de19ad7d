#pragma once
/// Parallel building blocks whose results depend only on their input, never on the thread count or the
/// scheduling (docs/architecture.md, determinism): prefix sums and order-keeping compaction over fixed-size
/// chunks. Integer sums are exact in any order, and every element lands where the serial loop would put it.
/// Internal to solver/.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <cstdlib>
#include <memory>
#include <new>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <tbb/parallel_for.h>

namespace thrifty::solver {

/// Allocations of at least this many bytes ask for transparent huge pages (FillLater).
inline constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;

/// An allocator whose value-less construction leaves the memory as it is, for plain data (aggregates of numbers)
/// only: a vector of it is sized without a serial pass of stores and page faults, and its pages are first touched
/// by the parallel tasks that fill it. The fill must write every element before it is read.
/// A block of kHugePageBytes or more is aligned to them and advised as huge pages (Linux, where transparent huge
/// pages are on for advised memory): the link vectors a refinement pass allocates afresh took one page fault per
/// 4 KB, a sixth of the library's solve (docs/performance.md, "Less work per link").
template <class T>
struct FillLater : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = FillLater<U>;
  };
  FillLater() = default;
  template <class U>
  FillLater(const FillLater<U>&) noexcept {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePageBytes) return std::allocator<T>::allocate(n);
    const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    void* p = std::aligned_alloc(kHugePageBytes, rounded);
    if (p == nullptr) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    madvise(p, rounded, MADV_HUGEPAGE);  // advice only: without huge pages the memory is as before
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kHugePageBytes) std::allocator<T>::deallocate(p, n);
    else std::free(p);
  }
  template <class U>
  void construct(U*) noexcept {}
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// Elements per chunk: fixed, so that the chunks, and with them the work of each task, never depend on the
/// thread count.
inline constexpr std::size_t kOrderedChunk = 8192;

/// offsets[i] = count(0) + ... + count(i - 1), size n + 1; count(i) is called once for each i, in parallel.
template <class Count>
std::vector<std::size_t> ordered_offsets(std::size_t n, Count count) {
  std::vector<std::size_t> offsets(n + 1, 0);
  const std::size_t chunks = (n + kOrderedChunk - 1) / kOrderedChunk;
  std::vector<std::size_t> chunk_total(chunks + 1, 0);
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    std::size_t sum = 0;
    for (std::size_t i = c * kOrderedChunk, end = std::min(n, i + kOrderedChunk); i < end; ++i) {
      offsets[i + 1] = count(i);
      sum += offsets[i + 1];
    }
    chunk_total[c + 1] = sum;
  });
  for (std::size_t c = 0; c < chunks; ++c) chunk_total[c + 1] += chunk_total[c];
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    std::size_t sum = chunk_total[c];
    for (std::size_t i = c * kOrderedChunk, end = std::min(n, i + kOrderedChunk); i < end; ++i) {
      sum += offsets[i + 1];
      offsets[i + 1] = sum;
    }
  });
  return offsets;
}

/// The elements of `in` whose index passes keep(i), in their order: what a serial loop of push_back gives.
template <class Vector, class Keep>
Vector ordered_compact(const Vector& in, Keep keep) {
  const std::size_t n = in.size();
  std::vector<std::uint8_t> kept(n, 0);
  std::vector<std::size_t> at = ordered_offsets(n, [&](std::size_t i) -> std::size_t {
    kept[i] = keep(i) ? 1 : 0;
    return kept[i];
  });
  Vector out(at[n]);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    if (kept[i]) out[at[i]] = in[i];
  });
  return out;
}

/// The parts one after another, copied in parallel.
template <class Vector>
Vector ordered_concat(const std::vector<Vector>& parts) {
  std::vector<std::size_t> at = ordered_offsets(parts.size(), [&](std::size_t p) { return parts[p].size(); });
  Vector out(at.back());
  tbb::parallel_for(std::size_t(0), parts.size(), [&](std::size_t p) {
    tbb::parallel_for(std::size_t(0), parts[p].size(), [&](std::size_t i) { out[at[p] + i] = parts[p][i]; });
  });
  return out;
}

}  // namespace thrifty::solver
