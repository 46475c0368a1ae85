// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/print/page.h"

#include <cctype>
#include <cmath>
#include <string>
#include <utility>

#include <fmt/format.h>

namespace ae::print {

namespace {

constexpr double kMmPerInch = 25.4;

struct PaperMm {
  double width;
  double height;
};

// ISO 216 and ANSI letter, portrait.
PaperMm paper_mm(PaperSize size) {
  switch (size) {
    case PaperSize::a4: return {210.0, 297.0};
    case PaperSize::a3: return {297.0, 420.0};
    case PaperSize::letter: return {215.9, 279.4};
  }
  return {210.0, 297.0};
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

}  // namespace

std::optional<PaperSize> parse_paper_size(std::string_view text) {
  for (PaperSize size : {PaperSize::a4, PaperSize::a3, PaperSize::letter}) {
    if (iequals(text, paper_size_name(size))) return size;
  }
  return std::nullopt;
}

std::string_view paper_size_name(PaperSize size) {
  switch (size) {
    case PaperSize::a4: return "a4";
    case PaperSize::a3: return "a3";
    case PaperSize::letter: return "letter";
  }
  return "a4";
}

int mm_to_px(double mm, int dpi) { return static_cast<int>(std::lround(mm / kMmPerInch * dpi)); }

Result<PageLayout> layout_page(const PageSpec& spec) {
  if (spec.dpi < 72 || spec.dpi > 1200)
    return fail(fmt::format("failed to lay out page: dpi {} is outside 72..1200", spec.dpi));
  if (!std::isfinite(spec.margin_mm) || spec.margin_mm < 0)
    return fail(fmt::format("failed to lay out page: margin {} mm is not a length", spec.margin_mm));
  if (!std::isfinite(spec.legend_height_mm) || spec.legend_height_mm < 0)
    return fail(fmt::format("failed to lay out page: legend height {} mm is not a length", spec.legend_height_mm));

  PaperMm paper = paper_mm(spec.size);
  if (spec.orientation == Orientation::landscape) std::swap(paper.width, paper.height);

  const double image_w_mm = paper.width - 2 * spec.margin_mm;
  const double image_h_mm = paper.height - 2 * spec.margin_mm - spec.legend_height_mm;
  if (image_w_mm < kMinImageAreaMm || image_h_mm < kMinImageAreaMm)
    return fail(fmt::format(
        "failed to lay out page: {} x {} mm paper with {} mm margins and a {} mm legend leaves {:.1f} x {:.1f} mm "
        "for the image (need at least {} mm each way)",
        paper.width, paper.height, spec.margin_mm, spec.legend_height_mm, image_w_mm, image_h_mm, kMinImageAreaMm));

  PageLayout layout;
  layout.width_mm = paper.width;
  layout.height_mm = paper.height;
  layout.width_px = mm_to_px(paper.width, spec.dpi);
  layout.height_px = mm_to_px(paper.height, spec.dpi);
  layout.bleed_mm = spec.crop_marks ? kCropMarkBleedMm : 0.0;

  // Round the edges, not the sizes, so the rectangles tile the page without gaps or overlap.
  const int left = mm_to_px(spec.margin_mm, spec.dpi);
  const int right = layout.width_px - left;
  const int top = left;
  const int bottom = layout.height_px - mm_to_px(spec.margin_mm, spec.dpi);
  const int legend_top = layout.height_px - mm_to_px(spec.margin_mm + spec.legend_height_mm, spec.dpi);
  layout.image_area_px = cv::Rect(left, top, right - left, legend_top - top);
  layout.legend_area_px = cv::Rect(left, legend_top, right - left, bottom - legend_top);
  return layout;
}

}  // namespace ae::print
