// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/lit_render.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "optics/verify.h"

namespace ae::papercraft {
namespace {

// The nearest triangle at each pixel centre: its index (−1 = none) and the perspective-correct
// barycentric weights of its corners 1 and 2.
struct Raster {
  cv::Mat face;  // CV_32SC1
  cv::Mat bary;  // CV_32FC2
};

Raster rasterise(const mesh::TriMesh& mesh, const camera::Camera& camera, cv::Size size) {
  Raster r{cv::Mat(size, CV_32SC1, cv::Scalar(-1)), cv::Mat(size, CV_32FC2, cv::Scalar::all(0))};
  cv::Mat depth(size, CV_32FC1, cv::Scalar(std::numeric_limits<float>::infinity()));
  const std::array<double, 16> m = camera.view_projection_d();
  struct Projected {
    double x, y, z, iw;
    bool ok;
  };
  std::vector<Projected> p(mesh.positions.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& v = mesh.positions[i];
    double clip[4];
    for (int row = 0; row < 4; ++row)
      clip[row] = m[0 * 4 + row] * v[0] + m[1 * 4 + row] * v[1] + m[2 * 4 + row] * v[2] + m[3 * 4 + row];
    const bool ok = clip[3] > 1e-12 && std::isfinite(clip[0]) && std::isfinite(clip[1]) && std::isfinite(clip[2]);
    const double iw = ok ? 1.0 / clip[3] : 0.0;
    p[i] = {(clip[0] * iw + 1.0) * 0.5 * size.width, (1.0 - clip[1] * iw) * 0.5 * size.height, clip[2] * iw, iw, ok};
  }
  const auto edge = [](const Projected& a, const Projected& b, double x, double y) {
    return (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
  };
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const Projected &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    if (!a.ok || !b.ok || !c.ok) continue;  // behind the eye: a fitted camera never has one
    const double area = edge(a, b, c.x, c.y);
    if (area == 0 || !std::isfinite(area)) continue;
    const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}))));
    const int x1 = std::min(size.width - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}))));
    const int y1 = std::min(size.height - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = y0; y <= y1; ++y) {
      auto* face_row = r.face.ptr<int>(y);
      auto* bary_row = r.bary.ptr<cv::Vec2f>(y);
      auto* depth_row = depth.ptr<float>(y);
      const double py = y + 0.5;
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5;
        const double l0 = edge(b, c, px, py) / area, l1 = edge(c, a, px, py) / area, l2 = edge(a, b, px, py) / area;
        if (l0 < 0 || l1 < 0 || l2 < 0) continue;
        const double z = l0 * a.z + l1 * b.z + l2 * c.z;  // NDC depth is affine in screen space
        if (!(z < depth_row[x])) continue;
        const double w0 = l0 * a.iw, w1 = l1 * b.iw, w2 = l2 * c.iw, sum = w0 + w1 + w2;
        depth_row[x] = float(z);
        face_row[x] = int(f);
        bary_row[x] = {float(w1 / sum), float(w2 / sum)};
      }
    }
  }
  return r;
}

bool finite_mesh(const mesh::TriMesh& mesh) {
  for (const auto& v : mesh.positions)
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) return false;
  for (const auto& t : mesh.triangles)
    if (t[0] >= mesh.positions.size() || t[1] >= mesh.positions.size() || t[2] >= mesh.positions.size()) return false;
  return true;
}

// Camera fitted to the box, with the image's aspect following the box's extent in the view.
Result<camera::Camera> fit_view(const camera::ViewSpec& spec, const mesh::Box3& box) {
  auto square = camera::fit_camera(spec, box, 1.0);
  if (!square) return square.error();
  const camera::Vec3d right = square->right(), up = square->up;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (int i = 0; i < 8; ++i) {
    const double q[3] = {(i & 1) ? box.max[0] : box.min[0], (i & 2) ? box.max[1] : box.min[1],
                         (i & 4) ? box.max[2] : box.min[2]};
    const double s[2] = {q[0] * right[0] + q[1] * right[1] + q[2] * right[2],
                         q[0] * up[0] + q[1] * up[1] + q[2] * up[2]};
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], s[k]), hi[k] = std::max(hi[k], s[k]);
  }
  double aspect = (hi[1] - lo[1]) > 0 ? (hi[0] - lo[0]) / (hi[1] - lo[1]) : 1.0;
  aspect = std::clamp(std::isfinite(aspect) ? aspect : 1.0, 0.25, 4.0);
  return camera::fit_camera(spec, box, aspect);
}

