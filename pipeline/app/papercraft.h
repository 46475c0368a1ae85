// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer papercraft`: a recipe in, a foldable 3D model out. The data flow:
//   layers -> meshes -> paper mesh + per-layer wrapped meshes (make_paper_meshes) -> net (unfold)
//   -> pages (pack_pieces) -> per-structure texture (texture_net) -> paper.obj, net.obj,
//   net-N.svg, net.pdf -> the folded model rendered under white, external R, G, B light and a lamp
//   inside (lit_render.h) with the projected masks -> reveal figures -> report.json,
// all staged under temporary names and renamed together at the end (print::OutputSet).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "firmware_iface/core/result.h"
#include "pipeline/app/progress.h"
#include "pipeline/papercraft/lit_render.h"
#include "pipeline/papercraft/net.h"
#include "pipeline/recipe/recipe.h"

namespace ae::app {

/// The files of a papercraft folder besides the net files (verify_papercraft reads these).
inline constexpr const char* kSilhouetteFile = "silhouette.png";  // the model in the lit renders' view
/// "mask-<layer>.png": the layer's ink mask projected onto the folded model (the renders' view).
[[nodiscard]] std::string projected_mask_file(const std::string& layer);
/// "wrapped-<layer>.png": the silhouette of the layer's wrapped paper mesh, same camera.
[[nodiscard]] std::string wrapped_mask_file(const std::string& layer);
/// "assembled-<primary>.png" (external) or "internal-<primary>.png".
[[nodiscard]] std::string lit_render_file(papercraft::Lighting lighting, const std::string& primary);

/// The sheet of a [papercraft] table: its paper size in portrait and margin.
[[nodiscard]] papercraft::Sheet papercraft_sheet(const recipe::PapercraftRecipe& paper);

struct PapercraftResult {
  std::filesystem::path out_dir;
  std::vector<std::string> files;  // names written in out_dir
  papercraft::RevealFigures external, internal;
  bool revealed = false;  // every structure revealed under its light, outside and inside
  int faces = 0, pieces = 0, pages = 0;
  double seconds = 0;
};

/// Make the papercraft set of `recipe` in `out_dir` (created if missing). On failure nothing in
/// out_dir is changed (OutputSet); on success the set replaces the previous one.
/// Reveal figures that fail are not an error: the result and report.json say so.
[[nodiscard]] Result<PapercraftResult> run_papercraft(const recipe::Recipe& recipe,
                                                      const std::filesystem::path& out_dir, Progress& progress);

/// report.json's "lit_renders" object of one lighting's figures (and back, for verify).
[[nodiscard]] nlohmann::json to_json(const papercraft::RevealFigures& figures);

}  // namespace ae::app
