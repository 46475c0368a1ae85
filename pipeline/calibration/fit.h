// SPDX-License-Identifier: GPL-2.0-or-later
// The measured model of one light from the chart's patches: the eight Neugebauer primaries from
// the solids and overprints, a Yule–Nielsen n from the ramps and mid-tones, and each visible ink's
// tone value increase at 50 %. Pure.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "firmware_iface/core/result.h"
#include "optics/neugebauer.h"

namespace ae::calibration {

/// One patch as read in a photo.
struct PatchReading {
  std::string name;            ///< the chart's patch name
  double c = 0, m = 0, y = 0;  ///< printed ink amounts
  double luminance = 0;        ///< relative to the paper around it (1 = paper)
};

struct FittedLight {
  std::string reveals;            ///< "red", "green" or "blue"
  optics::Primaries primaries{};  ///< paper (1), C, M, Y, MY, CY, CM, CMY
  double yule_nielsen_n = 1;      ///< best n in [1, 8] over the ramps and mid-tones
  /// Per ink C, M, Y: effective minus nominal coverage of the 50 % patch (Murray–Davies), when
  /// the ink shows under this light (its solid below 0.8 of paper); else nullopt.
  std::array<std::optional<double>, 3> tvi50;
  double rms = 0;                   ///< RMS of model minus reading over every patch
  std::vector<std::string> photos;  ///< the photos it was fitted from
};

/// The largest Yule–Nielsen n the fit tries.
inline constexpr double kMaxYuleNielsenN = 8.0;

/// Fit one light from its readings (several photos' readings may be concatenated: each patch's
/// median is used). Every solid (paper, C, ... CMY) must be present.
/// @return the fit, or an invalid_input error naming a missing solid or a reading that is not
///         finite or not positive for paper
[[nodiscard]] Result<FittedLight> fit_light(const std::vector<PatchReading>& readings, const std::string& reveals);

/// Which light ("red", "green", "blue") a chart photo was taken under: the colour of its paper
/// when one channel holds ≥ 60 % of it (linear R, G, B), else the one ink of C, M, Y whose solid
/// goes dark (below half the next darkest). nullopt when neither tells.
/// @param[in] how  set to how it was decided ("paper colour", "dark ramp")
[[nodiscard]] std::optional<std::string> guess_light(const cv::Vec3d& paper_rgb,
                                                     const std::vector<PatchReading>& readings, std::string& how);

}  // namespace ae::calibration
