// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/devices/writer.h"

#include <algorithm>

namespace ae::controller {

namespace {

constexpr auto kIdle = std::chrono::hours(1);

/// Errors after which the link cannot be trusted: the device left, the answer did not come (the
/// stream may be out of step) or the bytes on the wire were wrong. The rest (a refused
/// request) is retried on the same link until `failures_before_reopen`.
bool link_is_lost(ErrorKind kind) {
  return kind == ErrorKind::device_gone || kind == ErrorKind::timeout || kind == ErrorKind::io;
}

std::uint16_t lerp(std::uint16_t a, std::uint16_t b, double t) {
  return static_cast<std::uint16_t>(std::lround(double(a) + (double(b) - double(a)) * t));
}

}  // namespace

const char* to_string(HealthState state) {
  switch (state) {
    case HealthState::ok: return "ok";
    case HealthState::degraded: return "degraded";
    case HealthState::disconnected: return "disconnected";
  }
  return "unknown";
}

Writer::Writer(Driver& driver, WriterConfig config)
    : driver_{driver},
      config_{config},
      min_gap_{std::max(config.min_gap, driver.capabilities().min_gap)},
      refresh_{config.refresh.count() != 0 ? config.refresh : driver.capabilities().refresh},
      keepalive_{config.keepalive.count() != 0 ? config.keepalive : driver.capabilities().keepalive},
      backoff_{config.backoff, config.seed} {}

void Writer::submit(const Frame& frame) {
  const std::lock_guard lock{mutex_};
  ++stats_.submitted;
  if (pending_) ++stats_.superseded;
  pending_ = frame;
}

Health Writer::health() const {
  const std::lock_guard lock{mutex_};
  return health_;
}

WriterStats Writer::stats() const {
  const std::lock_guard lock{mutex_};
  return stats_;
}

std::optional<Frame> Writer::target() const {
  const std::lock_guard lock{mutex_};
  return target_;
}

void Writer::set_state(HealthState state, const std::string& error) {
  const std::lock_guard lock{mutex_};
  health_.state = state;
  if (!error.empty()) health_.last_error = error;
  health_.consecutive_failures = state == HealthState::ok ? 0 : health_.consecutive_failures;
  health_.retry_at = retry_at_;
}

fw::Rgbw16 Writer::colour_at(ClockTime now) const {
  if (!fade_) return shown_;
  const double total = double(fade_->duration.count());
  const double t = total <= 0 ? 1.0 : std::clamp(double((now - fade_->start) / Millis(1)) / total, 0.0, 1.0);
  return {lerp(fade_->from.r, fade_->to.r, t), lerp(fade_->from.g, fade_->to.g, t),
          lerp(fade_->from.b, fade_->to.b, t), lerp(fade_->from.w, fade_->to.w, t)};
}

void Writer::on_error(ClockTime now, const Error& error) {
  int failures = 0;
  {
    const std::lock_guard lock{mutex_};
    ++stats_.errors;
    failures = ++health_.consecutive_failures;
  }
  retry_at_ = now + backoff_.next();
  // A device that is gone, or one that keeps refusing, is closed and reopened; the state is
  // then replayed in full (devices.md §7).
  if (link_is_lost(error.kind()) || !driver_.is_open() || failures >= config_.failures_before_reopen) {
    driver_.close();
    replay_ = true;
    set_state(HealthState::disconnected, error.message());
  } else {
    set_state(HealthState::degraded, error.message());
  }
}

ClockTime Writer::tick(ClockTime now) {
  if (!driver_.is_open()) {
    if (retry_at_ && now < *retry_at_) return *retry_at_;
    if (const Status opened = driver_.open(); !opened) {
      on_error(now, opened.error());
      return *retry_at_;
    }
    {
      const std::lock_guard lock{mutex_};
      ++stats_.opens;
      replay_ = target_.has_value();
    }
    keepalive_due_ = keepalive_.count() > 0;
    retry_at_.reset();
    last_write_.reset();
    set_state(HealthState::ok, "");
  }
  if (retry_at_ && now < *retry_at_) return *retry_at_;
  retry_at_.reset();

  {
    const std::lock_guard lock{mutex_};
    if (pending_) {
      if (dirty_) ++stats_.superseded;
      const Frame incoming = *pending_;
      pending_.reset();
      const fw::Rgbw16 from = colour_at(now);
      target_ = incoming;
      dirty_ = true;
      // Fades the device cannot run itself (none, or longer than its longest) are streamed.
      const Capabilities& caps = driver_.capabilities();
      const bool device_runs_it = caps.device_fade && incoming.fade <= caps.max_device_fade;
      if (incoming.fade.count() > 0 && !device_runs_it)
        fade_ = HostFade{from, incoming.colour, now, incoming.fade};
      else
        fade_.reset();
    }
  }

  const bool refresh_due = refresh_.count() > 0 && last_write_ && now >= *last_write_ + refresh_;
  if (dirty_ || replay_ || fade_ || refresh_due) {
    const Millis gap = fade_ && !dirty_ ? std::max(min_gap_, config_.fade_step) : min_gap_;
    if (!last_write_ || now >= *last_write_ + gap) {
      Frame out;
      std::optional<Frame> target_copy = target();
      if (fade_) {
        out = {colour_at(now), Millis(0)};
        if (now >= fade_->start + fade_->duration) fade_.reset();
      } else if (dirty_) {
        out = *target_copy;
      } else {
        // Replay and refresh send the state itself, without repeating a transition.
        out = {target_copy ? target_copy->colour : shown_, Millis(0)};
      }
      if (const Status written = driver_.write(out); !written) {
        on_error(now, written.error());
        return next_deadline(now);
      }
      shown_ = out.colour;
      last_write_ = now;
      dirty_ = false;
      replay_ = false;
      backoff_.reset();
      {
        const std::lock_guard lock{mutex_};
        ++stats_.written;
      }
      set_state(HealthState::ok, "");
    }
  }

  if (keepalive_.count() > 0 && (keepalive_due_ || !last_keepalive_ || now >= *last_keepalive_ + keepalive_)) {
    if (const Status kept = driver_.keep_alive(); !kept) {
      on_error(now, kept.error());
      return next_deadline(now);
    }
    keepalive_due_ = false;
    last_keepalive_ = now;
    {
      const std::lock_guard lock{mutex_};
      ++stats_.keepalives;
    }
  }
  return next_deadline(now);
}

ClockTime Writer::next_deadline(ClockTime now) const {
  // Waiting out a backoff: nothing else is done before it ends.
  if (retry_at_ && *retry_at_ > now) return *retry_at_;
  ClockTime next = now + kIdle;
  bool pending = false;
  {
    const std::lock_guard lock{mutex_};
    pending = pending_.has_value();
  }
  if (dirty_ || replay_ || pending || fade_) {
    const Millis gap = fade_ && !dirty_ && !pending ? std::max(min_gap_, config_.fade_step) : min_gap_;
    next = std::min(next, last_write_ ? std::max(now, *last_write_ + gap) : now);
  }
  if (refresh_.count() > 0 && last_write_) next = std::min(next, *last_write_ + refresh_);
  if (keepalive_.count() > 0 && last_keepalive_) next = std::min(next, *last_keepalive_ + keepalive_);
  return std::max(next, now);
}

}  // namespace ae::controller
