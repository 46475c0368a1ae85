// SPDX-License-Identifier: GPL-2.0-or-later
// A Control that records what it was asked and keeps a small state the way the daemon would
// (a reveal changes the station's light), so the API, edutainerctl and the staff page are tested
// without the daemon. Thread-safe, like the real one.
#pragma once

#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "daemon/api/control.h"

namespace ae::daemon::test {

class FakeControl : public Control {
 public:
  struct Call {
    std::string what, station;
    show::RevealRequest reveal;
  };

  nlohmann::json state() override {
    std::lock_guard lock(mutex_);
    ++state_calls_;
    nlohmann::json stations = nlohmann::json::array();
    for (const auto& s : stations_) {
      stations.push_back({{"name", s.name},
                          {"program", "rgb"},
                          {"step", 0},
                          {"steps", 3},
                          {"light", s.light},
                          {"rgb", s.rgb},
                          {"reveals", s.reveals},
                          {"source", s.source},
                          {"open", true},
                          {"hold_left_s", nullptr},
                          {"lux_hours_per_year", 1234.5},
                          {"devices", nlohmann::json::array({{{"address", "sim:knee"},
                                                              {"role", "external"},
                                                              {"health", s.health},
                                                              {"last_error", s.last_error},
                                                              {"writes", 10},
                                                              {"errors", 0}}})}});
    }
    return {{"show", "/etc/edutainer/show.toml"},
            {"uptime_s", 1.5},
            {"blackout", blackout_},
            {"reload", {{"ok", true}, {"message", ""}, {"at_s", 0.0}}},
            {"stations", stations}};
  }

  Status reveal(const std::string& station, const show::RevealRequest& r) override {
    std::lock_guard lock(mutex_);
    calls_.push_back({"reveal", station, r});
    Station* s = find(station);
    if (s == nullptr) return fail(ErrorKind::not_found, "unknown station \"" + station + "\"");
    if (r.structure && *r.structure != "bones" && *r.structure != "vessels")
      return fail(ErrorKind::invalid_input, "station \"" + station + "\": no structure \"" + *r.structure + "\"");
    s->source = "operator";
    if (r.light) {
      s->light = *r.light;
      s->rgb = *r.light == "red"     ? std::array{255, 0, 0}
               : *r.light == "green" ? std::array{0, 255, 0}
               : *r.light == "blue"  ? std::array{0, 0, 255}
               : *r.light == "white" ? std::array{255, 255, 255}
                                     : std::array{0, 0, 0};
      s->reveals = *r.light == "red" ? "bones" : *r.light == "green" ? "muscles" : *r.light == "blue" ? "vessels" : "";
    } else if (r.rgb) {
      s->light = "rgb";
      s->rgb = *r.rgb;
      s->reveals = "";
    } else if (r.structure) {
      s->reveals = *r.structure;
      s->light = *r.structure == "bones" ? "red" : "blue";
    }
    return ok();
  }
  Status cycle(const std::string& station) override {
    std::lock_guard lock(mutex_);
    calls_.push_back({"cycle", station, {}});
    Station* s = find(station);
    if (s == nullptr) return fail(ErrorKind::not_found, "unknown station \"" + station + "\"");
    s->source = "show";
    blackout_ = false;
    return ok();
  }
  Status blackout() override {
    std::lock_guard lock(mutex_);
    calls_.push_back({"blackout", "", {}});
    blackout_ = true;
    for (auto& s : stations_) {
      s.light = "off";
      s.rgb = {0, 0, 0};
      s.reveals = "";
    }
    return ok();
  }
  Status reload() override {
    std::lock_guard lock(mutex_);
    calls_.push_back({"reload", "", {}});
    if (reload_error_.empty()) return ok();
    return fail(ErrorKind::invalid_input, reload_error_);
  }

  std::vector<Call> calls() {
    std::lock_guard lock(mutex_);
    return calls_;
  }
  int state_calls() {
    std::lock_guard lock(mutex_);
    return state_calls_;
  }
  void fail_reload_with(std::string message) {
    std::lock_guard lock(mutex_);
    reload_error_ = std::move(message);
  }
  void set_health(const std::string& station, std::string health, std::string last_error) {
    std::lock_guard lock(mutex_);
    if (Station* s = find(station)) {
      s->health = std::move(health);
      s->last_error = std::move(last_error);
    }
  }

 private:
  struct Station {
    std::string name, light = "red";
    std::array<int, 3> rgb{255, 0, 0};
    std::string reveals = "bones", source = "show", health = "ok", last_error;
  };
  static Station named(std::string name) {
    Station s;
    s.name = std::move(name);
    return s;
  }
  Station* find(const std::string& name) {
    for (auto& s : stations_)
      if (s.name == name) return &s;
    return nullptr;
  }

  std::mutex mutex_;
  std::vector<Station> stations_ = {named("knee"), named("skull")};
  std::vector<Call> calls_;
  bool blackout_ = false;
  int state_calls_ = 0;
  std::string reload_error_;
};

}  // namespace ae::daemon::test
