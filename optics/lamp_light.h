// SPDX-License-Identifier: GPL-2.0-or-later
// From a lamp's drive levels to the light it gives, so a lamp's state can be rendered: each
// channel (R, G, B, W) emits a known spectrum at full drive, scaled by the channel's response
// to its level, and the lamp's light is the sum. The levels are the device model's
// (fw::Rgbw16, controller Frame::colour); this file needs firmware_iface only, not controller.
#pragma once

#include <array>
#include <string>

#include "firmware_iface/colour.h"
#include "firmware_iface/core/result.h"
#include "firmware_iface/devices/config/led_emission.h"
#include "optics/light.h"
#include "optics/light_set.h"
#include "optics/spectrum.h"

namespace ae::optics {

/// One emitter of a lamp.
struct LampChannel {
  /// Spectral power at full drive (relative units, on the sheet). Empty: the lamp has no such
  /// channel (an RGB lamp's W), which then adds nothing whatever its level.
  Spectrum emission;
  /// Response curve: power = (level / 65535)^gamma. 1.0 when the levels are already linear
  /// light (the device model's convention); 2.2 for a lamp that applies no correction itself.
  double gamma = 1.0;
};

/// A lamp's four channels in the order of fw::Rgbw16: r, g, b, w.
struct LampEmission {
  std::string name;  ///< "edutainer lamp", used for the Light and in errors
  std::array<LampChannel, 4> channels;
};

/// A narrow-band LED channel: a Gaussian with this peak and full width at half maximum (nm),
/// scaled to `peak_power` (the same shape as the "red-led"/"green-led"/"blue-led" lights).
[[nodiscard]] LampChannel led_channel(double peak_nm, double fwhm_nm, double peak_power = 1.0, double gamma = 1.0);

/// The sum of the channels' spectra at `levels`, sampled 380–780 nm every 1 nm. All zero at
/// zero drive. Errors (invalid_input, naming the lamp and the channel) for a non-finite or
/// negative emission value, an invalid spectrum or a gamma that is not finite and positive.
[[nodiscard]] Result<Spectrum> lamp_spectrum(const LampEmission& lamp, fw::Rgbw16 levels);

/// The lamp at `levels` as an optics Light (its primary, tint and primaries under `inks`, as
/// light_from_spectrum gives them). Only the spectrum's shape matters to a Light (primaries are
/// relative to paper), so a lamp at half drive gives the same Light as at full drive. A dark
/// lamp (no power in 400–700 nm) reveals nothing and is an error that says so.
[[nodiscard]] Result<Light> lamp_light(const LampEmission& lamp, fw::Rgbw16 levels, const InkSpectra& inks);

/// A lamp from the device files' emission data (a catalogue family's or a Modbus map's, parsed by
/// common/config/devices): each channel a led_channel(peak, FWHM, power, gamma), or the columns
/// red, green, blue (and white, if present) of `spectrum_file` (optics' spectra CSV format, read
/// here: the one file access of this header). A channel the data lacks stays empty.
/// Errors (invalid_input, naming `name`): a missing or malformed spectrum file or column, a
/// non-finite or non-positive peak, FWHM, power or gamma.
[[nodiscard]] Result<LampEmission> lamp_emission(const fw::LedEmission& data, std::string name);

/// The lights a lamp can show as a set: its red, green and blue channels each at full drive
/// (lamp_light at (65535, 0, 0, 0) etc.), named "NAME-red", ..., under `inks`. Each must play
/// its own primary (a "red" channel whose power lies mostly outside 600–700 nm is an error
/// saying so), so the set can judge a print. `label` describes the set; `provenance` says where
/// the emission data came from.
[[nodiscard]] Result<LightSet> lamp_light_set(const LampEmission& lamp, std::string name, std::string label,
                                              std::string provenance, const InkSpectra& inks);

}  // namespace ae::optics
