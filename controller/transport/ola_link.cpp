// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/transport/ola_link.h"

#include <ola/DmxBuffer.h>
#include <ola/client/StreamingClient.h>

#include <array>

namespace ae::controller {

struct OlaUniverses::Universe {
  std::mutex mutex;
  std::uint16_t rpc_port = 0;
  std::uint32_t universe = 0;
  std::array<std::uint8_t, kDmxSlots> slots{};
  std::unique_ptr<ola::client::StreamingClient> client;

  std::string where() const {
    return "olad on 127.0.0.1:" + std::to_string(rpc_port) + " (universe " + std::to_string(universe) + ")";
  }

  // Called with `mutex` held.
  Status connect() {
    if (client) return ok();
    ola::client::StreamingClient::Options options;
    options.auto_start = false;  // never spawn an olad of our own
    options.server_port = rpc_port;
    auto c = std::make_unique<ola::client::StreamingClient>(options);
    if (!c->Setup())
      return fail(ErrorKind::device_gone, "cannot connect to " + where() + ": is olad running with --rpc-port " +
                                              std::to_string(rpc_port) + "?");
    client = std::move(c);
    return ok();
  }

  // Called with `mutex` held.
  Status send(const std::string& name) {
    AE_TRY(connect(), "failed to write " + name);
    ola::DmxBuffer buffer(slots.data(), static_cast<unsigned int>(slots.size()));
    if (!client->SendDmx(universe, buffer)) {
      client.reset();  // reconnect on the next send
      return fail(ErrorKind::device_gone, "failed to write " + name + ": " + where() + " closed the connection");
    }
    return ok();
  }
};

namespace {

class OlaLink final : public DmxLink {
 public:
  OlaLink(std::shared_ptr<OlaUniverses::Universe> universe, std::string name)
      : universe_{std::move(universe)}, name_{std::move(name)} {}
  Status set_channels(std::uint16_t first, std::span<const std::uint8_t> values) override {
    if (first < 1 || values.empty() || first - 1 + values.size() > kDmxSlots)
      return fail(ErrorKind::invalid_input, "failed to write " + name_ + ": channels " + std::to_string(first) + ".." +
                                                std::to_string(first + values.size() - 1) + " are not within 1-512");
    std::lock_guard lock{universe_->mutex};
    std::copy(values.begin(), values.end(), universe_->slots.begin() + (first - 1));
    return universe_->send(name_);
  }

 private:
  std::shared_ptr<OlaUniverses::Universe> universe_;
  std::string name_;
};

}  // namespace

OlaUniverses& OlaUniverses::process() {
  static OlaUniverses universes;
  return universes;
}

Result<std::unique_ptr<DmxLink>> OlaUniverses::open(std::uint16_t rpc_port, std::uint32_t universe,
                                                    const std::string& name) {
  std::shared_ptr<Universe> shared;
  {
    std::lock_guard lock{mutex_};
    auto& slot = universes_[{rpc_port, universe}];
    shared = slot.lock();
    if (!shared) {
      shared = std::make_shared<Universe>();
      shared->rpc_port = rpc_port;
      shared->universe = universe;
      slot = shared;
    }
  }
  {
    std::lock_guard lock{shared->mutex};
    AE_TRY(shared->connect(), "failed to open " + name);
  }
  return std::unique_ptr<DmxLink>{std::make_unique<OlaLink>(std::move(shared), name)};
}

}  // namespace ae::controller
