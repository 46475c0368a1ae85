// SPDX-License-Identifier: GPL-2.0-or-later
// The libFuzzer entry point; each target is built with -DAE_FUZZ_FN=<name> and calls
// ae::fuzz::<name>(Input), defined in the group's source (decoders.cpp, pipeline_targets.cpp, ...).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_input.h"

namespace ae::fuzz {
void AE_FUZZ_FN(Input in);
}  // namespace ae::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ae::fuzz::AE_FUZZ_FN(ae::fuzz::Input(data, size));
  return 0;
}
