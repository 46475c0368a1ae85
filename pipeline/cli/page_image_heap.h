// SPDX-License-Identifier: GPL-2.0-or-later
// Tune glibc's heap for a process that makes and drops page-sized images (35 to 140 MB each at
// A4 300 dpi) many times over.
#pragma once

#include <cstddef>

namespace ae::cli {

/// Call first thing in main, before any thread starts. Keeps large freed blocks in the heap for
/// reuse (glibc would unmap each and the next one would pay its page faults again), uses one
/// arena for all threads, and backs the first `huge_bytes` of heap with transparent huge pages:
/// with 4 KB pages the first touch of those images cost more than rendering them (perf: a fifth
/// of the run in the page-fault handler). Without THP in madvise or always mode, only the first
/// two take effect. A no-op under AddressSanitizer, whose allocator replaces glibc's.
void prepare_heap_for_page_images(std::size_t huge_bytes = std::size_t{3} << 30);

}  // namespace ae::cli
