// A std::vector whose storage starts on a cache line (64 bytes), so the
// planner's kernels can lay their vectors on whole lines: a vector load that
// straddles two lines costs about half again as much on the CPUs measured.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace prismbot {
namespace planner {

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::size_t kAlign = 64;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(kAlign)));
  }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(kAlign)); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const {
    return true;
  }
  template <class U>
  bool operator!=(const CacheLineAllocator<U>&) const {
    return false;
  }
};

template <class T>
using AlignedBuffer = std::vector<T, CacheLineAllocator<T>>;

// Elements of T on one cache line.
template <class T>
constexpr std::size_t perLine() {
  return CacheLineAllocator<T>::kAlign / sizeof(T);
}
// n rounded up to whole cache lines of T.
template <class T>
constexpr std::size_t wholeLines(std::size_t n) {
  return (n + perLine<T>() - 1) / perLine<T>() * perLine<T>();
}
// Index j rounded down to the start of its cache line (in an aligned buffer).
template <class T>
constexpr std::size_t lineStart(std::size_t j) {
  return j / perLine<T>() * perLine<T>();
}

}  // namespace planner
}  // namespace prismbot
