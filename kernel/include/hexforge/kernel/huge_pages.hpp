#pragma once
// Lets large, freshly allocated buffers be backed by transparent huge
// pages. On the project's VMs (THP in "madvise" mode) the first touch of a 4 KiB page costs
// ~10 us, so filling a 100 MB buffer page by page costs ~300 ms in faults alone; with 2 MiB
// pages it is ~15 ms. Measured on a 1M-hex MEDIT load: parse 380 -> 250 ms.

#include <algorithm>
#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace hexforge::kernel {

// Advises the kernel to use huge pages for the whole 2 MiB blocks inside [p, p + bytes).
// Call it before the memory is first written. A hint only: failure changes nothing.
inline void adviseHugePages([[maybe_unused]] const void* p, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

// Capacity for n elements, growing by at least half the current capacity: an operation
// that reserves a little more on every round (make-conforming) must not copy the whole
// mesh every time, while one big reservation (subdivide2) still gets exactly what it asks.
template <class Vector>
void reserveGrowing(Vector& v, std::size_t n) {
  if (n <= v.capacity()) return;
  v.reserve(std::max(n, v.capacity() + v.capacity() / 2));
}

template <class Vector>
void reserveHuge(Vector& v, std::size_t n) {
  if (n <= v.capacity()) return;
  reserveGrowing(v, n);
  adviseHugePages(v.data(), v.capacity() * sizeof(typename Vector::value_type));
}

}  // namespace hexforge::kernel
