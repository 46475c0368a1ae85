// SPDX-License-Identifier: GPL-2.0-or-later
// The per-device Writer on a fake clock: latest frame only, minimum gap, refresh, keep-alive,
// reconnect with backoff, state replay, host-side fades. No sleeping: time is passed in.
#include <gtest/gtest.h>

#include <thread>

#include "controller/devices/light.h"
#include "controller/devices/writer.h"
#include "controller/devices/writer_thread.h"
#include "fake_driver.h"

namespace ae::controller {
namespace {

using namespace std::chrono_literals;
using test::FakeDriver;

const fw::Rgbw16 kRed{65535, 0, 0, 0};
const fw::Rgbw16 kGreen{0, 65535, 0, 0};
const fw::Rgbw16 kBlue{0, 0, 65535, 0};

// The Writer takes the time as an argument; the tests keep it in a plain value.
struct TestClock {
  ClockTime now{std::chrono::seconds(1000)};
  void advance(Millis d) { now += d; }
};

WriterConfig no_jitter() {
  WriterConfig c;
  c.backoff.jitter = 0.0;
  return c;
}

TEST(CtlWriter, OpensThenWritesTheFrame) {
  FakeDriver d;
  Writer w{d, no_jitter()};
  TestClock clock;
  EXPECT_EQ(w.health().state, HealthState::disconnected);
  w.submit({kRed, 0ms});
  (void)w.tick(clock.now);
  ASSERT_EQ(d.writes.size(), 1u);
  EXPECT_EQ(d.writes[0].colour, kRed);
  EXPECT_EQ(w.health().state, HealthState::ok);
  EXPECT_EQ(d.calls.front(), "open");
}

TEST(CtlWriter, SendsOnlyTheLatestFrameWithinTheMinimumGap) {
  Capabilities caps;
  caps.min_gap = 50ms;
  FakeDriver d{caps};
  Writer w{d, no_jitter()};
  TestClock clock;
  w.submit({kRed, 0ms});
  (void)w.tick(clock.now);
  // Three frames inside the gap: only the last may go out, and only after the gap.
  clock.advance(10ms);
  w.submit({kGreen, 0ms});
  EXPECT_EQ(w.tick(clock.now), clock.now + 40ms);
  w.submit({kBlue, 0ms});
  clock.advance(10ms);
  w.submit({kRed, 0ms});
  (void)w.tick(clock.now);
  EXPECT_EQ(d.writes.size(), 1u) << "a frame went out inside the minimum gap";
  clock.advance(30ms);
  (void)w.tick(clock.now);
  ASSERT_EQ(d.writes.size(), 2u);
  EXPECT_EQ(d.writes[1].colour, kRed);
  EXPECT_EQ(w.stats().superseded, 2u);
}

TEST(CtlWriter, IdleWriterSleepsLong) {
  FakeDriver d;
  Writer w{d, no_jitter()};
  TestClock clock;
  w.submit({kRed, 0ms});
  (void)w.tick(clock.now);
  EXPECT_GE(w.tick(clock.now) - clock.now, std::chrono::minutes(1));
  EXPECT_EQ(d.writes.size(), 1u);
}

TEST(CtlWriter, RefreshResendsTheLastStateWithoutTheFade) {
  Capabilities caps;
  caps.refresh = 1000ms;  // DMX: at least once per second
  caps.device_fade = true;
  caps.max_device_fade = 5s;
  FakeDriver d{caps};
  Writer w{d, no_jitter()};
  TestClock clock;
  w.submit({kGreen, 500ms});
  EXPECT_EQ(w.tick(clock.now), clock.now + 1000ms);
  clock.advance(1000ms);
  (void)w.tick(clock.now);
  ASSERT_EQ(d.writes.size(), 2u);
  EXPECT_EQ(d.writes[0], (Frame{kGreen, 500ms}));
  EXPECT_EQ(d.writes[1], (Frame{kGreen, 0ms}));
}

TEST(CtlWriter, KeepAliveRunsOnItsPeriod) {
  Capabilities caps;
  caps.keepalive = 10s;  // Kuando: 10 s refresh of a 15 s keep-alive
  FakeDriver d{caps};
  Writer w{d, no_jitter()};
  TestClock clock;
  w.submit({kBlue, 0ms});
  EXPECT_EQ(w.tick(clock.now), clock.now + 10s);
  EXPECT_EQ(d.keepalives, 1);  // armed right after the open
  for (int i = 0; i < 6; ++i) {
    clock.advance(10s);
    (void)w.tick(clock.now);
  }
  EXPECT_EQ(d.keepalives, 7);
  EXPECT_EQ(d.writes.size(), 1u) << "keep-alive must not resend frames";
}

TEST(CtlWriter, ReconnectsWithExponentialBackoffAndReplaysTheState) {
  FakeDriver d;
  Writer w{d, no_jitter()};
  TestClock clock;
  w.submit({kGreen, 0ms});
  (void)w.tick(clock.now);
  ASSERT_EQ(d.writes.size(), 1u);

  d.unplug(/*failed_writes=*/1, /*failed_opens=*/3);
  clock.advance(100ms);
  w.submit({kBlue, 0ms});
  ClockTime next = w.tick(clock.now);  // write fails: device gone
  EXPECT_EQ(w.health().state, HealthState::disconnected);
  EXPECT_NE(w.health().last_error.find("device gone"), std::string::npos);
  EXPECT_EQ(next - clock.now, 500ms);

  // Reopen attempts at +500 ms, then +1 s, +2 s (doubling), each failing.
  const Millis expected[] = {1000ms, 2000ms, 4000ms};
  for (const Millis delay : expected) {
    clock.now = next - 1ms;
    EXPECT_EQ(w.tick(clock.now), next) << "retried before the backoff ended";
    clock.now = next;
    next = w.tick(clock.now);
    EXPECT_EQ(next - clock.now, delay);
  }
  EXPECT_EQ(w.health().state, HealthState::disconnected);
  // The fourth open succeeds: the newest state goes out in full.
  clock.now = next;
  (void)w.tick(clock.now);
  EXPECT_EQ(w.health().state, HealthState::ok);
  ASSERT_EQ(d.writes.size(), 2u);
  EXPECT_EQ(d.writes.back(), (Frame{kBlue, 0ms}));
  EXPECT_EQ(w.stats().opens, 2u);
}

// The kind of an error decides, not a side channel: the driver still claims to be open.
TEST(CtlWriter, LostLinkKindsReopenAtOnceOthersDegrade) {
  const std::pair<ErrorKind, HealthState> cases[] = {
      {ErrorKind::device_gone, HealthState::disconnected},
      {ErrorKind::timeout, HealthState::disconnected},
      {ErrorKind::io, HealthState::disconnected},
      {ErrorKind::failed, HealthState::degraded},
      {ErrorKind::invalid_input, HealthState::degraded},
  };
  for (const auto& [kind, expected] : cases) {
    FakeDriver d;
    Writer w{d, no_jitter()};
    TestClock clock;
    w.submit({kRed, 0ms});
    (void)w.tick(clock.now);
    d.fail_writes = 1;
    d.write_error_kind = kind;
    clock.advance(100ms);
    w.submit({kGreen, 0ms});
    const ClockTime next = w.tick(clock.now);
    ASSERT_TRUE(d.is_open() || expected == HealthState::disconnected);
    EXPECT_EQ(w.health().state, expected) << to_string(kind);
    EXPECT_EQ(d.is_open(), expected != HealthState::disconnected) << to_string(kind) << ": closed by the writer";
    clock.now = next;
    (void)w.tick(clock.now);
    EXPECT_EQ(w.health().state, HealthState::ok) << to_string(kind);
    EXPECT_EQ(d.writes.back().colour, kGreen) << to_string(kind) << ": state replayed after the error";
  }
}

TEST(CtlWriter, BackoffIsCappedAndNeverGivesUp) {
  FakeDriver d;
  WriterConfig c = no_jitter();
  c.backoff.ceiling = 4000ms;
  Writer w{d, c};
  TestClock clock;
  d.fail_opens = 50;
  ClockTime next = w.tick(clock.now);
  Millis last{0};
  for (int i = 0; i < 49; ++i) {
    clock.now = next;
    next = w.tick(clock.now);
    last = std::chrono::duration_cast<Millis>(next - clock.now);
    EXPECT_LE(last, 4000ms);
  }
  EXPECT_EQ(last, 4000ms);
  clock.now = next;
  w.submit({kRed, 0ms});
  (void)w.tick(clock.now);
  EXPECT_EQ(w.health().state, HealthState::ok);
  ASSERT_EQ(d.writes.size(), 1u);
}

TEST(CtlWriter, ReplayAfterReopenResendsStateAndRearmsKeepAlive) {
  Capabilities caps;
  caps.keepalive = 10s;
  FakeDriver d{caps};
  Writer w{d, no_jitter()};
  TestClock clock;
  w.submit({kRed, 0ms});
  (void)w.tick(clock.now);
  // The link dies between frames: found by the keep-alive's peer, a failing write later.
  d.unplug(1, 0);
  clock.advance(1s);
  w.submit({kRed, 0ms});
  const ClockTime retry = w.tick(clock.now);
  clock.now = retry;
  d.calls.clear();
  (void)w.tick(clock.now);
  const std::vector<std::string> expected = {"open", "write", "keepalive"};
  EXPECT_EQ(d.calls, expected);
  EXPECT_EQ(d.writes.back(), (Frame{kRed, 0ms}));
}

TEST(CtlWriter, RefusedWritesDegradeThenReopen) {
  FakeDriver d;
  Writer w{d, no_jitter()};
  TestClock clock;
  w.submit({kRed, 0ms});
  (void)w.tick(clock.now);
  d.fail_writes = 3;
  d.writes_kill_link = false;  // e.g. a Modbus exception: link up, request refused
  w.submit({kGreen, 0ms});
  ClockTime next = w.tick(clock.now);
  EXPECT_EQ(w.health().state, HealthState::degraded);
  clock.now = next;
  next = w.tick(clock.now);
  EXPECT_EQ(w.health().state, HealthState::degraded);
  clock.now = next;
  next = w.tick(clock.now);  // third refusal in a row: close and start over
  EXPECT_EQ(w.health().state, HealthState::disconnected);
  clock.now = next;
  (void)w.tick(clock.now);
  EXPECT_EQ(w.health().state, HealthState::ok);
  EXPECT_EQ(d.writes.back().colour, kGreen);
}

TEST(CtlWriter, HostFadeStreamsInterpolatedFrames) {
  Capabilities caps;  // no device fade
  caps.min_gap = 20ms;
  FakeDriver d{caps};
  Writer w{d, no_jitter()};
  TestClock clock;
  w.submit({fw::Rgbw16{0, 0, 0, 0}, 0ms});
  (void)w.tick(clock.now);
  w.submit({kRed, 100ms});
  ClockTime next = w.tick(clock.now);
  while (next - clock.now < std::chrono::minutes(1)) {
    clock.now = next;
    next = w.tick(clock.now);
  }
  ASSERT_GE(d.writes.size(), 6u);
  for (std::size_t i = 1; i < d.writes.size(); ++i) {
    EXPECT_EQ(d.writes[i].fade, 0ms);
    EXPECT_GE(d.writes[i].colour.r, d.writes[i - 1].colour.r);
  }
  EXPECT_EQ(d.writes.back().colour, kRed);
  EXPECT_EQ(d.writes[1].colour.g, 0);
}

TEST(CtlWriter, DeviceFadeIsPassedThrough) {
  Capabilities caps;
  caps.device_fade = true;
  caps.max_device_fade = 5s;
  FakeDriver d{caps};
  Writer w{d, no_jitter()};
  TestClock clock;
  w.submit({kRed, 700ms});
  (void)w.tick(clock.now);
  ASSERT_EQ(d.writes.size(), 1u);
  EXPECT_EQ(d.writes[0].fade, 700ms);
}

// Wiren Board: fades up to 5 s in the device. A 1 h fade was sent as 5 s; now it is streamed.
TEST(CtlWriter, FadeLongerThanTheDeviceCanIsStreamedOnTheHost) {
  Capabilities caps;
  caps.device_fade = true;
  caps.max_device_fade = 5s;
  caps.min_gap = 20ms;
  FakeDriver d{caps};
  Writer w{d, no_jitter()};
  TestClock clock;
  w.submit({fw::Rgbw16{}, 0ms});
  (void)w.tick(clock.now);
  clock.advance(20ms);
  w.submit({kRed, 3600000ms});
  ClockTime next = w.tick(clock.now);
  ASSERT_EQ(d.writes.size(), 2u);
  EXPECT_EQ(d.writes[1].fade, 0ms) << "no device fade is sent for a fade the device cannot run";
  EXPECT_EQ(d.writes[1].colour.r, 0);
  clock.now += 1800s;  // half way
  next = w.tick(clock.now);
  EXPECT_NEAR(double(d.writes.back().colour.r), 65535.0 / 2, 2.0);
  clock.now += 1800s;
  (void)w.tick(clock.now);
  EXPECT_EQ(d.writes.back().colour, kRed);
  (void)next;
}

TEST(CtlWriter, JitterStaysWithinBounds) {
  BackoffPolicy p;
  p.jitter = 0.2;
  Backoff b{p, 42};
  for (int i = 0; i < 20; ++i) {
    const Millis nominal = b.nominal();
    const Millis d = b.next();
    EXPECT_GE(d.count(), nominal.count() * 8 / 10);
    EXPECT_LE(d.count(), nominal.count() * 12 / 10 + 1);
  }
  EXPECT_EQ(b.nominal(), p.ceiling);
}

TEST(CtlWriterThread, SubmitReturnsAtOnceAndTheThreadWrites) {
  FakeDriver d;
  Writer w{d, no_jitter()};
  {
    const SteadyClock clock;
    WriterThread t{w, clock};
    t.submit({kGreen, 0ms});
    for (int i = 0; i < 200 && w.stats().written == 0; ++i) std::this_thread::sleep_for(1ms);
  }
  EXPECT_EQ(w.stats().written, 1u);
}

TEST(CtlLight, SetAndFadeGoThroughTheWriter) {
  auto driver = std::make_unique<FakeDriver>();
  FakeDriver* raw = driver.get();
  FakeClock clock;
  Light light{std::move(driver), clock};
  light.set(kBlue);
  (void)light.tick(clock.now());
  EXPECT_EQ(light.health().state, HealthState::ok);
  ASSERT_EQ(raw->writes.size(), 1u);
  EXPECT_EQ(raw->writes[0].colour, kBlue);
}

}  // namespace
}  // namespace ae::controller
