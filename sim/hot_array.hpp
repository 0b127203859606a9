// The storage of the arrays the step streams through (grains, pairs, boundary pairs): a
// std::vector whose data start on a cache line and are followed by kGap bytes that nothing
// uses (docs/performance.md, section 6):
//
// - Alignment: the half kick's AVX2 loads are 32 bytes wide. From malloc an array starts 16
//   bytes into a line, so every other load would cross a cache line; aligned, none does,
//   and the one-thread kick of the base case is about 1.25x faster.
// - The gap: a thread streaming up to the end of its range of an array makes the hardware
//   prefetcher fetch lines beyond it, up to about a page. Where the next array starts right
//   there, those are the first lines of another thread's range, which that thread then has
//   to take back before it can write them, in every step. With the gap those prefetches
//   land on lines nobody writes. Inside an array, at the cut between two threads' ranges,
//   the same happens and there is no room for a gap (WorkSplit::walk walks away from the cut
//   instead).
//
// Arrays of fewer than kGapFrom items get no gap: the world runs loops that short on one
// thread (World::parallel_min, 4,096 by default), and a small scene's state would double.
#pragma once
#include <cstddef>
#include <new>
#include <type_traits>
#include <vector>

namespace chainscope::sim {

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::size_t kLine = 64;
  static constexpr std::size_t kGap = 4096 + kLine;
  static constexpr std::size_t kGapFrom = 4096;  // items
  static constexpr std::size_t gap(std::size_t n) { return n >= kGapFrom ? kGap : 0; }

  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > (static_cast<std::size_t>(-1) - kGap) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(::operator new(n * sizeof(T) + gap(n), std::align_val_t{kLine}));
  }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{kLine}); }

  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using HotArray = std::vector<T, CacheLineAllocator<T>>;

// Bytes a vector holds on the heap, a HotArray's gap included.
template <class T, class A>
std::size_t allocated_bytes(const std::vector<T, A>& v) {
  const std::size_t gap = std::is_same_v<A, CacheLineAllocator<T>> ? CacheLineAllocator<T>::gap(v.capacity()) : 0;
  return v.capacity() * sizeof(T) + gap;
}

}  // namespace chainscope::sim
