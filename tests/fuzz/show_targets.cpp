// SPDX-License-Identifier: GPL-2.0-or-later
// Fuzz target of the show file: any bytes as a show. No crash, hang or sanitizer report; every
// refusal has the one error form; an accepted show holds every promise of the parser (fades fit
// their dwells, no strobes, known programs) and runs in the engine.
#include <string_view>

#include "daemon/show/engine.h"
#include "daemon/show/exposure.h"
#include "daemon/show/safety.h"
#include "daemon/show/show_file.h"
#include "tests/fuzz/fuzz_input.h"

namespace ae::fuzz {

void show_parse(Input in) {
  auto show = show::parse_show(as_text(in), "fuzz.toml");
  if (!show.ok()) {
    require(show.error().kind() == ErrorKind::invalid_input);
    require(show.error().message().rfind("fuzz.toml:", 0) == 0);
    return;
  }
  require(!show->stations.empty());
  require(show->frame_hz >= show::limits::min_frame_hz && show->frame_hz <= show::limits::max_frame_hz);
  for (const auto& [name, p] : show->programs) {
    require(!p.steps.empty());
    require(show::check_flashes(p).ok());
    for (const show::Step& s : p.steps) {
      require(s.dwell.count() >= 1 && s.fade.count() >= 0 && s.dark.count() >= 0);
      require((s.transition == show::Transition::crossfade ? s.fade : 2 * s.fade + s.dark) <= s.dwell);
      for (int v : s.colour.rgb) require(v >= 0 && v <= 255);
    }
  }
  for (std::size_t i = 0; i < show->stations.size(); ++i) {
    require(show->programs.contains(show->stations[i].program));
    require(!show->stations[i].lights.empty());
    const double lux = show::lux_hours_per_year(*show, i);
    require(lux >= 0 && lux == lux);
  }
  show::Engine engine{*show, {}, show::Now{}};
  for (const auto t : {ClockTime{0}, ClockTime{std::chrono::seconds{1}}, ClockTime{std::chrono::hours{1000}}}) {
    const auto frames = engine.frame(show::Now{t, show::LocalTime{}});
    require(frames.size() == show->stations.size());
    for (std::size_t i = 0; i < frames.size(); ++i) require(frames[i].lights.size() == show->stations[i].lights.size());
    require(engine.view(show::Now{t, show::LocalTime{}}).size() == show->stations.size());
  }
}

}  // namespace ae::fuzz
