// SPDX-License-Identifier: GPL-2.0-or-later
// One page of a packed net as SVG for printing and for cutting plotters (Silhouette, Cricut,
// ScanNCut): millimetres throughout, one Inkscape layer per job (README "## Net files").
#pragma once

#include <string>

#include "firmware_iface/core/result.h"
#include "pipeline/papercraft/net.h"
#include "pipeline/papercraft/net_textures.h"

namespace ae::papercraft {

/// The SVG of page `page` (1-based): width/height in mm, viewBox in mm (page coordinates), layers
/// (`<g id=... inkscape:groupmode="layer">`) print (the page texture as an embedded PNG, converted
/// C, M, Y -> R = 1 - C, G = 1 - M, B = 1 - Y), tabs (one `<polygon>` per tab, page mm, no
/// transforms), mountain, valley, cut (one `<line>` per segment), labels (`<text>`: the cut edge's
/// number on its tab and by its mate edge, piece numbers in a circle). `textures` may be null (or
/// hold no image for this page): white paper. Errors: page out of range, a texture of the wrong
/// type or size, an inconsistent net.
[[nodiscard]] Result<std::string> net_svg_text(const Net& net, int page, const NetTextures* textures);

/// The page's texture, or an empty Mat when there is none; an error when it does not match the page.
[[nodiscard]] Result<cv::Mat> page_texture(const Net& net, int page, const NetTextures* textures);

}  // namespace ae::papercraft
