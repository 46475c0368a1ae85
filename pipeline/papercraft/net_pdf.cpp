// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/net_pdf.h"

#include <hpdf.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "pipeline/papercraft/net_drawing.h"
#include "pipeline/papercraft/net_svg.h"
#include "pipeline/print/cmyk_pdf_parts.h"
#include "pipeline/print/hpdf_doc.h"
#include "pipeline/print/winansi.h"
#include "pipeline/print/write_cmyk_pdf.h"

namespace ae::papercraft {
namespace {

constexpr double kPtPerMm = 72.0 / 25.4;
constexpr double kCutPt = 0.3 * kPtPerMm;
constexpr double kFoldPt = 0.2 * kPtPerMm;
// libharu 2.3 takes whole points: about 2 mm dash, 1 mm gap; dash-dot 2 / 0.7 / 0.35 / 0.7 mm.
constexpr std::array<HPDF_UINT16, 2> kMountainDash{6, 3};
constexpr std::array<HPDF_UINT16, 4> kValleyDash{6, 2, 1, 2};
constexpr double kNotePt = 7.0;
constexpr double kScaleBarMm = 50.0;

struct Canvas {
  HPDF_Page page = nullptr;
  HPDF_Font regular = nullptr;
  HPDF_Font bold = nullptr;
  double height_pt = 0;
  [[nodiscard]] HPDF_REAL x(double mm) const { return static_cast<HPDF_REAL>(mm * kPtPerMm); }
  [[nodiscard]] HPDF_REAL y(double mm) const { return static_cast<HPDF_REAL>(height_pt - mm * kPtPerMm); }
};

enum class Style { cut, mountain, valley, hairline };

void set_style(const Canvas& c, Style style) {
  HPDF_Page_SetCMYKStroke(c.page, 0, 0, 0, 1);
  HPDF_Page_SetLineCap(c.page, HPDF_ROUND_END);
  switch (style) {
    case Style::cut:
      HPDF_Page_SetLineWidth(c.page, static_cast<HPDF_REAL>(kCutPt));
      HPDF_Page_SetDash(c.page, nullptr, 0, 0);
      break;
    case Style::mountain:
      HPDF_Page_SetLineWidth(c.page, static_cast<HPDF_REAL>(kFoldPt));
      HPDF_Page_SetDash(c.page, kMountainDash.data(), kMountainDash.size(), 0);
      break;
    case Style::valley:
      HPDF_Page_SetLineWidth(c.page, static_cast<HPDF_REAL>(kFoldPt));
      HPDF_Page_SetDash(c.page, kValleyDash.data(), kValleyDash.size(), 0);
      break;
    case Style::hairline:
      HPDF_Page_SetLineWidth(c.page, 0.5F);
      HPDF_Page_SetDash(c.page, nullptr, 0, 0);
      break;
  }
}

void stroke_segments(const Canvas& c, const std::vector<Segment>& segments, Style style) {
  if (segments.empty()) return;
  set_style(c, style);
  for (const Segment& s : segments) {
    HPDF_Page_MoveTo(c.page, c.x(s.a[0]), c.y(s.a[1]));
    HPDF_Page_LineTo(c.page, c.x(s.b[0]), c.y(s.b[1]));
  }
  HPDF_Page_Stroke(c.page);
}

double text_width(HPDF_Font font, double size_pt, const std::string& text) {
  const HPDF_TextWidth tw =
      HPDF_Font_TextWidth(font, reinterpret_cast<const HPDF_BYTE*>(text.data()), static_cast<HPDF_UINT>(text.size()));
  return tw.width * size_pt / 1000.0;
}

/// Text with its left end at x and its baseline at `baseline` (pt).
void text_at(const Canvas& c, HPDF_Font font, double size_pt, double x, double baseline, const std::string& text) {
  HPDF_Page_SetCMYKFill(c.page, 0, 0, 0, 1);
  HPDF_Page_BeginText(c.page);
  HPDF_Page_SetFontAndSize(c.page, font, static_cast<HPDF_REAL>(size_pt));
  HPDF_Page_TextOut(c.page, static_cast<HPDF_REAL>(x), static_cast<HPDF_REAL>(baseline),
                    print::to_winansi(text).c_str());
  HPDF_Page_EndText(c.page);
}

/// A label centred on `at` (page mm), `size_mm` tall (cap height about 0.7 of the size).
void centred_label(const Canvas& c, HPDF_Font font, const TextMark& m) {
  const double size_pt = m.size_mm * kPtPerMm;
  const double w = text_width(font, size_pt, m.text);
  text_at(c, font, size_pt, c.x(m.at[0]) - w / 2, c.y(m.at[1]) - 0.35 * size_pt, m.text);
}

// The margins: what to do (page 1), the key to the lines, the page number, a scale bar to check
// that the printer did not scale the page.
void draw_margins(const Canvas& c, const Net& net, int page) {
  const double w = net.sheet.width_mm, h = net.sheet.height_mm;
  const double m = std::max(net.sheet.margin_mm, 3.0);
  const double left = std::max(net.sheet.margin_mm, 3.0);
  const double top_base = c.y(m * 0.5) - kNotePt * 0.35;
  const std::string hint =
      page == 1 ? "Start with piece P1, then P2, P3, ...: cut along the solid lines, fold, glue each tab under the "
                  "edge with its number."
                : fmt::format("Page {} of {}: glue each tab under the edge with its number.", page, net.pages);
  text_at(c, c.regular, kNotePt, c.x(left), top_base, hint);

  // Bottom band: scale bar left, line key right.
  const double bar_mm = std::min(kScaleBarMm, (w - 2 * left) / 3);
  const double bar_y = h - m * 0.5;
  set_style(c, Style::hairline);
  HPDF_Page_MoveTo(c.page, c.x(left), c.y(bar_y));
  HPDF_Page_LineTo(c.page, c.x(left + bar_mm), c.y(bar_y));
  for (int k = 0; k <= 5; ++k) {
    const double tx = left + bar_mm * k / 5;
    HPDF_Page_MoveTo(c.page, c.x(tx), c.y(bar_y));
    HPDF_Page_LineTo(c.page, c.x(tx), c.y(bar_y - (k == 0 || k == 5 ? 1.5 : 0.8)));
  }
  HPDF_Page_Stroke(c.page);
  text_at(c, c.regular, kNotePt, c.x(left + bar_mm) + 4, c.y(bar_y) - kNotePt * 0.3,
          fmt::format("{:g} mm: print at 100 %, no fit to page", bar_mm));

  struct KeyItem {
    Style style;
    const char* name;
  };
  const std::array<KeyItem, 3> key{{{Style::cut, "cut"}, {Style::mountain, "mountain"}, {Style::valley, "valley"}}};
  const std::string page_text = fmt::format("page {} of {}", page, net.pages);
  double x = c.x(w - left) - text_width(c.regular, kNotePt, page_text);
  text_at(c, c.regular, kNotePt, x, c.y(bar_y) - kNotePt * 0.3, page_text);
  for (auto it = key.rbegin(); it != key.rend(); ++it) {
    x -= 6 + text_width(c.regular, kNotePt, it->name);
    text_at(c, c.regular, kNotePt, x, c.y(bar_y) - kNotePt * 0.3, it->name);
    x -= 2 + 8 * kPtPerMm;
    stroke_segments(c, {Segment{{x / kPtPerMm, bar_y}, {x / kPtPerMm + 8, bar_y}}}, it->style);
  }
}

}  // namespace

Result<std::string> net_pdf_bytes(const Net& net, const NetTextures* textures) {
  if (net.pages < 1) return fail("the net has no pages (pack it first)");
  print::HpdfDoc doc;
  AE_TRY(doc.check("create the document"), "failed to render net pdf");
  HPDF_SetCompressionMode(doc.get(), HPDF_COMP_ALL);
  HPDF_SetInfoAttr(doc.get(), HPDF_INFO_PRODUCER, print::kPdfProducer);
  HPDF_SetInfoAttr(doc.get(), HPDF_INFO_CREATOR, print::kPdfProducer);
  HPDF_SetInfoAttr(doc.get(), HPDF_INFO_TITLE, "papercraft net");
  Canvas c;
  c.regular = HPDF_GetFont(doc.get(), "Helvetica", "WinAnsiEncoding");
  c.bold = HPDF_GetFont(doc.get(), "Helvetica-Bold", "WinAnsiEncoding");
  AE_TRY(doc.check("load the fonts"), "failed to render net pdf");
  c.height_pt = net.sheet.height_mm * kPtPerMm;
  for (int page = 1; page <= net.pages; ++page) {
    auto drawing = draw_page(net, page);
    if (!drawing) return drawing.error().context(fmt::format("failed to draw page {}", page));
    auto texture = page_texture(net, page, textures);
    if (!texture) return texture.error();
    c.page = HPDF_AddPage(doc.get());
    HPDF_Page_SetWidth(c.page, static_cast<HPDF_REAL>(net.sheet.width_mm * kPtPerMm));
    HPDF_Page_SetHeight(c.page, static_cast<HPDF_REAL>(c.height_pt));
    AE_TRY(doc.check(fmt::format("add page {} ({:g} x {:g} mm)", page, net.sheet.width_mm, net.sheet.height_mm)),
           "failed to render net pdf");
    if (!texture->empty()) {
      auto image = print::add_cmyk_image(doc, *texture);
      if (!image) return image.error().context(fmt::format("failed to add the texture of page {}", page));
      const double w = texture->cols * 72.0 / textures->dpi, h = texture->rows * 72.0 / textures->dpi;
      HPDF_Page_DrawImage(c.page, *image, 0, static_cast<HPDF_REAL>(c.height_pt - h), static_cast<HPDF_REAL>(w),
                          static_cast<HPDF_REAL>(h));
    }
    stroke_segments(c, drawing->mountain, Style::mountain);
    stroke_segments(c, drawing->valley, Style::valley);
    stroke_segments(c, drawing->cut, Style::cut);
    for (const TextMark& m : drawing->edge_labels) centred_label(c, c.regular, m);
    for (const TextMark& m : drawing->piece_numbers) {
      set_style(c, Style::hairline);
      HPDF_Page_Circle(c.page, c.x(m.at[0]), c.y(m.at[1]), static_cast<HPDF_REAL>(piece_circle_radius(m) * kPtPerMm));
      HPDF_Page_Stroke(c.page);
      centred_label(c, c.bold, m);
    }
    draw_margins(c, net, page);
    AE_TRY(doc.check(fmt::format("draw page {}", page)), "failed to render net pdf");
  }
  return print::read_document(doc);
}

}  // namespace ae::papercraft
