// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/verify.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/quality/qualityssim.hpp>

namespace ae::optics {

namespace {

const cv::Mat& tolerance_kernel() {
  static const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});  // ±1 px, diagonals included
  return k;
}

cv::Mat dilated(const cv::Mat& mask) {
  cv::Mat out;
  cv::dilate(mask, out, tolerance_kernel());
  return out;
}

cv::Mat binary(const cv::Mat& mask) {
  cv::Mat out;
  cv::compare(mask, 0, out, cv::CMP_GT);
  return out;
}

// Median of a CV_32FC1 channel over the non-zero pixels of a mask (0 for an empty mask).
double median_in(const cv::Mat& channel, const cv::Mat& mask) {
  std::vector<float> values;
  for (int r = 0; r < channel.rows; ++r) {
    const auto* v = channel.ptr<float>(r);
    const auto* m = mask.ptr<std::uint8_t>(r);
    for (int c = 0; c < channel.cols; ++c)
      if (m[c] != 0) values.push_back(std::clamp(v[c], 0.0F, 1.0F));
  }
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

std::size_t channel_of(const std::string& primary) { return primary == "red" ? 0 : (primary == "green" ? 1 : 2); }

std::string join(const std::vector<std::string>& items, std::string_view sep) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : std::string(sep)) + s;
  return out;
}

Status check_print_and_layers(const cv::Mat& cmy, const std::vector<LayerSpec>& layers) {
  if (cmy.empty()) return fail("print is empty");
  if (cmy.type() != CV_32FC3)
    return fail(fmt::format("print must be CV_32FC3 (C, M, Y ink amounts), got depth {} with {} channels", cmy.depth(),
                            cmy.channels()));
  std::set<std::string> names;
  for (const auto& layer : layers) {
    if (layer.name.empty()) return fail("a layer has no name");
    if (!names.insert(layer.name).second) return fail(fmt::format("layer \"{}\" given twice", layer.name));
    const std::string where = fmt::format("layer \"{}\"", layer.name);
    if (layer.mask.empty()) return fail(where + ": mask is empty");
    if (layer.mask.type() != CV_8UC1)
      return fail(fmt::format("{}: mask must be CV_8UC1, got depth {} with {} channels", where, layer.mask.depth(),
                              layer.mask.channels()));
    if (layer.mask.size() != cmy.size())
      return fail(fmt::format("{}: mask is {}x{} but the print is {}x{}", where, layer.mask.cols, layer.mask.rows,
                              cmy.cols, cmy.rows));
  }
  return ok();
}

Status check_lights(const std::vector<LayerSpec>& layers, const std::map<std::string, Light>& lights) {
  for (const auto& layer : layers) {
    for (const auto& primary : revealing_primaries(layer.ink)) {
      if (lights.count(primary) == 0) {
        std::vector<std::string> have;
        for (const auto& [key, light] : lights) have.push_back(key);
        return fail(fmt::format("layer \"{}\" ({}) needs a {} light (have: {})", layer.name, name(layer.ink), primary,
                                have.empty() ? "none" : join(have, ", ")));
      }
    }
  }
  for (const auto& [key, light] : lights)
    if (light.reveals != key)
      return fail(fmt::format("light \"{}\" is given as the {} light but reveals {}", light.name, key, light.reveals));
  return ok();
}

Status check_thresholds(const Thresholds& t) {
  const auto in_unit = [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; };
  if (!in_unit(t.min_iou) || !in_unit(t.max_leak))
    return fail(ErrorKind::invalid_input,
                fmt::format("thresholds must be numbers in [0, 1], got min_iou {} and max_leak {}", t.min_iou, t.max_leak));
  return ok();
}

bool figures_finite(const LayerFigures& f) {
  for (const double v : {f.coverage, f.ink_luminance, f.threshold, f.iou, f.dice, f.iou_single, f.dice_single, f.ssim})
    if (!std::isfinite(v)) return false;
  for (const auto& [other, ghost] : f.leak_by_layer)
    if (!std::isfinite(ghost)) return false;
  return true;
}

// SSIM's size for an image: area-downscaled so the longer side is at most max_side (0 = as is).
cv::Size ssim_size(cv::Size size, int max_side) {
  const int side = std::max(size.width, size.height);
  if (max_side <= 0 || side <= max_side) return size;
  const double f = static_cast<double>(max_side) / side;
  return {std::max(1, static_cast<int>(std::lround(size.width * f))), std::max(1, static_cast<int>(std::lround(size.height * f)))};
}

cv::Mat resized_to(const cv::Mat& image, cv::Size size) {
  if (image.size() == size) return image;
  cv::Mat out;
  cv::resize(image, out, size, 0, 0, cv::INTER_AREA);
  return out;
}

