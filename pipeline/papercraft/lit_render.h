// SPDX-License-Identifier: GPL-2.0-or-later
// The folded, textured paper model rendered as a person would see it: under white light, under an
// external red, green or blue light, and with a lamp inside shining through the paper. And the
// reveal figures of those renders: is each structure dark where its ink is, under its light?
//
// The view (view_folded_model) is a small exact CPU rasteriser: z-buffer, the nearest face per
// pixel centre, perspective-correct barycentrics, and the texture read at that point of the face's
// page (Net::corners are the texture coordinates, in page mm). What each pixel sees is kept as ink
// amounts (C, M, Y), so every lighting is a pure function of the same view (see README.md, "Lit renders").
#pragma once

#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "firmware_iface/core/result.h"
#include "optics/ink.h"
#include "optics/ink_model.h"
#include "optics/light.h"
#include "pipeline/camera/camera.h"
#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/net.h"

namespace ae::papercraft {

/// The texture of a packed net as the lit renders read it.
struct PageTextures {
  std::vector<cv::Mat> pages;  // per page (index page - 1): CV_32FC3 C, M, Y in [0, 1] at dpi; empty = white
  int dpi = 300;
  std::vector<std::vector<cv::Mat>> layer_masks;  // [layer][page] CV_8UC1, non-zero = that structure's ink
};

struct ViewOptions {
  camera::ViewSpec view;   // anterior, orthographic, 5 % margin
  int image_height = 800;  // pixels; the width follows the model's aspect (within 1:4 and 4:1)
};

/// What the camera sees of the folded model, per pixel.
struct ModelView {
  camera::Camera camera;
  cv::Mat face;                  // CV_32SC1: paper face index, −1 = background
  cv::Mat cmy;                   // CV_32FC3: ink amounts seen (0 on the background)
  cv::Mat shade;                 // CV_32FC1: |cos| between the face normal and the viewing direction
  cv::Mat silhouette;            // CV_8UC1 0 / 255: the model
  std::vector<cv::Mat> masks;    // per layer: its ink mask on the texture, seen through the camera (0 / 255)
  std::vector<cv::Mat> wrapped;  // per wrapped mesh: its silhouette through the same camera (0 / 255)
};

/// Render the folded model.
/// @param[in] paper     the paper mesh (closed; CCW seen from outside)
/// @param[in] net       packed: every piece on a page in [1, textures.pages.size()], corners in page mm
/// @param[in] textures  one texture per page (or empty ones), masks per layer and page (or none)
/// @param[in] wrapped   per layer, its wrapped paper mesh (may be empty: no wrapped silhouettes)
/// @return the view, or invalid_input naming the problem (sizes, types, pages, NaN positions, dpi)
[[nodiscard]] Result<ModelView> view_folded_model(const mesh::TriMesh& paper, const Net& net,
                                                  const PageTextures& textures,
                                                  const std::vector<mesh::TriMesh>& wrapped,
                                                  const ViewOptions& options);

/// The silhouette of a mesh through a camera, `size` pixels (0 / 255).
[[nodiscard]] cv::Mat mesh_silhouette(const mesh::TriMesh& mesh, const camera::Camera& camera, cv::Size size);

/// External light falls on the printed side and comes back through the ink twice; a lamp inside
/// shines through the paper and its ink once.
enum class Lighting { external, internal };

[[nodiscard]] const char* name(Lighting lighting);

/// The light as seen through the sheet from a lamp inside: each Neugebauer primary's transmittance
/// relative to bare paper is the square root of its reflectance relative to paper (reflected light
/// crosses the ink layer twice, transmitted light once; the paper's own transmittance cancels
/// because every figure is relative to bare paper). Name gets " (through the paper)".
[[nodiscard]] optics::Light transmission_light(const optics::Light& light);

/// Relative luminance (bare paper = 1) of each model pixel under a light; 0 on the background.
[[nodiscard]] cv::Mat lit_luminance(const ModelView& view, const optics::Light& light, Lighting lighting,
                                    optics::InkModelKind kind, const optics::ModelOptions& model);

/// A lit render as an image: the light's tint × luminance, sRGB-encoded R, G, B in [0, 1] (CV_32FC3),
/// black background (the room is dark but for that light).
[[nodiscard]] cv::Mat lit_rgb(const cv::Mat& luminance, const optics::Light& light);

/// The inverse of lit_rgb for an 8-bit image read back (CV_8UC3 R, G, B): the luminance, from the
/// channel where the light's tint is brightest.
[[nodiscard]] cv::Mat luminance_from_rgb8(const cv::Mat& rgb8, const optics::Light& light);

/// assembled.png: the print's colours under white light (optics::preview_rgb), shaded by the
/// faces' angle to the viewer so the folds read, on a mid-grey background. CV_32FC3 sRGB R, G, B.
[[nodiscard]] Result<cv::Mat> assembled_rgb(const ModelView& view, optics::InkModelKind kind,
                                            const optics::ModelOptions& model);

struct LitLayer {
  std::string name;
  optics::Ink ink = optics::Ink::cyan;
};

/// One structure under one light of its ink, outside or inside lighting.
struct RevealRow {
  std::string layer, ink, light, primary;  // light: its name; primary: "red", "green", "blue"
  std::string lighting;                    // "external" or "internal"
  double background = 1;                   // median L of the model outside every layer's ±1 px mask (1: none)
  double structure = 1;                    // median L inside this layer's projected mask
  double threshold = 0;      // dark = L < sqrt(background × max(structure, background / 1000)); 0 when not darker
  double contrast = 1;       // background / structure
  double iou = 0;            // dark under every light of the ink vs the projected mask, ±1 px (decides revealed)
  double iou_single = 0;     // dark under this light alone vs the projected mask
  double iou_wrapped = -1;   // the same dark region vs the wrapped mesh's silhouette, ±1 px; −1: not given
  double area_fraction = 0;  // of the model covered by the projected mask; ≥ kWholeModel: nothing to reveal against
  std::map<std::string, double> leak_by_layer;  // other layers' ghost: |1 − mean L(inside it) / background|
  bool revealed = false, leak_ok = true;
};

/// A structure whose ink covers this much of the model has no background to show against: not revealed.
inline constexpr double kWholeModel = 0.99;

struct RevealThresholds {
  double min_iou = 0.9, max_leak = 0.15;
};

struct RevealFigures {
  RevealThresholds thresholds;
  std::vector<RevealRow> rows;
  bool pass = false;
  std::vector<std::string> failures;  // "bones not revealed under red-led (internal): IoU 0.62 < 0.90"
};

/// What the figures are computed from: images of one lighting, the same for in-process renders and
/// for PNGs read back (verify).
struct RevealInput {
  Lighting lighting = Lighting::external;
  std::map<std::string, cv::Mat> luminance;        // primary ("red", "green", "blue") → CV_32FC1 L
  std::map<std::string, std::string> light_names;  // primary → light name (for the rows)
  cv::Mat silhouette;                              // CV_8UC1, the model
  std::vector<LitLayer> layers;
  std::vector<cv::Mat> masks;    // per layer, projected (CV_8UC1)
  std::vector<cv::Mat> wrapped;  // per layer or empty
};

/// The reveal figures of one lighting. An empty mask (the structure is not seen), a mask over the
/// whole model (kWholeModel: its ink everywhere) and a figure that is not finite are failures, never a pass.
/// @return the figures, or invalid_input for missing lights, mismatched sizes or types
[[nodiscard]] Result<RevealFigures> reveal_figures(const RevealInput& input, const RevealThresholds& thresholds);

}  // namespace ae::papercraft
