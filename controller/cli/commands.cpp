// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/cli/commands.h"

#include <cstdio>
#include <fstream>
#include <ostream>
#include <vector>

#include "common/exit_codes.h"
#include "common/files/read_file.h"
#include "controller/cli/rgb_arg.h"
#include "controller/devices/recording_links.h"
#include "controller/devices/registry.h"
#include "controller/devices/system_links.h"
#include "controller/devices/udev_rules.h"
#include "controller/transport/hidapi_link.h"
#include "controller/transport/libusb_link.h"
#include "firmware_iface/devices/blink1/blink1_protocol.h"

namespace ae::controller::cli {

namespace {

constexpr const char* kFixHint =
    "install the udev rule (edutainerctl udev-rules --output /etc/udev/rules.d/70-edutainer-lights.rules, "
    "then sudo udevadm control --reload), add yourself to its group (sudo usermod -aG edutainer-lights $USER, "
    "log in again) and replug the light";

/// Print the error and return its exit code (2 for what the user can fix, 1 for the rest).
int report(std::ostream& err, const Error& error) {
  err << "edutainerctl: " << error.message() << "\n";
  return exit_code_for(error);
}

Result<fw::Rgbw16> parse_colour(const ColourArgs& a) {
  auto v = parse_rgb_arg(a.rgb);
  if (!v) return fail(ErrorKind::invalid_input, "failed to parse --rgb \"" + a.rgb + "\": " + v.error().message());
  fw::Rgbw16 c = fw::to_rgbw16(fw::Rgb8{std::uint8_t((*v)[0]), std::uint8_t((*v)[1]), std::uint8_t((*v)[2])});
  if (a.white) {
    if (*a.white < 0 || *a.white > 255) return fail(ErrorKind::invalid_input, "failed to parse --white: expected 0-255");
    c.w = fw::level_from_u8(std::uint8_t(*a.white));
  }
  if (a.fade_ms < 0 || a.fade_ms > kMaxFadeMs)
    return fail(ErrorKind::invalid_input, "failed to parse --fade: expected 0-" + std::to_string(kMaxFadeMs) + " ms");
  return c;
}

struct Built {
  DeviceAddress address;
  Catalogue catalogue;
  std::unique_ptr<Driver> driver;
};

Result<Built> build(const Common& common, const std::string& address_text, LinkProvider& links,
                    const DriverOptions& options = {}) {
  auto address = parse_address(address_text);
  if (!address) return address.error();
  Built b;
  b.address = *address;
  if (address->kind == DeviceAddress::Kind::hid_family || address->kind == DeviceAddress::Kind::udmx ||
      address->kind == DeviceAddress::Kind::hid_lamp) {
    auto cat = load_catalogue(common.devices_dir);
    if (!cat) return cat.error();
    b.catalogue = std::move(*cat);
  }
  DriverContext ctx{links, b.catalogue, common.devices_dir, options};
  auto driver = make_driver(default_registry(), *address, ctx);
  if (!driver) return driver.error();
  b.driver = std::move(*driver);
  return b;
}

std::string rgb_text(fw::Rgbw16 c) {
  char s[96];
  std::snprintf(s, sizeof s, "rgb %u,%u,%u  white %u  (16-bit %u %u %u %u)", fw::u8_from_level(c.r),
                fw::u8_from_level(c.g), fw::u8_from_level(c.b), fw::u8_from_level(c.w), c.r, c.g, c.b, c.w);
  return s;
}

}  // namespace

int run_devices(const Common& common, std::ostream& out, std::ostream& err) {
  auto cat = load_catalogue(common.devices_dir);
  if (!cat) return report(err, cat.error());
  const auto ids = cat->all_ids();
  int found = 0;
  int denied = 0;
  auto hid = hid_enumerate_devices(ids);
  if (!hid) return report(err, hid.error());
  for (const auto& d : *hid) {
    const auto* entry = cat->match({d.id.vid, d.id.pid, d.usage_page, d.product, d.manufacturer});
    if (entry == nullptr || entry->transport == fw::UsbTransport::usb_control) continue;
    ++found;
    out << entry->family << (d.serial.empty() ? "" : ":" + d.serial) << "  " << entry->name << "  " << to_string(d.id)
        << "  " << d.path << "  " << (d.accessible ? "ok" : "permission denied") << "\n";
    if (!d.accessible) ++denied;
  }
  auto usb = UsbContext::create();
  if (usb) {
    auto list = (*usb)->enumerate(ids);
    if (list) {
      for (const auto& d : *list) {
        const auto* entry = cat->match({d.id.vid, d.id.pid, std::nullopt, d.product, d.manufacturer});
        if (entry == nullptr || entry->transport != fw::UsbTransport::usb_control) continue;
        // Without access the strings of a shared V-USB id cannot be read: say so rather than guess.
        ++found;
        out << entry->driver << (d.serial.empty() ? "" : ":" + d.serial) << "/1  " << entry->name << "  "
            << to_string(d.id) << "  usb bus " << int(d.bus) << " device " << int(d.address) << "  "
            << (d.accessible ? "ok" : "permission denied") << "\n";
        if (!d.accessible) ++denied;
      }
    }
  }
  if (found == 0) {
    out << "no lights from " << cat->source.string() << " are connected (HID families: " << cat->family_list() << ").\n"
        << "If one is plugged in: " << kFixHint << ".\n";
    return kExitOk;
  }
  if (denied > 0) {
    err << "edutainerctl: " << denied << " light(s) found but not accessible (permission denied); to fix: " << kFixHint << "\n";
    return kExitFailure;
  }
  return kExitOk;
}

int run_set(const Common& common, const std::string& device, const ColourArgs& colour, std::ostream& out,
            std::ostream& err) {
  auto c = parse_colour(colour);
  if (!c) return report(err, c.error());
  SystemLinks links;
  auto built = build(common, device, links);
  if (!built) return report(err, built.error());
  Driver& d = *built->driver;
  // Say what is sent, not what was asked: a light without fades of its own shows the colour at
  // once (the daemon's Writer streams fades; this one-shot command does not), and a light
  // without a white channel shows white added into R, G and B.
  const Capabilities& caps = d.capabilities();
  Frame frame{*c, Millis(colour.fade_ms)};
  std::string notes;
  if (frame.fade.count() > 0 && !caps.device_fade) {
    frame.fade = Millis(0);
    notes += "  (no fade: the light has no fades of its own; shown at once)";
  }
  const fw::Rgbw16 shown = caps.has_white ? *c : fw::fold_white(*c);
  if (c->w > 0 && !caps.has_white) notes += "  (white added into R, G, B: the light has no white channel)";
  // Refuse a fade the device cannot run before anything is opened or sent.
  if (Status fits = check_device_fade(d.name(), caps, frame.fade); !fits) return report(err, fits.error());
  Status s = d.open();
  if (s) s = d.write(frame);
  if (!s) {
    const int code = report(err, s.error());
    if (s.error().message().find("permission denied") != std::string::npos) err << "edutainerctl: to fix: " << kFixHint << "\n";
    return code;
  }
  out << d.name() << ": " << rgb_text(shown) << (frame.fade.count() > 0 ? "  fade " + std::to_string(frame.fade.count()) + " ms" : "")
      << notes << "\n";
  d.close();
  return kExitOk;
}

int run_get(const Common& common, const std::string& device, std::ostream& out, std::ostream& err) {
  SystemLinks links;
  auto built = build(common, device, links);
  if (!built) return report(err, built.error());
  Driver& d = *built->driver;
  if (Status s = d.open(); !s) return report(err, s.error());
  auto c = d.read();
  if (!c) return report(err, c.error());
  out << d.name() << ": " << rgb_text(*c) << "\n";
  return kExitOk;
}

int run_encode(const Common& common, const EncodeArgs& args, std::ostream& out, std::ostream& err) {
  auto c = parse_colour(args.colour);
  if (!c) return report(err, c.error());
  if (args.tickle_ms != 0 && !args.keepalive)
    return report(err, fail(ErrorKind::invalid_input, "failed to parse --tickle: it is sent only with --keepalive"));
  std::string kind = args.kind;
  // Shorthand for map encodings: no host is contacted, so any endpoint will do.
  if (kind.starts_with("modbus:")) kind = "modbus-tcp://localhost:502/1?map=" + kind.substr(7);
  RecordingLinks links;
  DriverOptions options;
  options.blink1_tickle = Millis(args.tickle_ms);
  options.modbus_check_signature = false;
  auto built = build(common, kind, links, options);
  if (!built) return report(err, built.error());
  const auto driver = driver_for(built->address, built->catalogue);
  if (args.version && (!driver || *driver != "blink1"))
    return report(err, fail(ErrorKind::invalid_input, "failed to encode --version: it is a blink1 command"));
  Driver& d = *built->driver;
  Status s = d.open();
  if (s) s = d.write({*c, Millis(args.colour.fade_ms)});
  if (s && args.keepalive) s = d.keep_alive();
  if (!s) return report(err, s.error());
  if (args.read) (void)d.read();  // the request is recorded; there is no reply to decode
  for (const auto& call : links.calls()) out << describe(call) << "\n";
  if (args.version) out << "feature " << to_hex(fw::blink1::encode(fw::blink1::GetVersion{})) << "\n";
  return kExitOk;
}

int run_udev_rules(const Common& common, const UdevArgs& args, std::ostream& out, std::ostream& err) {
  auto cat = load_catalogue(common.devices_dir);
  if (!cat) return report(err, cat.error());
  auto generated = generate_udev_rules(*cat, args.group);
  if (!generated) return report(err, generated.error());
  const std::string& rules = *generated;
  if (args.check) {
    auto text = files::read_file(*args.check);
    if (!text) return report(err, text.error());
    if (*text != rules) {
      err << "edutainerctl: " << args.check->string() << " is out of date with " << cat->source.string()
          << "; regenerate it with edutainerctl udev-rules --output " << args.check->string() << "\n";
      return kExitCheckFailed;
    }
    out << args.check->string() << " is up to date\n";
    return kExitOk;
  }
  if (args.output) {
    std::ofstream file{*args.output, std::ios::binary | std::ios::trunc};
    file << rules;
    if (!file) return report(err, fail(ErrorKind::io, "failed to write " + args.output->string()));
    return kExitOk;
  }
  out << rules;
  return kExitOk;
}

}  // namespace ae::controller::cli
