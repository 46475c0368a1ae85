// SPDX-License-Identifier: GPL-2.0-or-later
// edutainerd: the exhibition light-show daemon.
//   edutainerd --config /etc/edutainer/show.toml [--devices-dir DIR]
//   edutainerd --config show.toml --check        # validate (0, or 2 with file:line) and exit
// Thin main: arguments (CLI11), signals blocked before any thread starts (signalfd), the
// service (daemon/service), the HTTP API when built with it. Exit codes: common/exit_codes.h.
// CLI11 2.1 trips gcc 12's -Wnull-dereference inside its own string helpers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "common/exit_codes.h"
#include "controller/devices/catalogue.h"
#include "controller/devices/system_links.h"
#include "daemon/service/log.h"
#include "daemon/service/service.h"
#include "daemon/service/signals.h"

#if AE_HAVE_API
#include "daemon/api/http_api.h"
#include "daemon/service/service_control.h"
#endif

namespace {

int check_only(const std::filesystem::path& config, const std::filesystem::path& devices_dir) {
  auto catalogue = ae::controller::load_catalogue(devices_dir);
  if (!catalogue) {
    ae::daemon::log_error(catalogue.error().message());
    return ae::exit_code_for(catalogue.error());
  }
  ae::controller::SystemLinks links;  // nothing is opened: drivers are only built
  ae::SteadyClock clock;
  const ae::daemon::LightPool pool{links, std::move(*catalogue), devices_dir, clock};
  auto show = ae::daemon::check_show(config, pool);
  if (!show) {
    ae::daemon::log_error(show.error().message());
    return ae::exit_code_for(show.error());
  }
  std::size_t lights = 0;
  for (const auto& s : show->stations) lights += s.lights.size();
  std::cout << config.string() << ": ok, " << show->stations.size() << " station(s), " << lights << " light(s)\n";
  return ae::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "edutainerd: the exhibition light-show daemon (systemd Type=notify; SIGHUP reloads, SIGTERM fades "
      "to the safe state and exits)"};
  std::filesystem::path config;
  std::filesystem::path devices_dir;
  bool check = false;
  app.add_option("--config", config, "the show file (TOML, docs/shows.md)")->required();
  app.add_option("--devices-dir", devices_dir,
                 "folder of the device catalogue and Modbus maps (default: $EDUTAINER_CONFIG_DIR/devices, "
                 "/etc/edutainer/devices, the source tree's configs/devices)");
  app.add_flag("--check", check, "validate the show and its light addresses, print a summary and exit (0 ok, 2 error)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? ae::kExitOk : ae::kExitUsage;
  }
  if (devices_dir.empty()) devices_dir = ae::controller::default_devices_dir();
  if (check) return check_only(config, devices_dir);

  // Before any thread (writers, buttons, HTTP) starts, so every thread inherits the blocked mask.
  auto signals = ae::daemon::SignalFd::open();
  if (!signals) {
    ae::daemon::log_error(signals.error().message());
    return ae::kExitFailure;
  }
  ae::controller::SystemLinks links;
  ae::daemon::ServiceOptions options;
  options.config = config;
  options.devices_dir = devices_dir;
  auto service = ae::daemon::Service::create(options, links);
  if (!service) {
    ae::daemon::log_error(service.error().message());
    return ae::exit_code_for(service.error());
  }
  ae::daemon::log_info("running " + config.string());

#if AE_HAVE_API
  ae::daemon::ServiceControl control{**service};
  ae::daemon::HttpApi api{control, (*service)->api_config()};
  ae::daemon::HttpApiListener listener{api};
  // The lights matter more than the staff page: a port in use is logged, the show still runs.
  if (auto started = api.start(); started)
    ae::daemon::log_info("API and staff page on http://" + api.address() + "/");
  else
    ae::daemon::log_error("the HTTP API is not running: " + started.error().message());
  (*service)->set_api_listener(&listener);  // a reload that changes [api] listen rebinds
#else
  ae::daemon::log_warning("built without the HTTP API: no staff page, no edutainerctl commands");
#endif

  const int rc = (*service)->run(&*signals);
#if AE_HAVE_API
  (*service)->set_api_listener(nullptr);
  api.stop();
#endif
  return rc;
}
