// SPDX-License-Identifier: GPL-2.0-or-later
// ola:UNIVERSE/CHANNEL against a real olad that the test starts and stops itself (Debian ola;
// skipped when absent, failed under CI=true). Nothing may leave the machine: the config folder
// is written first with every plugin disabled but the Dummy one, olad runs on free loopback
// ports, unprivileged (it refuses root: setpriv to nobody when the test runs as root, as in CI).
// The Dummy device's output port is patched to the universe through libola (ola_patch cannot be
// pointed at another RPC port), and the universe is read back from olad's /get_dmx.
#include <gtest/gtest.h>
#include <ola/Callback.h>
#include <ola/client/OlaClient.h>
#include <ola/io/SelectServer.h>
#include <ola/network/SocketAddress.h>
#include <ola/network/TCPSocket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include "common/files/read_file.h"
#include "controller/devices/registry.h"
#include "controller/devices/system_links.h"
#include "tests/support/net.h"
#include "tests/support/peers.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace ae::controller {
namespace {

using namespace std::chrono_literals;

// Every plugin olad 0.10.9 writes a config file for (found in an isolated network namespace).
// A plugin without its file would start with its defaults, network plugins included: the test
// checks afterwards that olad wrote no file of a plugin missing here.
constexpr const char* kPlugins[] = {"artnet",     "dmx4linux", "e131",    "espnet",   "ftdidmx", "gpio",
                                    "karate",     "kinet",     "milinst", "nanoleaf", "opendmx", "openpixelcontrol",
                                    "osc",        "pathport",  "renard",  "sandnet",  "shownet", "spi",
                                    "stageprofi", "uartdmx",   "usbdmx",  "usbserial"};

struct PatchState {
  ola::io::SelectServer* ss;
  bool patched;
};

void on_patched(PatchState* state, const ola::client::Result& result) {
  state->patched = result.Success();
  state->ss->Terminate();
}

bool have_olad() { return test::have_program("olad"); }

/// olad on free ports with its own config folder; stopped by the destructor.
class Olad {
 public:
  explicit Olad(const std::filesystem::path& dir)
      : dir_{dir}, rpc_port_{test::free_tcp_port()}, http_port_{test::free_tcp_port()} {
    std::filesystem::create_directories(conf());
    for (const char* p : kPlugins) std::ofstream{conf() / ("ola-" + std::string(p) + ".conf")} << "enabled = false\n";
    std::ofstream{conf() / "ola-dummy.conf"} << "enabled = true\n";
    start();
  }
  ~Olad() { stop(); }
  Olad(const Olad&) = delete;
  Olad& operator=(const Olad&) = delete;

  void start() {
    std::vector<std::string> argv;
    if (::geteuid() == 0) {
      // olad: "Attempting to run as root, aborting". Its folder must be nobody's.
      std::filesystem::permissions(dir_, std::filesystem::perms::all);
      for (const auto& e : std::filesystem::recursive_directory_iterator(dir_))
        std::filesystem::permissions(e.path(), std::filesystem::perms::all);
      argv = {"setpriv", "--reuid=nobody", "--regid=nogroup", "--clear-groups"};
    }
    for (const std::string& a :
         {std::string("env"), "HOME=" + dir_.string(), std::string("olad"), std::string("-c"), conf().string(),
          std::string("--rpc-port"), std::to_string(rpc_port_), std::string("--http-port"), std::to_string(http_port_),
          std::string("-i"), std::string("127.0.0.1"), std::string("--no-register-with-dns-sd"), std::string("-l"),
          std::string("2")})
      argv.push_back(a);
    child_ = std::make_unique<test::Child>(argv, dir_ / "olad.out", dir_ / "olad.err");
  }
  void stop() {
    if (child_) (void)child_->stop(SIGTERM, 5s);
    child_.reset();
  }
  [[nodiscard]] bool ready() const { return test::wait_for_port(rpc_port_) && test::wait_for_port(http_port_); }
  [[nodiscard]] std::string log() const { return child_ ? child_->err() : std::string{}; }
  [[nodiscard]] int rpc_port() const { return rpc_port_; }
  [[nodiscard]] std::filesystem::path conf() const { return dir_ / "conf"; }

  /// Patch the Dummy device's output port 0 to `universe` (what `ola_patch --device 1 --port 0
  /// --universe N` does on the default port).
  [[nodiscard]] bool patch_dummy(unsigned universe) const {
    std::unique_ptr<ola::network::TCPSocket> socket{ola::network::TCPSocket::Connect(
        ola::network::IPV4SocketAddress(ola::network::IPV4Address::Loopback(), static_cast<std::uint16_t>(rpc_port_)))};
    if (!socket) return false;
    ola::io::SelectServer ss;
    ss.AddReadDescriptor(socket.get());
    ola::client::OlaClient client{socket.get()};
    if (!client.Setup()) return false;
    PatchState state{&ss, false};
    client.Patch(1, 0, ola::client::OUTPUT_PORT, ola::client::PATCH, universe,
                 ola::NewSingleCallback(&on_patched, &state));
    ss.RegisterSingleTimeout(5000, ola::NewSingleCallback(&ss, &ola::io::SelectServer::Terminate));
    ss.Run();
    client.Stop();
    ss.RemoveReadDescriptor(socket.get());
    return state.patched;
  }

