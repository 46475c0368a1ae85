// SPDX-License-Identifier: GPL-2.0-or-later
// The OLA transport in a build without libola (AE_WITH_OLA=OFF): the same API, where opening a
// universe fails with one clear message. Every other light still works.
#include "controller/transport/ola_link.h"

namespace ae::controller {

struct OlaUniverses::Universe {};

OlaUniverses& OlaUniverses::process() {
  static OlaUniverses universes;
  return universes;
}

Result<std::unique_ptr<DmxLink>> OlaUniverses::open(std::uint16_t /*rpc_port*/, std::uint32_t /*universe*/,
                                                    const std::string& name) {
  static_cast<void>(universes_);
  return fail(ErrorKind::not_found,
              "failed to open " + name + ": built without OLA (this build has no OLA transport: AE_WITH_OLA=OFF)");
}

}  // namespace ae::controller
