// SPDX-License-Identifier: GPL-2.0-or-later
// daemon_request in a build configured with AE_WITH_HTTP=OFF.
#include "controller/cli/daemon_client.h"

namespace ae::controller::cli {

Result<HttpReply> daemon_request(const DaemonArgs&, const std::string&, const std::string&, const std::string&) {
  return fail("this build has no daemon commands (configured with AE_WITH_HTTP=OFF: no HTTP client)");
}

}  // namespace ae::controller::cli