// The pixel of a page raster at page millimetres (u, v), clamped to the image.
cv::Point page_pixel(double u, double v, int dpi, cv::Size size) {
  const int x = int(std::floor(u * dpi / 25.4)), y = int(std::floor(v * dpi / 25.4));
  return {std::clamp(x, 0, size.width - 1), std::clamp(y, 0, size.height - 1)};
}

double srgb_decode(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

double median(std::vector<float> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

std::vector<float> values_in(const cv::Mat& image, const cv::Mat& region) {
  std::vector<float> out;
  for (int y = 0; y < image.rows; ++y) {
    const float* l = image.ptr<float>(y);
    const std::uint8_t* in = region.ptr<std::uint8_t>(y);
    for (int x = 0; x < image.cols; ++x)
      if (in[x]) out.push_back(l[x]);
  }
  return out;
}

cv::Mat binary(const cv::Mat& mask) {
  cv::Mat out;
  cv::compare(mask, 0, out, cv::CMP_NE);
  return out;
}

cv::Mat dilate1(const cv::Mat& mask) {
  cv::Mat out;
  cv::dilate(mask, out, cv::Mat::ones(3, 3, CV_8U));
  return out;
}

bool reveals(optics::Ink ink, const std::string& primary) {
  const auto p = optics::revealing_primaries(ink);
  return std::find(p.begin(), p.end(), primary) != p.end();
}

}  // namespace

cv::Mat mesh_silhouette(const mesh::TriMesh& mesh, const camera::Camera& camera, cv::Size size) {
  const Raster r = rasterise(mesh, camera, size);
  cv::Mat out;
  cv::compare(r.face, 0, out, cv::CMP_GE);
  return out;
}

Result<ModelView> view_folded_model(const mesh::TriMesh& paper, const Net& net, const PageTextures& textures,
                                    const std::vector<mesh::TriMesh>& wrapped, const ViewOptions& options) {
  const auto bad = [](const std::string& what) {
    return fail(ErrorKind::invalid_input, "failed to render the folded model: " + what);
  };
  if (paper.triangles.empty()) return bad("the paper mesh has no faces");
  if (!finite_mesh(paper)) return bad("the paper mesh has a position that is not finite or an index out of range");
  if (net.corners.size() != paper.triangles.size() || net.face_piece.size() != paper.triangles.size())
    return bad(fmt::format("the net has {} faces' corners and {} face pieces, the paper mesh {} faces",
                           net.corners.size(), net.face_piece.size(), paper.triangles.size()));
  if (options.image_height < 16 || options.image_height > 8192)
    return bad(fmt::format("image height {} is outside 16-8192 pixels", options.image_height));
  if (textures.dpi < 10 || textures.dpi > 2400) return bad(fmt::format("dpi {} is outside 10-2400", textures.dpi));
  for (std::size_t i = 0; i < textures.pages.size(); ++i)
    if (!textures.pages[i].empty() && textures.pages[i].type() != CV_32FC3)
      return bad(fmt::format("page {}'s texture is not C, M, Y floats (CV_32FC3)", i + 1));
  for (std::size_t l = 0; l < textures.layer_masks.size(); ++l) {
    if (textures.layer_masks[l].size() != textures.pages.size())
      return bad(fmt::format("layer {} has masks for {} pages, the texture {} pages", l + 1,
                             textures.layer_masks[l].size(), textures.pages.size()));
    for (std::size_t i = 0; i < textures.pages.size(); ++i)
      if (!textures.layer_masks[l][i].empty() && textures.layer_masks[l][i].type() != CV_8UC1)
        return bad(fmt::format("layer {}'s mask of page {} is not 8-bit grey (CV_8UC1)", l + 1, i + 1));
  }
  for (std::size_t f = 0; f < net.corners.size(); ++f) {
    const int piece = net.face_piece[f];
    if (piece < 0 || std::size_t(piece) >= net.pieces.size()) return bad(fmt::format("face {} has no piece", f));
    const int page = net.pieces[std::size_t(piece)].page;
    if (page < 1 || (!textures.pages.empty() && std::size_t(page) > textures.pages.size()))
      return bad(fmt::format("face {} lies on page {}, the texture has {} pages (is the net packed?)", f, page,
                             textures.pages.size()));
    for (const Vec2d& c : net.corners[f])
      if (!std::isfinite(c[0]) || !std::isfinite(c[1]))
        return bad(fmt::format("face {} has a corner that is not finite", f));
  }
  mesh::Box3 box = mesh::bounds(paper);
  for (const mesh::TriMesh& w : wrapped) {
    if (!finite_mesh(w)) return bad("a wrapped mesh has a position that is not finite or an index out of range");
    box.add(mesh::bounds(w));
  }
  auto fitted = fit_view(options.view, box);
  if (!fitted) return fitted.error().context("failed to render the folded model: no camera");

  ModelView view;
  view.camera = *fitted;
  const int height = options.image_height;
  const cv::Size size(std::max(1, int(std::lround(height * view.camera.aspect))), height);
  const Raster raster = rasterise(paper, view.camera, size);
  view.face = raster.face;
  cv::compare(raster.face, 0, view.silhouette, cv::CMP_GE);
  view.cmy = cv::Mat(size, CV_32FC3, cv::Scalar::all(0));
  view.shade = cv::Mat(size, CV_32FC1, cv::Scalar(0));
  for (std::size_t l = 0; l < textures.layer_masks.size(); ++l) view.masks.emplace_back(size, CV_8UC1, cv::Scalar(0));

  // Face normals, for the shading of assembled.png only.
  const camera::Vec3d forward = view.camera.forward();
  std::vector<float> cosine(paper.triangles.size());
  for (std::size_t f = 0; f < paper.triangles.size(); ++f) {
    const auto& t = paper.triangles[f];
    const auto &a = paper.positions[t[0]], &b = paper.positions[t[1]], &c = paper.positions[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    cosine[f] = len > 0 ? float(std::abs(n[0] * forward[0] + n[1] * forward[1] + n[2] * forward[2]) / len) : 0.f;
  }
  for (int y = 0; y < size.height; ++y) {
    const int* face_row = raster.face.ptr<int>(y);
    const cv::Vec2f* bary_row = raster.bary.ptr<cv::Vec2f>(y);
    cv::Vec3f* cmy_row = view.cmy.ptr<cv::Vec3f>(y);
    float* shade_row = view.shade.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) {
      const int f = face_row[x];
      if (f < 0) continue;
      const auto& c = net.corners[std::size_t(f)];
      const double b1 = bary_row[x][0], b2 = bary_row[x][1], b0 = 1.0 - b1 - b2;
      const double u = b0 * c[0][0] + b1 * c[1][0] + b2 * c[2][0], v = b0 * c[0][1] + b1 * c[1][1] + b2 * c[2][1];
      const std::size_t page = std::size_t(net.pieces[std::size_t(net.face_piece[std::size_t(f)])].page - 1);
      shade_row[x] = cosine[std::size_t(f)];
      if (page < textures.pages.size() && !textures.pages[page].empty()) {
        const cv::Mat& tex = textures.pages[page];
        cmy_row[x] = tex.at<cv::Vec3f>(page_pixel(u, v, textures.dpi, tex.size()));
      }
      for (std::size_t l = 0; l < textures.layer_masks.size(); ++l) {
        if (page >= textures.layer_masks[l].size()) continue;
        const cv::Mat& mask = textures.layer_masks[l][page];
        if (mask.empty()) continue;
        if (mask.at<std::uint8_t>(page_pixel(u, v, textures.dpi, mask.size())))
          view.masks[l].at<std::uint8_t>(y, x) = 255;
      }
    }
  }
  for (const mesh::TriMesh& w : wrapped) view.wrapped.push_back(mesh_silhouette(w, view.camera, size));
  return view;
}

const char* name(Lighting lighting) { return lighting == Lighting::internal ? "internal" : "external"; }

optics::Light transmission_light(const optics::Light& light) {
  optics::Light out = light;
  out.name = light.name;
  out.label = light.label + " (through the paper)";
  for (double& p : out.primaries) p = std::sqrt(std::max(0.0, p / std::max(1e-9, light.primaries[0])));
  out.primaries_source = "sqrt of " + light.primaries_source + " (one pass through the ink)";
  out.spectrum.reset();
  return out;
}

cv::Mat lit_luminance(const ModelView& view, const optics::Light& light, Lighting lighting, optics::InkModelKind kind,
                      const optics::ModelOptions& model) {
  const bool through = lighting == Lighting::internal;
  // The ideal model ignores primaries, so its transmission is the square root of its reflectance.
  const optics::Light used = through && kind == optics::InkModelKind::measured ? transmission_light(light) : light;
  cv::Mat out(view.cmy.size(), CV_32FC1, cv::Scalar(0));
  for (int y = 0; y < out.rows; ++y) {
    const cv::Vec3f* cmy = view.cmy.ptr<cv::Vec3f>(y);
    const std::uint8_t* in = view.silhouette.ptr<std::uint8_t>(y);
    float* l = out.ptr<float>(y);
    for (int x = 0; x < out.cols; ++x) {
      if (!in[x]) continue;
      double value = optics::luminance(cmy[x][0], cmy[x][1], cmy[x][2], used, kind, model);
      if (through && kind == optics::InkModelKind::ideal) value = std::sqrt(std::max(0.0, value));
      l[x] = float(value);
    }
  }
  return out;
}

cv::Mat lit_rgb(const cv::Mat& luminance, const optics::Light& light) {
  cv::Mat out(luminance.size(), CV_32FC3, cv::Scalar::all(0));
  for (int y = 0; y < out.rows; ++y) {
    const float* l = luminance.ptr<float>(y);
    cv::Vec3f* rgb = out.ptr<cv::Vec3f>(y);
    for (int x = 0; x < out.cols; ++x)
      for (int k = 0; k < 3; ++k)
        rgb[x][k] = float(optics::srgb_encode(std::clamp(double(light.tint[std::size_t(k)]) * l[x], 0.0, 1.0)));
  }
  return out;
}

cv::Mat luminance_from_rgb8(const cv::Mat& rgb8, const optics::Light& light) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (light.tint[std::size_t(i)] > light.tint[std::size_t(k)]) k = i;
  const double tint = std::max(1e-6, double(light.tint[std::size_t(k)]));
  float table[256];
  for (int v = 0; v < 256; ++v) table[v] = float(srgb_decode(v / 255.0) / tint);
  cv::Mat out(rgb8.size(), CV_32FC1);
  for (int y = 0; y < out.rows; ++y) {
    const cv::Vec3b* in = rgb8.ptr<cv::Vec3b>(y);
    float* l = out.ptr<float>(y);
    for (int x = 0; x < out.cols; ++x) l[x] = table[in[x][k]];
  }
  return out;
}

