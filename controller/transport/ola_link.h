// SPDX-License-Identifier: GPL-2.0-or-later
// DMX universes of the local olad (Open Lighting Architecture) through libola's StreamingClient.
//
// olad keeps one buffer per client and universe, and with several clients on a universe it
// merges them (LTP by default: the latest client wins the whole universe). So every light of
// this process on one universe shares one client and one 512-slot buffer: a light sets its
// channels and the whole universe is sent. The client never starts olad itself (auto_start
// off); a refused connection or a closed one is ErrorKind::device_gone and the next send (after
// the Writer's reopen) connects again. DMX wants steady re-sends: the driver's refresh does that.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "firmware_iface/link/dmx_link.h"

namespace ae::controller {

class OlaUniverses {
 public:
  /// The one set of universes of this process (shared by every SystemLinks).
  [[nodiscard]] static OlaUniverses& process();

  /// A link to `universe` of the olad listening on 127.0.0.1:`rpc_port`, connected on return.
  /// @param[in] name  the light in every error ("ola:1/4")
  [[nodiscard]] Result<std::unique_ptr<DmxLink>> open(std::uint16_t rpc_port, std::uint32_t universe,
                                                      const std::string& name);

  struct Universe;  // the client, the buffer and their mutex (defined with libola)

 private:
  std::mutex mutex_;
  std::map<std::pair<std::uint16_t, std::uint32_t>, std::weak_ptr<Universe>> universes_;
};

}  // namespace ae::controller