// Mean SSIM of two same-size CV_32FC1 images in [0, 1], on the 0–255 scale SSIM's constants assume.
double ssim255(const cv::Mat& reference, const cv::Mat& image) {
  cv::Mat ref255, img255;  // never in place: the inputs may share the caller's pixels
  reference.convertTo(ref255, CV_32F, 255.0);
  image.convertTo(img255, CV_32F, 255.0);
  return cv::quality::QualitySSIM::compute(ref255, img255, cv::noArray())[0];
}

// Ghost contrast of each layer not meant to show under a light (README.md, "Leak").
std::map<std::string, double> ghosts_under(const std::string& primary, const cv::Mat& revealed,
                                           const std::vector<LayerSpec>& layers, const std::vector<cv::Mat>& masks,
                                           const std::vector<cv::Mat>& wide_masks) {
  cv::Mat shown = cv::Mat::zeros(revealed.size(), CV_8UC1);
  cv::Mat any = shown.clone();
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const cv::Mat& wide = wide_masks[i];
    any |= wide;
    const auto ps = revealing_primaries(layers[i].ink);
    if (std::find(ps.begin(), ps.end(), primary) != ps.end()) shown |= wide;
  }
  const cv::Mat background = ~any;
  const double paper = cv::countNonZero(background) > 0 ? cv::mean(revealed, background)[0] : 1.0;
  std::map<std::string, double> out;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto ps = revealing_primaries(layers[i].ink);
    if (std::find(ps.begin(), ps.end(), primary) != ps.end()) continue;
    const cv::Mat inside = masks[i] & ~shown;
    double ghost = 0.0;
    if (cv::countNonZero(inside) > 0 && paper > 0.0)
      ghost = std::clamp(1.0 - cv::mean(revealed, inside)[0] / paper, 0.0, 1.0);
    out[layers[i].name] = ghost;
  }
  return out;
}

// The part of the page where anything is: ink in the print or a layer's mask, padded so that the
// ±1 px tolerance and the SSIM window see paper around it. Outside it every figure is paper on
// paper, so the checks run on this crop alone (a page is mostly margin and background).
cv::Rect content_box(const cv::Mat& cmy, const std::vector<LayerSpec>& layers) {
  int top = cmy.rows, bottom = -1, left = cmy.cols, right = -1;
  for (int r = 0; r < cmy.rows; ++r) {
    const auto* p = cmy.ptr<cv::Vec3f>(r);
    for (int c = 0; c < cmy.cols; ++c) {
      if (p[c][0] > 0.0F || p[c][1] > 0.0F || p[c][2] > 0.0F) {
        top = std::min(top, r);
        bottom = r;
        left = std::min(left, c);
        right = std::max(right, c);
      }
    }
  }
  cv::Rect box = bottom < 0 ? cv::Rect() : cv::Rect(left, top, right - left + 1, bottom - top + 1);
  for (const LayerSpec& layer : layers) {
    const cv::Rect m = cv::boundingRect(layer.mask);
    if (m.area() > 0) box = box.area() > 0 ? (box | m) : m;
  }
  if (box.area() == 0) return {0, 0, cmy.cols, cmy.rows};
  constexpr int kPad = 16;
  const cv::Rect padded(box.x - kPad, box.y - kPad, box.width + 2 * kPad, box.height + 2 * kPad);
  return padded & cv::Rect(0, 0, cmy.cols, cmy.rows);
}

}  // namespace

std::vector<std::string> revealing_primaries(Ink ink) {
  const auto comps = process_components(ink);
  std::vector<std::string> out;
  constexpr std::array<const char*, 3> primary = {"red", "green", "blue"};  // C, M, Y absorb these
  for (std::size_t i = 0; i < 3; ++i)
    if (comps[i] > 0) out.emplace_back(primary[i]);
  return out;
}

Overlap tolerant_overlap(const cv::Mat& a, const cv::Mat& b) {
  const cv::Mat ab = binary(a), bb = binary(b);
  const int na = cv::countNonZero(ab), nb = cv::countNonZero(bb);
  if (na + nb == 0) return {1.0, 1.0};
  const int hits = cv::countNonZero(ab & dilated(bb)) + cv::countNonZero(bb & dilated(ab));
  const double dice = static_cast<double>(hits) / (na + nb);
  return {dice / (2.0 - dice), dice};
}

double ssim01(const cv::Mat& reference, const cv::Mat& image, int max_side) {
  // Downscale first, then scale to 0–255: the page-sized copies would cost more than the SSIM.
  const cv::Size size = ssim_size(reference.size(), max_side);
  return ssim255(resized_to(reference, size), resized_to(image, size));
}

