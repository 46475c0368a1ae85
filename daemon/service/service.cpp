// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/service/service.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <set>
#include <thread>

#include "controller/devices/catalogue.h"
#include "daemon/service/log.h"
#include "daemon/show/exposure.h"

#if AE_HAVE_BUTTON
#include "controller/devices/button.h"
#endif

namespace ae::daemon {

namespace {

std::string where(const show::ShowConfig& show, const show::StationConfig& station) {
  return show.file.string() + ":" + std::to_string(station.line) + ": station \"" + station.name + "\"";
}

ClockTime period_of(int frame_hz) { return std::chrono::nanoseconds(1'000'000'000LL / std::max(frame_hz, 1)); }

}  // namespace

Result<show::ShowConfig> check_show(const std::filesystem::path& file, const LightPool& pool) {
  auto show = show::read_show(file);
  if (!show) return show.error();
  for (const auto& station : show->stations) {
    for (const auto& light : station.lights)
      AE_TRY(pool.check(light.address), where(*show, station) + ": light \"" + light.address + "\"");
#if AE_HAVE_BUTTON
    if (station.button) {
      auto button = controller::parse_button_address(station.button->address);
      if (!button) return button.error().context(where(*show, station) + ": button");
    }
#endif
  }
  return show;
}

Service::Service(ServiceOptions options, controller::LinkProvider& links, controller::Catalogue catalogue)
    : options_{std::move(options)},
      links_{links},
      started_{clock_.now()},
      pool_{links, std::move(catalogue), options_.devices_dir, clock_} {
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
}

Service::~Service() {
  {
    std::lock_guard reload(reload_mutex_);
    buttons_.reset();
  }
  pool_.stop_all();
  if (wake_fd_ >= 0) ::close(wake_fd_);
}

Result<std::unique_ptr<Service>> Service::create(ServiceOptions options, controller::LinkProvider& links) {
  auto catalogue = controller::load_catalogue(options.devices_dir);
  if (!catalogue) return catalogue.error();
  std::unique_ptr<Service> service(new Service(std::move(options), links, std::move(*catalogue)));
  if (service->wake_fd_ < 0) return fail("failed to create an eventfd: " + std::string(std::strerror(errno)));
  std::lock_guard reload(service->reload_mutex_);
  auto prepared = service->prepare(service->options_.config);
  if (!prepared) return prepared.error();
  service->install(std::move(*prepared));
  AE_TRY(service->restart_buttons(), "failed to start the visitor buttons");
  service->ready_deadline_ = service->clock_.now() + service->options_.ready_timeout;
  return service;
}

Result<Service::Prepared> Service::prepare(const std::filesystem::path& file) {
  auto show = check_show(file, pool_);
  if (!show) return show.error();
  Prepared p;
  for (const auto& station : show->stations) {
    Station s;
    std::vector<bool> fades;
    for (const auto& light : station.lights) {
      auto opened = pool_.get(light.address);
      if (!opened) return opened.error().context(where(*show, station) + ": light \"" + light.address + "\"");
      fades.push_back((*opened)->capabilities().device_fade);
      s.lights.push_back(std::move(*opened));
    }
    s.sent.resize(s.lights.size());
    p.stations.push_back(std::move(s));
    p.device_fade.push_back(std::move(fades));
  }
  p.show = std::move(*show);
  return p;
}

void Service::install(Prepared p) {
  std::vector<double> lux;
  for (std::size_t i = 0; i < p.show.stations.size(); ++i) lux.push_back(show::lux_hours_per_year(p.show, i));

  std::lock_guard lock(mutex_);
  const show::Now t = now();
  // Lights the new show no longer names go dark rather than freeze on their last colour.
  std::set<const controller::Light*> kept;
  for (const auto& s : p.stations)
    for (const auto& l : s.lights) kept.insert(l.get());
  for (const auto& s : stations_)
    for (const auto& l : s.lights)
      if (!kept.contains(l.get())) l->set(fw::Rgbw16{});

  if (p.show.frame_hz != frame_hz_) frame_hz_changed_ = true;
  frame_hz_ = p.show.frame_hz;
  if (engine_)
    engine_->replace(std::move(p.show), std::move(p.device_fade), t);
  else
    engine_.emplace(std::move(p.show), std::move(p.device_fade), t);
  stations_ = std::move(p.stations);
  lux_hours_ = std::move(lux);
  send_frame_locked(t);
}

Status Service::restart_buttons() {
  buttons_.reset();  // joins the old poller (its callback takes mutex_, which we do not hold)
  std::vector<ButtonSpec> specs;
  {
    std::lock_guard lock(mutex_);
    const auto& stations = engine_->show().stations;
    for (std::size_t i = 0; i < stations.size(); ++i)
      if (stations[i].button) specs.push_back({i, stations[i].button->address});
  }
  auto poller = ButtonPoller::start(
      std::move(specs), links_,
      [this](std::size_t station) {
        std::lock_guard lock(mutex_);
        if (!engine_ || stopping_ || station >= stations_.size()) return;
        const show::Now t = now();
        engine_->button(station, t);
        log_info("station \"" + engine_->show().stations[station].name + "\": visitor button pressed");
        send_frame_locked(t);
      },
      options_.button_period);
  if (!poller) return poller.error();
  buttons_ = std::move(*poller);
  return ok();
}

show::Now Service::now() const { return {clock_.now(), show::local_time_of(std::time(nullptr))}; }

void Service::send_frame_locked(const show::Now& t) {
  for (const auto& frame : engine_->frame(t)) {
    if (frame.station >= stations_.size()) continue;
    Station& s = stations_[frame.station];
    for (std::size_t j = 0; j < frame.lights.size() && j < s.lights.size(); ++j) {
      const auto& out = frame.lights[j];
      // Only changes go out (the writer refreshes on its own); a device fade is announced once
      // at its start and the engine then holds the target, which is the same colour.
      if (s.sent[j] == out.colour) continue;
      if (out.device_fade.count() > 0)
        s.lights[j]->fade(out.colour, out.device_fade);
      else
        s.lights[j]->set(out.colour);
      s.sent[j] = out.colour;
    }
  }
}

void Service::frame(ClockTime mono) {
  {
    std::lock_guard lock(mutex_);
    send_frame_locked({mono, show::local_time_of(std::time(nullptr))});
  }
  check_ready(mono);
  if (++frames_ % 10 == 0) log_health_changes();
  // The watchdog is fed from here only, so a stuck frame loop gets the daemon restarted.
  if (const auto interval = notifier_.watchdog_interval()) {
    if (!last_watchdog_ || mono - *last_watchdog_ >= *interval) {
      notifier_.watchdog();
      last_watchdog_ = mono;
    }
  }
}

void Service::check_ready(ClockTime mono) {
  std::lock_guard lock(mutex_);
  if (ready_) return;
  int total = 0, online = 0, decided = 0;
  for (const auto& s : stations_)
    for (const auto& l : s.lights) {
      ++total;
      const auto stats = l->stats();
      const auto health = l->health();
      if (stats.written > 0) ++online;
      // Shown the start scene, or tried and failed: an unreachable light never holds READY back.
      if (stats.written > 0 || !health.last_error.empty()) ++decided;
    }
  if (decided < total && mono < ready_deadline_) return;
  ready_ = true;
  const std::string status = std::to_string(online) + "/" + std::to_string(total) + " lights online";
  notifier_.ready(status);
  log_info("ready: " + engine_->show().file.string() + ", " + status);
}

void Service::log_health_changes() {
  std::vector<std::pair<std::shared_ptr<controller::Light>, std::string>> lights;
  {
    std::unique_lock reload(reload_mutex_, std::try_to_lock);  // an API reload in progress: next time
    if (!reload.owns_lock()) return;
    for (const auto& l : pool_.all()) lights.emplace_back(l, l->name());
  }
  for (const auto& [light, name] : lights) {
    const auto health = light->health();
    auto [it, first] = health_seen_.try_emplace(light.get(), controller::HealthState::disconnected);
    if (!first && it->second == health.state) continue;
    if (first && health.state == controller::HealthState::disconnected && health.last_error.empty()) continue;
    it->second = health.state;
    const std::string what = "light " + name + ": " + controller::to_string(health.state);
    if (health.state == controller::HealthState::ok)
      log_info(what);
    else
      log_warning(what + (health.last_error.empty() ? "" : " (" + health.last_error + ")"));
  }
}

void Service::record_lateness(ClockTime late) {
  std::lock_guard lock(lateness_mutex_);
  if (lateness_.size() < kLatenessSamples)
    lateness_.push_back(late);
  else
    lateness_[lateness_next_] = late;
  lateness_next_ = (lateness_next_ + 1) % kLatenessSamples;
  ++frames_run_;
}

void Service::record_missed(std::uint64_t slots) {
  std::lock_guard lock(lateness_mutex_);
  frames_missed_ += slots;
}

FrameState Service::frame_state() {
  FrameState f;
  {
    std::lock_guard lock(mutex_);
    f.hz = frame_hz_;
  }
  std::lock_guard lock(lateness_mutex_);
  f.count = frames_run_;
  f.missed = frames_missed_;
  for (const ClockTime late : lateness_) f.late_max_ms = std::max(f.late_max_ms, seconds(late) * 1000.0);
  return f;
}

std::vector<ClockTime> Service::frame_lateness() {
  std::lock_guard lock(lateness_mutex_);
  if (lateness_.size() < kLatenessSamples) return lateness_;
  std::vector<ClockTime> out(lateness_.begin() + static_cast<std::ptrdiff_t>(lateness_next_), lateness_.end());
  out.insert(out.end(), lateness_.begin(), lateness_.begin() + static_cast<std::ptrdiff_t>(lateness_next_));
  return out;
}

bool Service::ready() {
  std::lock_guard lock(mutex_);
  return ready_;
}

show::ApiConfig Service::api_config() {
  std::lock_guard lock(mutex_);
  return engine_->show().api;
}

void Service::request_stop() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const auto n = ::write(wake_fd_, &one, sizeof one);
}

int Service::run(SignalFd* signals) {
  auto timer = FrameTimer::open();
  if (!timer) {
    log_error(timer.error().message());
    return 1;
  }
  ClockTime start = clock_.now();
  ClockTime period;
  {
    std::lock_guard lock(mutex_);
    period = period_of(frame_hz_);
    frame_hz_changed_ = false;
  }
  ClockTime deadline = next_frame(start, period, start);
  if (auto armed = timer->arm(deadline); !armed) {
    log_error(armed.error().message());
    return 1;
  }
  std::vector<pollfd> fds = {{timer->fd(), POLLIN, 0}, {wake_fd_, POLLIN, 0}};
  if (signals != nullptr) fds.push_back({signals->fd(), POLLIN, 0});
  std::optional<ClockTime> stop_deadline;  // set once the safe-state fade began
  for (;;) {
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      log_error("frame loop: poll failed: " + std::string(std::strerror(errno)));
      break;
    }
    bool stop = (fds[1].revents & POLLIN) != 0;
    if (signals != nullptr && (fds[2].revents & POLLIN) != 0) handle_signals(*signals, stop);
    if (stop && !stop_deadline) stop_deadline = begin_stop();
    if ((fds[0].revents & POLLIN) == 0) continue;
    timer->acknowledge();
    const ClockTime mono = clock_.now();
    record_lateness(mono - deadline);
    frame(mono);
    if (stop_deadline) {
      std::lock_guard lock(mutex_);
      if (engine_->safe_state_reached({mono, show::local_time_of(std::time(nullptr))}) || mono >= *stop_deadline) break;
    }
    bool new_grid = false;
    {
      std::lock_guard lock(mutex_);
      if (frame_hz_changed_) {  // a reload changed the rate: a new grid from now
        start = clock_.now();
        period = period_of(frame_hz_);
        frame_hz_changed_ = false;
        new_grid = true;
      }
    }
    // Absolute deadlines on one grid: a late frame skips to the next slot, nothing drifts.
    const ClockTime previous = deadline;
    deadline = next_frame(start, period, clock_.now());
    if (!new_grid && deadline > previous + period) record_missed(std::uint64_t((deadline - previous) / period) - 1);
    if (auto armed = timer->arm(deadline); !armed) {
      log_error(armed.error().message());
      break;
    }
  }
  finish_stop();
  return 0;
}

ClockTime Service::begin_stop() {
  notifier_.stopping();
  std::lock_guard lock(mutex_);
  stopping_ = true;
  const show::Now t = now();
  engine_->begin_safe_state(t);
  const Millis fade = engine_->show().safe_fade;
  log_info("stopping: every light fades to the safe state over " + std::to_string(fade.count()) + " ms");
  return t.mono + fade + options_.stop_timeout;
}

void Service::handle_signals(SignalFd& signals, bool& stop) {
  bool hangup = false;
  for (const Signal s : signals.drain()) {
    if (s == Signal::terminate) stop = true;
    if (s == Signal::hangup) hangup = true;
  }
  if (stop || !hangup) return;
  // A burst of SIGHUPs is one reload: the file is read once, whatever it says then.
  notifier_.reloading(clock_.now(), "reloading " + options_.config.string());
  const Status reloaded = reload();
  notifier_.ready(reloaded ? "reloaded" : "reload failed, running show kept");
}

void Service::set_api_listener(ApiListener* listener) {
  std::lock_guard reload(reload_mutex_);
  api_listener_ = listener;
}

Status Service::reload_failed(const Error& error) {
  log_error("reload failed, the running show is kept: " + error.message());
  std::lock_guard lock(mutex_);
  reload_state_ = {false, error.message(), seconds(clock_.now() - started_)};
  return error;
}

Status Service::reload() {
  std::lock_guard reload(reload_mutex_);
  show::ApiConfig api_now;
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return fail("the daemon is stopping");
    api_now = engine_->show().api;
  }
  auto prepared = prepare(options_.config);
  if (!prepared) return reload_failed(prepared.error());
  // A new API address is bound before anything changes: a bad or busy one fails the reload and
  // the old listener keeps serving the running show.
  if (api_listener_ != nullptr && show::api_moves(api_now, prepared->show.api)) {
    auto moved = api_listener_->rebind(prepared->show.api);
    if (!moved)
      return reload_failed(
          fail(moved.error().kind(), moved.error().message() + "; the API stays on " + api_now.listen));
    log_info("API and staff page now on http://" + *moved + "/");
  }
  const std::size_t stations = prepared->show.stations.size();
  install(std::move(*prepared));
  if (auto buttons = restart_buttons(); !buttons) log_warning("reload: " + buttons.error().message());
  {
    std::lock_guard lock(mutex_);
    reload_state_ = {true, "", seconds(clock_.now() - started_)};
  }
  log_info("reloaded " + options_.config.string() + ": " + std::to_string(stations) + " station(s)");
  return ok();
}