Result<cv::Mat> assembled_rgb(const ModelView& view, optics::InkModelKind kind, const optics::ModelOptions& model) {
  auto white = optics::light_by_name("white");
  if (!white) return white.error();
  auto preview = optics::preview_rgb(view.cmy, *white, kind, model);
  if (!preview) return preview.error().context("failed to render assembled.png");
  cv::Mat out = *preview;
  const float grey = float(optics::srgb_encode(0.2));
  for (int y = 0; y < out.rows; ++y) {
    cv::Vec3f* rgb = out.ptr<cv::Vec3f>(y);
    const float* shade = view.shade.ptr<float>(y);
    const std::uint8_t* in = view.silhouette.ptr<std::uint8_t>(y);
    for (int x = 0; x < out.cols; ++x) {
      if (!in[x]) {
        rgb[x] = {grey, grey, grey};
        continue;
      }
      const double lit = 0.35 + 0.65 * shade[x];  // a lamp beside the eye, and some room light
      for (int k = 0; k < 3; ++k) rgb[x][k] = float(optics::srgb_encode(srgb_decode(rgb[x][k]) * lit));
    }
  }
  return out;
}

Result<RevealFigures> reveal_figures(const RevealInput& input, const RevealThresholds& thresholds) {
  const auto bad = [](const std::string& what) {
    return fail(ErrorKind::invalid_input, "failed to compute the reveal figures: " + what);
  };
  if (!std::isfinite(thresholds.min_iou) || !std::isfinite(thresholds.max_leak) || thresholds.min_iou < 0 ||
      thresholds.min_iou > 1 || thresholds.max_leak < 0 || thresholds.max_leak > 1)
    return bad(fmt::format("thresholds must be numbers in [0, 1], got min_iou {} and max_leak {}", thresholds.min_iou,
                           thresholds.max_leak));
  if (input.silhouette.empty() || input.silhouette.type() != CV_8UC1) return bad("no model silhouette (CV_8UC1)");
  const cv::Size size = input.silhouette.size();
  if (input.masks.size() != input.layers.size())
    return bad(fmt::format("{} masks for {} layers", input.masks.size(), input.layers.size()));
  if (!input.wrapped.empty() && input.wrapped.size() != input.layers.size())
    return bad(fmt::format("{} wrapped silhouettes for {} layers", input.wrapped.size(), input.layers.size()));
  for (std::size_t i = 0; i < input.masks.size(); ++i) {
    if (input.masks[i].size() != size || input.masks[i].type() != CV_8UC1)
      return bad(fmt::format("layer \"{}\"'s mask is not 8-bit grey of the render's size", input.layers[i].name));
    if (!input.wrapped.empty() && (input.wrapped[i].size() != size || input.wrapped[i].type() != CV_8UC1))
      return bad(fmt::format("layer \"{}\"'s wrapped silhouette is not 8-bit grey of the render's size",
                             input.layers[i].name));
  }
  for (const LitLayer& layer : input.layers)
    for (const std::string& p : optics::revealing_primaries(layer.ink)) {
      const auto it = input.luminance.find(p);
      if (it == input.luminance.end()) return bad(fmt::format("no {} light for layer \"{}\"", p, layer.name));
      if (it->second.size() != size || it->second.type() != CV_32FC1)
        return bad(fmt::format("the {} render is not a luminance image of the silhouette's size", p));
    }

  const cv::Mat model = binary(input.silhouette);
  std::vector<cv::Mat> masks, wide;
  cv::Mat any_wide(size, CV_8UC1, cv::Scalar(0));
  for (const cv::Mat& m : input.masks) {
    cv::Mat inside;
    cv::bitwise_and(binary(m), model, inside);
    masks.push_back(inside);
    wide.push_back(dilate1(inside));
    cv::bitwise_or(any_wide, wide.back(), any_wide);
  }
  cv::Mat background_region;
  cv::bitwise_and(model, ~any_wide, background_region);

  RevealFigures out;
  out.thresholds = thresholds;
  const char* lighting = name(input.lighting);
  for (std::size_t i = 0; i < input.layers.size(); ++i) {
    const LitLayer& layer = input.layers[i];
    const std::vector<std::string> primaries = optics::revealing_primaries(layer.ink);
    std::vector<RevealRow> rows;
    cv::Mat dark_all(size, CV_8UC1, cv::Scalar(255));
    const int covered = cv::countNonZero(masks[i]);
    const bool empty = covered == 0;
    const int model_pixels = cv::countNonZero(model);
    const double area_fraction = model_pixels > 0 ? double(covered) / model_pixels : 0.0;
    const bool everywhere = area_fraction >= kWholeModel;
    for (const std::string& p : primaries) {
      const cv::Mat& l = input.luminance.at(p);
      RevealRow row;
      row.layer = layer.name;
      row.ink = std::string(optics::name(layer.ink));
      row.primary = p;
      const auto light_name = input.light_names.find(p);
      row.light = light_name != input.light_names.end() ? light_name->second : p;
      row.lighting = lighting;
      const double bg = median(values_in(l, background_region));
      row.background = std::isnan(bg) ? 1.0 : bg;
      row.structure = empty ? row.background : median(values_in(l, masks[i]));
      row.contrast = row.structure > 0 ? row.background / row.structure : std::numeric_limits<double>::infinity();
      // Midway in density; a black structure (L = 0) counts as 30 density units below its background.
      row.threshold = row.structure < row.background
                          ? std::sqrt(row.background * std::max(row.structure, 1e-3 * row.background))
                          : 0.0;
      cv::Mat dark;
      cv::compare(l, row.threshold, dark, cv::CMP_LT);
      cv::bitwise_and(dark, model, dark);
      cv::bitwise_and(dark_all, dark, dark_all);
      row.iou_single = empty ? 0.0 : optics::tolerant_overlap(dark, masks[i]).iou;
      // Ghosts: layers this light should not show, outside every layer it does show.
      cv::Mat shown(size, CV_8UC1, cv::Scalar(0));
      for (std::size_t j = 0; j < input.layers.size(); ++j)
        if (reveals(input.layers[j].ink, p)) cv::bitwise_or(shown, wide[j], shown);
      for (std::size_t j = 0; j < input.layers.size(); ++j) {
        if (reveals(input.layers[j].ink, p)) continue;
        cv::Mat region;
        cv::bitwise_and(masks[j], ~shown, region);
        if (cv::countNonZero(region) == 0) continue;
        const double mean = cv::mean(l, region)[0];
        row.leak_by_layer[input.layers[j].name] = std::abs(1.0 - mean / row.background);
      }
      rows.push_back(std::move(row));
    }
    const double iou = empty ? 0.0 : optics::tolerant_overlap(dark_all, masks[i]).iou;
    double iou_wrapped = -1;
    if (!input.wrapped.empty()) iou_wrapped = optics::tolerant_overlap(dark_all, binary(input.wrapped[i])).iou;
    for (RevealRow& row : rows) {
      row.iou = iou;
      row.iou_wrapped = iou_wrapped;
      row.area_fraction = area_fraction;
      row.revealed = std::isfinite(iou) && iou >= thresholds.min_iou && !everywhere;
      if (everywhere)
        out.failures.push_back(
            fmt::format("{}'s ink covers {:.1f} % of the model ({} lighting): nothing to reveal it "
                        "against",
                        row.layer, 100.0 * area_fraction, lighting));
      else if (empty)
        out.failures.push_back(
            fmt::format("{} is not seen in the view ({} lighting): its projected mask is empty", row.layer, lighting));
      else if (!row.revealed)
        out.failures.push_back(fmt::format("{} not revealed under {} ({}): IoU {:.2f} < {:.2f}", row.layer, row.light,
                                           lighting, iou, thresholds.min_iou));
      for (const auto& [other, leak] : row.leak_by_layer)
        if (!(leak <= thresholds.max_leak)) {
          row.leak_ok = false;
          out.failures.push_back(fmt::format("{} leaks under {} ({}): {:.2f} > {:.2f}", other, row.light, lighting,
                                             leak, thresholds.max_leak));
        }
      out.rows.push_back(std::move(row));
    }
  }
  if (input.layers.empty()) out.failures.push_back("no layers to reveal");
  out.pass = out.failures.empty();
  return out;
}

}  // namespace ae::papercraft