Result<PreparedPrint> prepare_print(const cv::Mat& cmy_page, const std::vector<LayerSpec>& layers_page,
                                    const VerifyOptions& options) {
  if (auto s = check_print_and_layers(cmy_page, layers_page); !s.ok()) return s.error().context("failed to verify print");
  if (!cv::checkRange(cmy_page)) return fail("failed to verify print: print contains NaN or infinite ink amounts");
  PreparedPrint p;
  p.has_ink = cv::countNonZero(cmy_page.reshape(1) > 0.0F) > 0;
  p.box = content_box(cmy_page, layers_page);
  p.cmy = cmy_page(p.box);
  p.options = options;
  p.ssim_size = ssim_size(p.box.size(), options.ssim_max_side);
  std::vector<cv::Mat> channels;
  cv::split(p.cmy, channels);
  for (const LayerSpec& page_layer : layers_page) {
    LayerSpec layer = page_layer;
    layer.mask = page_layer.mask(p.box);
    p.masks.push_back(binary(layer.mask));
    p.wide_masks.push_back(dilated(p.masks.back()));
    const auto comps = process_components(layer.ink);
    std::array<double, 3> cov{};
    for (std::size_t ch = 0; ch < 3; ++ch)
      if (comps[ch] > 0) cov[ch] = median_in(channels[ch], p.masks.back());
    p.coverage.push_back(cov);
    // The ideal revealed image is 1 outside the mask and the ink's luminance inside, so its
    // area-downscaled copy is 1 + (luminance − 1) × (the mask's downscaled fill): one resize per layer.
    cv::Mat fill;
    p.masks.back().convertTo(fill, CV_32F, 1.0 / 255.0);
    p.ssim_fill.push_back(resized_to(fill, p.ssim_size));
    p.layers.push_back(std::move(layer));
  }
  return p;
}