void Service::finish_stop() {
  std::lock_guard reload(reload_mutex_);  // no reload from the API from here on
  buttons_.reset();
  // The safe state once more, exactly, and a bounded wait until every light that answers has
  // written it: the device holds it after we are gone. Lights a reload dropped go off.
  std::vector<std::pair<controller::Light*, fw::Rgbw16>> targets;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    std::set<const controller::Light*> named;
    for (const auto& s : stations_)
      for (std::size_t j = 0; j < s.lights.size(); ++j) {
        targets.emplace_back(s.lights[j].get(), s.sent[j].value_or(fw::Rgbw16{}));
        named.insert(s.lights[j].get());
      }
    for (const auto& l : pool_.all())
      if (!named.contains(l.get())) targets.emplace_back(l.get(), fw::Rgbw16{});
  }
  std::vector<std::uint64_t> before;
  for (auto& [light, colour] : targets) {
    before.push_back(light->stats().written);
    light->set(colour);
  }
  const auto deadline = clock_.now() + options_.stop_timeout;
  std::size_t pending = targets.size();
  while (clock_.now() < deadline) {
    pending = 0;
    for (std::size_t i = 0; i < targets.size(); ++i) {
      auto* light = targets[i].first;
      if (light->stats().written > before[i]) continue;
      if (light->health().state == controller::HealthState::disconnected) continue;  // gone: nothing to wait for
      ++pending;
    }
    if (pending == 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (pending > 0) log_warning(std::to_string(pending) + " light(s) did not confirm the safe state in time");
  pool_.stop_all();
  log_info("stopped");
}

nlohmann::json Service::state() {
  const FrameState frames = frame_state();  // before mutex_: the lateness ring is read outside the engine's lock
  std::lock_guard lock(mutex_);
  const show::Now t = now();
  DaemonState st;
  const auto& show = engine_->show();
  st.show_file = show.file.string();
  st.uptime_s = seconds(t.mono - started_);
  st.blackout = engine_->blacked_out();
  st.reload = reload_state_;
  st.frames = frames;
  st.stations = engine_->view(t);
  st.lux_hours_per_year = lux_hours_;
  for (std::size_t i = 0; i < show.stations.size() && i < stations_.size(); ++i) {
    std::vector<DeviceState> devices;
    for (std::size_t j = 0; j < show.stations[i].lights.size() && j < stations_[i].lights.size(); ++j) {
      const auto& light = *stations_[i].lights[j];
      devices.push_back(
          {show.stations[i].lights[j].address, show.stations[i].lights[j].role, light.health(), light.stats()});
    }
    st.devices.push_back(std::move(devices));
  }
  return state_json(st);
}

Status Service::reveal(const std::string& station, const show::RevealRequest& request) {
  std::lock_guard lock(mutex_);
  if (stopping_) return fail("the daemon is stopping");
  const show::Now t = now();
  AE_TRY(engine_->reveal(station, request, show::Source::operator_, t),
         "failed to reveal on station \"" + station + "\"");
  send_frame_locked(t);
  return ok();
}

Status Service::cycle(const std::string& station) {
  std::lock_guard lock(mutex_);
  if (stopping_) return fail("the daemon is stopping");
  const show::Now t = now();
  AE_TRY(engine_->cycle(station, t), "failed to cycle station \"" + station + "\"");
  send_frame_locked(t);
  return ok();
}

Status Service::blackout() {
  std::lock_guard lock(mutex_);
  if (stopping_) return fail("the daemon is stopping");
  const show::Now t = now();
  engine_->blackout(t);
  log_info("blackout");
  send_frame_locked(t);
  return ok();
}

}  // namespace ae::daemon
