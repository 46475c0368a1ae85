// SPDX-License-Identifier: GPL-2.0-or-later
// The libFuzzer entry point; each target is built with -DAE_FUZZ_FN=ae::fuzz::<decoder>.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/decoders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  AE_FUZZ_FN(std::span<const std::uint8_t>(data, size));
  return 0;
}