  /// olad's /get_dmx?u=N body: {"dmx":[...], ...}
  [[nodiscard]] std::string dmx(unsigned universe) const {
    const auto r = test::run_command(
        std::string(test::kSystemPython) + " -c \"import urllib.request as u; print(u.urlopen('http://127.0.0.1:" +
            std::to_string(http_port_) + "/get_dmx?u=" + std::to_string(universe) + "', timeout=2).read().decode())\"",
        test::Stderr::merge);
    return r.output;
  }

  /// Wait until the universe's body holds `expected` (olad applies sends asynchronously).
  [[nodiscard]] bool shows(unsigned universe, const std::string& expected, std::string& last) const {
    const auto end = std::chrono::steady_clock::now() + 3s;
    while (std::chrono::steady_clock::now() < end) {
      last = dmx(universe);
      if (last.find(expected) != std::string::npos) return true;
      std::this_thread::sleep_for(50ms);
    }
    return false;
  }

 private:
  std::filesystem::path dir_;
  int rpc_port_;
  int http_port_;
  std::unique_ptr<test::Child> child_;
};

std::unique_ptr<Driver> ola_driver(LinkProvider& links, const std::string& address) {
  auto a = parse_address(address);
  EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().message());
  if (!a) return nullptr;
  Catalogue cat;
  auto d = make_driver(default_registry(), *a, DriverContext{links, cat, {}, {}});
  EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message());
  return d ? std::move(*d) : nullptr;
}

constexpr std::uint16_t level(int v8) { return static_cast<std::uint16_t>(v8 * 257); }

TEST(CtlOla, LightsOfOneUniverseThroughARealOlad) {
  AE_REQUIRE_PEER_IF(have_olad(), "olad (Debian ola)");
  test::TempDir dir;
  Olad olad{dir.path()};
  ASSERT_TRUE(olad.ready()) << olad.log();
  ASSERT_TRUE(olad.patch_dummy(7)) << olad.log();

  SystemLinks links;
  const std::string port = "?port=" + std::to_string(olad.rpc_port());
  auto first = ola_driver(links, "ola:7/1" + port);
  auto second = ola_driver(links, "ola:7/4" + port);
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->name(), "ola:7/1" + port);
  EXPECT_EQ(first->capabilities().channel_max, 255u);
  EXPECT_FALSE(first->capabilities().device_fade);
  EXPECT_EQ(first->capabilities().refresh, 1000ms);
  ASSERT_TRUE(first->open().ok());
  ASSERT_TRUE(second->open().ok());
  ASSERT_TRUE(first->write({fw::Rgbw16{0, level(255), 0, 0}, 0ms}).ok());
  ASSERT_TRUE(second->write({fw::Rgbw16{level(255), 0, level(7), 0}, 0ms}).ok());
  std::string body;
  // Both lights share the universe: the second write keeps the first light's channels.
  EXPECT_TRUE(olad.shows(7, "[0,255,0,255,0,7,0,", body)) << body << olad.log();

  // olad goes away: a write is a lost link (device_gone), not a crash (SIGPIPE) or a hang.
  olad.stop();
  Status lost = ok();
  for (int i = 0; i < 20 && lost.ok(); ++i) {
    lost = second->write({fw::Rgbw16{level(1), 0, 0, 0}, 0ms});
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_FALSE(lost.ok());
  EXPECT_EQ(lost.error().kind(), ErrorKind::device_gone);
  EXPECT_NE(lost.error().message().find("ola:7/4" + port), std::string::npos) << lost.error().message();
  second->close();
  const Status refused = second->open();
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind(), ErrorKind::device_gone);
  EXPECT_NE(refused.error().message().find("is olad running"), std::string::npos) << refused.error().message();

  // olad is back: the reopen connects a new client and the next write sends the whole universe.
  olad.start();
  ASSERT_TRUE(olad.ready()) << olad.log();
  ASSERT_TRUE(olad.patch_dummy(7)) << olad.log();
  ASSERT_TRUE(second->open().ok());
  ASSERT_TRUE(second->write({fw::Rgbw16{0, 0, level(255), 0}, 0ms}).ok());
  EXPECT_TRUE(olad.shows(7, "[0,255,0,0,0,255,0,", body)) << body << olad.log();
  olad.stop();

  // Nothing but the Dummy plugin was enabled: olad wrote no config of a plugin we did not disable.
  for (const auto& e : std::filesystem::directory_iterator(olad.conf())) {
    const std::string name = e.path().filename().string();
    if (name == "ola-dummy.conf" || name == "ola-port.conf" || name == "ola-server.conf" || name == "ola-universe.conf")
      continue;
    const auto text = files::read_file(e.path());
    ASSERT_TRUE(text.ok()) << text.error().message();
    EXPECT_NE(text->find("enabled = false"), std::string::npos) << name << " was not disabled: add it to kPlugins";
  }
}

TEST(CtlOla, NoOladIsALostLinkNamingThePort) {
  SystemLinks links;
  const int port = test::free_tcp_port();
  auto d = ola_driver(links, "ola:1/1?port=" + std::to_string(port));
  ASSERT_TRUE(d);
  const Status s = d->open();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind(), ErrorKind::device_gone);
  EXPECT_NE(s.error().message().find("127.0.0.1:" + std::to_string(port)), std::string::npos) << s.error().message();
}

}  // namespace
}  // namespace ae::controller
