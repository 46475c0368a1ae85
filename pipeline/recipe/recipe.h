// SPDX-License-Identifier: GPL-2.0-or-later
// The recipe: everything `edutainer print2d` needs to make a print, as one value. It is read from
// a TOML file (read_recipe) or built from command-line flags; every field has a default, and
// every error names the file, line and column of the offending key.
//
//   title = "Pelvis"
//   [[layers]]                     # one structure per ink
//   name = "bones"
//   ink = "cyan"                   # cyan | magenta | yellow (blue | red | green: mixed, warned)
//   files = ["Data/Model_299_Pelvis.vtk", "Data/Model_50?_Lumbar*.vtk"]   # paths or globs
//   [camera]  view = "anterior"  projection = "orthographic"
//   [page]    size = "A4"  dpi = 300
//
// See docs/recipes.md for every key and its default.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/config/range.h"
#include "firmware_iface/core/result.h"
#include "pipeline/mesh/decimate.h"
#include "pipeline/print/page.h"
#include "pipeline/render/brighten.h"
#include "pipeline/render/render_layers.h"
#include "pipeline/camera/camera.h"
#include "optics/ink.h"
#include "optics/ink_model.h"
#include "optics/separation.h"

namespace ae::recipe {

/// Where a layer's mesh comes from when it is not a set of mesh files: an InVesalius project
/// (a CT volume with surfaces): one of its stored surfaces, an isosurface of the CT at a
/// threshold, or a structure extracted from the CT; then optionally filtered by connected
/// pieces (docs/recipes.md, "Layers from a CT volume"; pipeline/volume/volume_source.h).
struct Inv3Source {
  std::filesystem::path file;
  std::optional<int> surface;          // index of a stored surface (surface_N.vtp), >= 0
  std::optional<double> threshold_hu;  // isosurface of the CT at this HU (finite)
  std::optional<std::string> extract;  // "airways": the air inside the head (pipeline/volume/airways.h)
  bool keep_largest = false;           // keep = "largest": only the piece with the largest area
  bool drop_border = false;            // drop pieces cut by the CT box's border
  double min_volume_mm3 = 0.0;         // drop pieces enclosing less (finite, >= 0)
  std::optional<double> body_hu;       // drop pieces lying outside the body (voxels >= body_hu)
};

struct LayerRecipe {
  std::string name;
  optics::Ink ink = optics::Ink::cyan;
  bool ink_auto = false;  // ink = "auto": print2d's chooser sets `ink` (pipeline/app/plan.h)
  std::vector<std::string> files;          // paths or globs, relative to the recipe's folder
  std::optional<Inv3Source> inv3;
  std::optional<mesh::DecimateTarget> decimate;
};

struct VerifyRecipe {
  optics::InkModelKind model = optics::InkModelKind::measured;  // the model the report is judged by
  double min_iou = 0.9;
  double max_leak = 0.15;
};

/// How the layers' coverages become ink amounts (optics/separation.h, docs/recipes.md).
enum class SeparationMode {
  compensated,  ///< cross-talk-compensated for the print's light set, on a pedestal tint (the default)
  direct,       ///< each layer's coverage printed as its ink, nothing else
};

struct SeparationRecipe {
  SeparationMode mode = SeparationMode::compensated;
  double min_contrast = 2.0;  ///< asked under every light: background ÷ a layer at full coverage
  double max_pedestal = 0.6;  ///< most of each ink the pedestal tint may hold
};

[[nodiscard]] std::string_view name(SeparationMode mode);

/// The compensated separation's options a recipe asks for (min_contrast on every light, max_pedestal);
/// print2d and the ink chooser both separate with these.
[[nodiscard]] optics::SeparationOptions separation_options(const SeparationRecipe& separation);

/// `[papercraft]`: the 3D foldable model (`edutainer papercraft`, docs/recipes.md "Papercraft").
/// The page is the net's sheet; its size and margin come from here, not from [page].
struct PapercraftRecipe {
  int triangles = 48;                            ///< paper mesh faces (12·4^k are exact subdivisions)
  double offset_mm = 5;                          ///< paper pushed out from the structures
  print::PaperSize page = print::PaperSize::a4;  ///< the net's sheet, portrait
  double margin_mm = 10;                         ///< kept free on every side of the sheet
  double tab_mm = 5;                             ///< glue tab height
  bool single_piece = false;                     ///< search towards one piece within time_budget_s
  double time_budget_s = 10;
  std::int64_t seed = 1;    ///< same recipe + seed -> the same net
  int dpi = 300;            ///< texture resolution of the pages
  double bleed_mm = 1.5;    ///< texture beyond the cut lines and onto tabs
  int render_height = 800;  ///< pixels of the lit renders (assembled*.png, internal-*.png)
};

struct Recipe {
  std::string title = "Anatomical Edutainer print";
  std::string attribution;
  std::filesystem::path base_dir;           // relative file names resolve here
  std::vector<LayerRecipe> layers;
  camera::ViewSpec view;
  print::PageSpec page;
  render::RenderOptions render;             // width/height are set from the page layout
  render::BrightenOptions brighten;
  std::optional<mesh::DecimateTarget> decimate;  // default for every layer
  VerifyRecipe verify;
  SeparationRecipe separation;
  /// The lights the print is made for and judged under (`lights`): "led" | "gel" | "ideal" | a
  /// device family or Modbus map | FILE.csv | FILE.toml (relative to base_dir); resolved by
  /// app::resolve_light_set.
  std::string lights = "led";
  std::vector<std::string> warnings;        // e.g. mixed inks that need two filters
  PapercraftRecipe papercraft;              // [papercraft]: only `edutainer papercraft` reads it
};

/// The accepted range of every numeric key (docs/recipes.md lists them). The TOML reader and
/// validate_settings (for values from flags) check against these same ranges.
namespace limits {
inline constexpr config::Range angle_deg{-360, 360};          // camera azimuth, elevation, roll
inline constexpr config::Range direction{-1e6, 1e6};          // view_direction, up components
inline constexpr config::Range fit_margin{0, 0.5};            // fraction of the image, [0, 0.5): 0.5 is refused
inline constexpr config::Range fov_deg{1, 120};               // perspective field of view
inline constexpr config::Range margin_mm{0, 100};             // page margin (the page layout checks the fit)
inline constexpr config::Range legend_height_mm{0, 200};
inline constexpr config::Range dpi{72, 1200};
inline constexpr config::Range supersample{1, 4};
inline constexpr config::Range opacity{0, 1};
inline constexpr config::Range edge_weight_min{0, 1};
inline constexpr config::Range edge_exponent{0, 16};
inline constexpr config::Range brighten_floor{0, 1};
inline constexpr config::Range brighten_gamma{0.05, 10};
inline constexpr config::Range normalise_percentile{0.5, 1};
inline constexpr config::Range decimate_ratio{0, 1};          // (0, 1]: 0 is refused
inline constexpr config::Range decimate_triangles{4, 1e9};
inline constexpr config::Range surface_index{0, 9999};        // surface_N.vtp of an .inv3
inline constexpr config::Range hounsfield{-32768, 32767};     // int16 CT values: threshold_hu, body_hu
inline constexpr config::Range min_volume_mm3{0, 1e12};
inline constexpr config::Range min_iou{0, 1};
inline constexpr config::Range max_leak{0, 1};
inline constexpr config::Range min_contrast{1.05, 100};  // below 1.05 nothing worth printing shows
inline constexpr config::Range max_pedestal{0, 1};
inline constexpr config::Range paper_triangles{12, 20000};   // [papercraft] triangles
inline constexpr config::Range paper_offset_mm{0, 100};      // [papercraft] offset_mm
inline constexpr config::Range tab_mm{0.5, 50};              // [papercraft] tab_mm
inline constexpr config::Range time_budget_s{0.1, 3600};     // [papercraft] time_budget_s
inline constexpr config::Range seed{0, 9007199254740992.0};  // [papercraft] seed, 0..2^53
inline constexpr config::Range bleed_mm{0, 5};               // [papercraft] bleed_mm (texture_net: 0-5)
inline constexpr config::Range render_height{64, 4096};      // [papercraft] render_height, pixels
}  // namespace limits

/// Parse a recipe from TOML text.
/// @param[in] text         the TOML document
/// @param[in] source_name  file name used in error messages
/// @param[in] base_dir     folder that relative mesh paths resolve against
/// @return the recipe with defaults filled in, or an error "FILE:LINE:COL: ..." naming the key
[[nodiscard]] Result<Recipe> parse_recipe(std::string_view text, const std::string& source_name,
                                          const std::filesystem::path& base_dir);

/// Read and parse a recipe file; relative paths resolve against the file's folder.
[[nodiscard]] Result<Recipe> read_recipe(const std::filesystem::path& file);

/// Every numeric setting finite and inside its `limits` range, directions non-zero (for values set
/// from flags after reading; the TOML reader already refused these with FILE:LINE:COL).
/// Errors are ErrorKind::invalid_input and name the recipe key.
[[nodiscard]] Status validate_settings(const Recipe& recipe);

/// Checks that need the whole recipe: validate_settings, at least one layer, unique names, inks;
/// adds warnings.
[[nodiscard]] Status validate_recipe(Recipe& recipe);

/// Parse "NAME:INK:FILE[,FILE...]" (the CLI's --layer flag).
[[nodiscard]] Result<LayerRecipe> parse_layer_flag(std::string_view flag);

}  // namespace ae::recipe
