// SPDX-License-Identifier: GPL-2.0-or-later
// The printable net: every page of a packed net at true size in one PDF (README "## Net files").
#pragma once

#include <string>

#include "firmware_iface/core/result.h"
#include "pipeline/papercraft/net.h"
#include "pipeline/papercraft/net_textures.h"

namespace ae::papercraft {

/// net.pdf: one page per net page, MediaBox = the sheet in points (mm / 25.4 * 72), nothing scaled.
/// The page texture (when given) as one /DeviceCMYK image with K = 0 at textures->dpi, over it in
/// 100 % K vectors: cut lines solid 0.3 mm, mountain folds dashed, valley folds dash-dot (0.2 mm;
/// flat folds hidden), edge labels, circled piece numbers; in the margins the assembly hint (page 1:
/// "Start with piece P1 ..."), a key to the line styles, "page N of M" and a 50 mm scale bar. Tabs
/// are outlined, not filled, so the texture's bleed shows on them. Byte-deterministic.
[[nodiscard]] Result<std::string> net_pdf_bytes(const Net& net, const NetTextures* textures);

}  // namespace ae::papercraft
