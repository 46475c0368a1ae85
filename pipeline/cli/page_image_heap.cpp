// SPDX-License-Identifier: GPL-2.0-or-later
// Why not GLIBC_TUNABLES=glibc.malloc.hugetlb=1: the tunable is read at start-up only, so the
// program had to run itself a second time, paying the dynamic loading and static set-up twice.
// Growing the heap once, advising it and freeing it gives the same backing from inside.
#include "pipeline/cli/page_image_heap.h"

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

#if defined(__SANITIZE_ADDRESS__)  // GCC
#define AE_ASAN_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)  // Clang
#define AE_ASAN_ALLOCATOR 1
#endif
#endif

namespace ae::cli {

namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;  // x86-64 and arm64 (4 KB base pages)
constexpr int kKeepInHeap = 1 << 30;                      // blocks below this come from the heap
}  // namespace

void prepare_heap_for_page_images(std::size_t huge_bytes) {
#if defined(AE_ASAN_ALLOCATOR)
  (void)huge_bytes;
#else
  ::mallopt(M_MMAP_THRESHOLD, kKeepInHeap);
  ::mallopt(M_TRIM_THRESHOLD, -1);  // never give the top of the heap back (mallopt(3)): it keeps its advice
  ::mallopt(M_ARENA_MAX, 1);  // other threads' arenas would map their large blocks afresh
  // Blocks at or above the mmap threshold are mapped on their own, so the reservation is made of
  // pieces just below it; each grows the heap (address space only, nothing is touched yet).
  const std::size_t piece = kKeepInHeap - 4 * kHugePage;
  const std::size_t pieces = (huge_bytes + piece - 1) / piece;
  constexpr std::size_t kMaxPieces = 8;
  void* held[kMaxPieces] = {};
  for (std::size_t i = 0; i < pieces && i < kMaxPieces; ++i) {
    held[i] = std::malloc(piece);
    if (held[i] == nullptr) break;
    const auto begin = (reinterpret_cast<std::uintptr_t>(held[i]) + kHugePage - 1) & ~(kHugePage - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(held[i]) + piece) & ~(kHugePage - 1);
    (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // best effort
  }
  for (void* p : held) std::free(p);  // they merge back into the top of the heap, advised
#endif
}

}  // namespace ae::cli
