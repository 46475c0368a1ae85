// SPDX-License-Identifier: GPL-2.0-or-later
// The running daemon: one show (ae_show's Engine over a ShowConfig), its lights (LightPool), the
// 50 Hz frame loop on absolute CLOCK_MONOTONIC deadlines, reload, shutdown to the safe state, and
// the operations the HTTP API calls (contract §2's Control; thread-safe, each returns promptly).
//
// Threads: the frame loop (run()), one writer thread per light, the button poller, the HTTP
// server's threads. mutex_ guards the engine and what was last sent to each light; an operator
// command changes the engine and sends the resulting frame at once (no wait for the next tick).
// reload_mutex_ serialises reloads (SIGHUP and POST /api/v1/reload) and guards the light pool.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "controller/devices/light.h"
#include "controller/devices/links.h"
#include "daemon/service/button_poller.h"
#include "daemon/service/frame_timer.h"
#include "daemon/service/light_pool.h"
#include "daemon/service/notify.h"
#include "daemon/service/signals.h"
#include "daemon/service/state_json.h"
#include "daemon/show/engine.h"
#include "daemon/show/show_file.h"

namespace ae::daemon {

using Millis = std::chrono::milliseconds;

struct ServiceOptions {
  std::filesystem::path config;       // the show file
  std::filesystem::path devices_dir;  // catalogue and Modbus maps (default_devices_dir())
  Millis ready_timeout{3000};         // READY=1 at the latest this long after start
  Millis stop_timeout{3000};          // beyond the safe fade, at most this for the fade and the writes
  Millis button_period{50};           // visitor buttons polled at 20 Hz
};

/// Read a show and check every light and button address against the registry, nothing opened:
/// what `--check`, start-up and reload agree on. Errors carry the show's file:line.
[[nodiscard]] Result<show::ShowConfig> check_show(const std::filesystem::path& file, const LightPool& pool);

/// The HTTP listener as a reload sees it (edutainerd's HttpApi through HttpApiListener,
/// service_control.h); a service without one (tests, a build without the API) never moves it.
class ApiListener {
 public:
  virtual ~ApiListener() = default;
  /// Serve on `config` from now on; on an error (naming the show file's key) the old listener
  /// keeps serving. Returns the new "HOST:PORT".
  [[nodiscard]] virtual Result<std::string> rebind(const show::ApiConfig& config) = 0;
};

class Service {
 public:
  /// Read the show and start every light (thread mode); nothing blocks on a device.
  /// @param[in] links  must outlive the service
  [[nodiscard]] static Result<std::unique_ptr<Service>> create(ServiceOptions options, controller::LinkProvider& links);
  ~Service();
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  /// The frame loop until SIGTERM/SIGINT (from `signals`, may be null) or request_stop(); then
  /// the loop runs on while every light fades to the show's safe state (the engine's
  /// begin_safe_state), the last frame is written again and awaited (bounded). Returns the exit
  /// code (0).
  [[nodiscard]] int run(SignalFd* signals);
  /// Ask run() to shut down as SIGTERM would (thread-safe).
  void request_stop();

  // ---- Control (contract §2), thread-safe ----
  [[nodiscard]] nlohmann::json state();
  [[nodiscard]] Status reveal(const std::string& station, const show::RevealRequest& request);
  [[nodiscard]] Status cycle(const std::string& station);
  [[nodiscard]] Status blackout();
  /// As SIGHUP: the new file is checked first; on any error the running show is kept and the
  /// error (file:line) returned and logged.
  [[nodiscard]] Status reload();

  /// The API address of the show running now (the HTTP server reads it at start).
  [[nodiscard]] show::ApiConfig api_config();
  /// From now on a reload that changes [api] listen or token_file binds the new address through
  /// `listener` before anything changes, and fails (the show and the old listener kept) when it
  /// cannot. `listener` must outlive the service's run() and reloads; null: never moved.
  void set_api_listener(ApiListener* listener);
  /// How late each of the last frames (up to kLatenessSamples) woke after its deadline, oldest
  /// first: the frame jitter the benchmark reports.
  [[nodiscard]] std::vector<ClockTime> frame_lateness();
  static constexpr std::size_t kLatenessSamples = 8192;

  /// Whether READY=1 has been sent (every reachable light shows the start scene, or the bound passed).
  [[nodiscard]] bool ready();

 private:
  struct Station {
    std::vector<std::shared_ptr<controller::Light>> lights;
    std::vector<std::optional<fw::Rgbw16>> sent;  // last colour submitted per light
  };
  struct Prepared {
    show::ShowConfig show;
    std::vector<Station> stations;
    std::vector<std::vector<bool>> device_fade;
  };

  Service(ServiceOptions options, controller::LinkProvider& links, controller::Catalogue catalogue);

  [[nodiscard]] Result<Prepared> prepare(const std::filesystem::path& file);  // under reload_mutex_
  void install(Prepared prepared);                                            // under reload_mutex_
  [[nodiscard]] Status restart_buttons();                                     // under reload_mutex_
  [[nodiscard]] show::Now now() const;
  void send_frame_locked(const show::Now& now);  // under mutex_
  void frame(ClockTime now);
  void check_ready(ClockTime now);
  void log_health_changes();
  void record_lateness(ClockTime late);
  void record_missed(std::uint64_t slots);
  [[nodiscard]] FrameState frame_state();
  void handle_signals(SignalFd& signals, bool& stop);
  [[nodiscard]] Status reload_failed(const Error& error);  // under reload_mutex_
  [[nodiscard]] ClockTime begin_stop();                    // returns the latest time the loop keeps running
  void finish_stop();

  ServiceOptions options_;
  controller::LinkProvider& links_;
  MonotonicClock clock_;
  ClockTime started_;
  Notifier notifier_;
  int wake_fd_ = -1;  // eventfd: request_stop()

  std::mutex reload_mutex_;
  LightPool pool_;
  ApiListener* api_listener_ = nullptr;  // under reload_mutex_
  std::unique_ptr<ButtonPoller> buttons_;

  std::mutex mutex_;
  std::optional<show::Engine> engine_;
  std::vector<Station> stations_;
  std::vector<double> lux_hours_;
  ReloadState reload_state_;
  int frame_hz_ = 50;
  bool frame_hz_changed_ = false;
  bool ready_ = false;
  bool stopping_ = false;  // shutdown began: commands are refused, nothing else submits
  ClockTime ready_deadline_{0};
  std::optional<ClockTime> last_watchdog_;
  // frame loop only: the health each light had when last looked at, so changes are logged once
  std::map<const controller::Light*, controller::HealthState> health_seen_;
  std::uint64_t frames_ = 0;
  std::mutex lateness_mutex_;        // guards the four below
  std::vector<ClockTime> lateness_;  // ring of kLatenessSamples
  std::size_t lateness_next_ = 0;
  std::uint64_t frames_run_ = 0;
  std::uint64_t frames_missed_ = 0;  // grid slots skipped because the loop woke too late
};

}  // namespace ae::daemon
