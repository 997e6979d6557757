#pragma once
/// Cache-line-aligned storage for hot arrays.
#include <cstddef>
#include <new>

namespace subgrade {

/// Allocator of cache-line-aligned arrays: records read at random places (a pair's body b) then
/// span as few lines as their size allows (a 96-byte record two, not three).
template <class T>
struct CacheAligned {
  using value_type = T;
  static constexpr std::align_val_t kAlign{64};
  CacheAligned() = default;
  template <class U>
  CacheAligned(const CacheAligned<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
  void deallocate(T* p, std::size_t n) noexcept { ::operator delete(p, n * sizeof(T), kAlign); }
  template <class U>
  bool operator==(const CacheAligned<U>&) const noexcept {
    return true;
  }
};

}  // namespace subgrade