Result<Verdict> verify_print(const PreparedPrint& prepared, const std::map<std::string, Light>& light_for_primary,
                             InkModelKind kind, const Thresholds& thresholds) {
  if (auto s = check_lights(prepared.layers, light_for_primary); !s.ok()) return s.error().context("failed to verify print");
  if (auto s = check_thresholds(thresholds); !s.ok()) return s.error().context("failed to verify print");
  const cv::Mat& cmy = prepared.cmy;
  const std::vector<LayerSpec>& layers = prepared.layers;
  const std::vector<cv::Mat>& masks = prepared.masks;
  const std::vector<cv::Mat>& wide_masks = prepared.wide_masks;
  const VerifyOptions& options = prepared.options;

  Verdict verdict;
  verdict.model = std::string(name(kind));
  verdict.thresholds = thresholds;
  std::map<std::string, cv::Mat> by_primary;        // revealed image per primary
  std::map<std::string, cv::Mat> by_primary_small;  // the same at SSIM's size
  for (const auto& [primary, light] : light_for_primary) {
    auto image = reveal(cmy, light, kind, options.model);
    if (!image) return image.error().context("failed to verify print");
    by_primary[primary] = *image;
    by_primary_small[primary] = resized_to(*image, prepared.ssim_size);
    if (options.keep_revealed) verdict.revealed[light.name] = *image;
  }

  std::map<std::string, std::map<std::string, double>> ghosts;  // per primary
  for (const auto& [primary, image] : by_primary) ghosts[primary] = ghosts_under(primary, image, layers, masks, wide_masks);

  std::vector<std::string> failures;
  std::set<std::string> seen;
  const auto add_failure = [&](std::string message) {
    if (seen.insert(message).second) failures.push_back(std::move(message));
  };

  if (!prepared.has_ink) add_failure("the page has no ink: nothing can be revealed");
  for (std::size_t li = 0; li < layers.size(); ++li) {
    const LayerSpec& layer = layers[li];
    const cv::Mat& mask = masks[li];
    // An empty mask would compare equal to an empty dark region (IoU 1): a structure that covers
    // nothing in the view is not revealed.
    const bool covers_nothing = cv::countNonZero(mask) == 0;
    if (covers_nothing) add_failure(fmt::format("{} covers nothing in the view: its mask is empty", layer.name));
    const std::array<double, 3>& cov = prepared.coverage[li];  // typical C, M, Y of the layer's own inks

    struct Row {
      std::string primary;
      const Light* light;
      double ink_luminance, threshold;
      cv::Mat dark;
    };
    std::vector<Row> rows;
    for (const auto& primary : revealing_primaries(layer.ink)) {
      const Light& light = light_for_primary.at(primary);
      const double l_ink = luminance(cov[0], cov[1], cov[2], light, kind, options.model);
      const double t = 0.5 * (1.0 + l_ink);
      cv::Mat dark;
      cv::compare(by_primary[primary], t, dark, cv::CMP_LT);
      rows.push_back({primary, &light, l_ink, t, dark});
    }

    // The layer's rule: dark under every light its ink needs; under real inks a yellow layer must
    // also stay bright under green (color.md §4), which tells it from magenta under a leaky blue.
    cv::Mat region = rows.front().dark.clone();
    std::vector<std::string> light_names;
    for (const auto& row : rows) {
      region &= row.dark;
      light_names.push_back(row.light->name);
    }
    std::string rule = "dark under " + join(light_names, " and ");
    // Ideal block dyes: nothing but yellow absorbs blue, so the blue light alone decides; the
    // extra rule would wrongly drop the parts of a yellow layer that lie behind a magenta one.
    if (layer.ink == Ink::yellow && kind == InkModelKind::ideal) {
      rule += " (ideal dyes: no other ink absorbs blue)";
    } else if (layer.ink == Ink::yellow && light_for_primary.count("green") != 0) {
      const Light& green = light_for_primary.at("green");
      const double bright_t = 0.5 * (luminance(0, 0, cov[2], green, kind, options.model) +
                                     luminance(0, cov[2], 0, green, kind, options.model));
      cv::Mat bright;
      cv::compare(by_primary["green"], bright_t, bright, cv::CMP_GE);
      region &= bright;
      rule += fmt::format(" and bright under {} (L >= {:.3f})", green.name, bright_t);
    } else if (layer.ink == Ink::yellow) {
      rule += " (no green light given: bright-under-green check skipped)";
    }
    // Other layers meant to go dark under one of the same lights (a blue layer under red, beside
    // a cyan one) are dark by design: their pixels, ±1 px, are left out of this layer's comparison.
    cv::Mat dont_care = cv::Mat::zeros(mask.size(), CV_8UC1);
    const auto own = revealing_primaries(layer.ink);
    for (std::size_t oi = 0; oi < layers.size(); ++oi) {
      if (oi == li) continue;
      const auto theirs = revealing_primaries(layers[oi].ink);
      const bool shares = std::any_of(own.begin(), own.end(), [&](const std::string& p) {
        return std::find(theirs.begin(), theirs.end(), p) != theirs.end();
      });
      if (shares) dont_care |= wide_masks[oi];
    }
    dont_care &= ~mask;
    const cv::Mat care = ~dont_care;
    const Overlap rule_overlap = tolerant_overlap(region & care, mask);
    const bool revealed = !covers_nothing && rule_overlap.iou >= thresholds.min_iou;
    if (!revealed && !covers_nothing)
      add_failure(fmt::format("{} not revealed under {}: IoU {:.2f} < {:.2f}", layer.name, join(light_names, " and "),
                              rule_overlap.iou, thresholds.min_iou));

    for (const auto& row : rows) {
      LayerFigures f;
      f.layer = layer.name;
      f.light = row.light->name;
      f.ink = std::string(name(layer.ink));
      f.rule = rule;
      f.coverage = cov[channel_of(row.primary)];
      f.ink_luminance = row.ink_luminance;
      f.threshold = row.threshold;
      f.iou = rule_overlap.iou;
      f.dice = rule_overlap.dice;
      const Overlap single = tolerant_overlap(row.dark & care, mask);
      f.iou_single = single.iou;
      f.dice_single = single.dice;
      cv::Mat expected_small = prepared.ssim_fill[li] * (row.ink_luminance - 1.0) + 1.0;
      f.ssim = ssim255(expected_small, by_primary_small[row.primary]);
      f.leak_by_layer = ghosts[row.primary];
      f.revealed = revealed;
      if (!figures_finite(f)) {
        f.revealed = false;
        add_failure(fmt::format("{} under {}: a figure is not a finite number", layer.name, row.light->name));
      }
      for (const auto& [other, ghost] : f.leak_by_layer) {
        if (ghost > thresholds.max_leak) {
          f.leak_ok = false;
          add_failure(fmt::format("{} leaks under {}: {:.2f} > {:.2f}", other, row.light->name, ghost,
                                  thresholds.max_leak));
        }
      }
      verdict.layers.push_back(std::move(f));
    }
  }
  verdict.failures = std::move(failures);
  verdict.pass = verdict.failures.empty();
  return verdict;
}

Result<Verdict> verify_print(const cv::Mat& cmy, const std::vector<LayerSpec>& layers,
                             const std::map<std::string, Light>& light_for_primary, InkModelKind kind,
                             const Thresholds& thresholds, const VerifyOptions& options) {
  if (auto s = check_lights(layers, light_for_primary); !s.ok()) return s.error().context("failed to verify print");
  auto prepared = prepare_print(cmy, layers, options);
  if (!prepared) return prepared.error();
  return verify_print(*prepared, light_for_primary, kind, thresholds);
}

}  // namespace ae::optics
