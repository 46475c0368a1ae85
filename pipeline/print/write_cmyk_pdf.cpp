// SPDX-License-Identifier: GPL-2.0-or-later
// libharu 2.3.0 does the PDF syntax, Flate and the base-14 fonts. Its errors are recorded by
// HpdfDoc (no longjmp, no exceptions) and each stage checks the record, so libharu failures
// become a Status with context.
#include "pipeline/print/write_cmyk_pdf.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <zlib.h>
#include <opencv2/core.hpp>

#include "pipeline/print/cmyk_pdf_parts.h"
#include "pipeline/print/hpdf_doc.h"
#include "pipeline/print/output_set.h"
#include "pipeline/print/winansi.h"

namespace ae::print {

namespace {

constexpr double kPtPerMm = 72.0 / 25.4;

// Legend strip typography and geometry. Sizes in pt, lengths in mm.
constexpr double kPadMm = 1.5;           // above and below the strip's content
constexpr double kTitlePt = 8.0;
constexpr double kMinTitlePt = 6.0;
constexpr double kEntryPt = 7.0;
constexpr double kMinEntryPt = 5.0;
constexpr double kSwatchMm = 3.2;
constexpr double kRowMm = 4.2;
constexpr double kSwatchTextGapMm = 1.5;
constexpr double kColumnGapMm = 4.0;
constexpr double kEntryShare = 0.62;     // of the strip width, when there is a right block
constexpr double kCaptionPt = 6.0;
constexpr double kSmallPt = 5.5;
constexpr double kMinSmallPt = 4.0;
constexpr double kLeading = 1.2;
constexpr double kMaxBarMm = 60.0;
constexpr double kRulePt = 0.3;
constexpr double kHairlinePt = 0.25;
constexpr double kBarPt = 0.5;
constexpr double kCropOffsetMm = 3.0;    // gap between the trim corner and its marks
constexpr double kCropLengthMm = 6.0;

double mm(double v) { return v * kPtPerMm; }

// Page coordinates. PDF user space has its origin at the bottom-left of the MediaBox in points;
// the page raster has its origin at the top-left of the paper in pixels.
struct Canvas {
  HPDF_Page page = nullptr;
  HPDF_Font regular = nullptr;
  HPDF_Font bold = nullptr;
  double bleed_pt = 0;
  double trim_w_pt = 0;
  double trim_h_pt = 0;
  double pt_per_px = 0;

  [[nodiscard]] double x(int px) const { return bleed_pt + px * pt_per_px; }
  [[nodiscard]] double y(int py) const { return bleed_pt + trim_h_pt - py * pt_per_px; }
};

std::uint8_t to_byte(float v) {
  if (!(v > 0.0F)) return 0;  // also NaN
  if (v >= 1.0F) return 255;
  return static_cast<std::uint8_t>(std::lround(v * 255.0F));
}

double clamp01(float v) { return v > 0.0F ? std::min(1.0, static_cast<double>(v)) : 0.0; }

double text_width(HPDF_Font font, double size, const std::string& text) {
  const HPDF_TextWidth tw =
      HPDF_Font_TextWidth(font, reinterpret_cast<const HPDF_BYTE*>(text.data()), static_cast<HPDF_UINT>(text.size()));
  return tw.width * size / 1000.0;
}

/// The largest size in [min_size, max_size] (0.5 pt steps) at which `text` fits `width`.
std::optional<double> fit_size(HPDF_Font font, const std::string& text, double max_size, double min_size,
                               double width) {
  for (double size = max_size; size >= min_size - 1e-9; size -= 0.5) {
    if (text_width(font, size, text) <= width) return size;
  }
  return std::nullopt;
}

void draw_text(const Canvas& c, HPDF_Font font, double size, double x, double baseline, const std::string& text) {
  HPDF_Page_BeginText(c.page);
  HPDF_Page_SetFontAndSize(c.page, font, static_cast<HPDF_REAL>(size));
  HPDF_Page_TextOut(c.page, static_cast<HPDF_REAL>(x), static_cast<HPDF_REAL>(baseline), text.c_str());
  HPDF_Page_EndText(c.page);
}

// Text and rules are 100 % K: black shows under every light, which suits labels (color.md §4).
void set_black_fill(const Canvas& c) { HPDF_Page_SetCMYKFill(c.page, 0, 0, 0, 1); }
void set_black_stroke(const Canvas& c, double width_pt) {
  HPDF_Page_SetCMYKStroke(c.page, 0, 0, 0, 1);
  HPDF_Page_SetLineWidth(c.page, static_cast<HPDF_REAL>(width_pt));
}

void line(const Canvas& c, double x0, double y0, double x1, double y1) {
  HPDF_Page_MoveTo(c.page, static_cast<HPDF_REAL>(x0), static_cast<HPDF_REAL>(y0));
  HPDF_Page_LineTo(c.page, static_cast<HPDF_REAL>(x1), static_cast<HPDF_REAL>(y1));
}

void rect(const Canvas& c, double x, double y, double w, double h) {
  HPDF_Page_Rectangle(c.page, static_cast<HPDF_REAL>(x), static_cast<HPDF_REAL>(y), static_cast<HPDF_REAL>(w),
                      static_cast<HPDF_REAL>(h));
}

/// Greedy word wrap; a word longer than the line is broken between characters.
std::vector<std::string> wrap(HPDF_Font font, double size, double width, const std::string& text) {
  std::vector<std::string> lines;
  std::string current;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find(' ', pos);
    if (end == std::string::npos) end = text.size();
    std::string word = text.substr(pos, end - pos);
    pos = end + 1;
    if (word.empty()) continue;
    std::string candidate = current.empty() ? word : current + " " + word;
    if (text_width(font, size, candidate) <= width) {
      current = std::move(candidate);
      continue;
    }
    if (!current.empty()) lines.push_back(std::move(current));
    current = std::move(word);
    while (current.size() > 1 && text_width(font, size, current) > width) {
      std::size_t n = current.size() - 1;
      while (n > 1 && text_width(font, size, current.substr(0, n)) > width) --n;
      lines.push_back(current.substr(0, n));
      current.erase(0, n);
    }
  }
  if (!current.empty()) lines.push_back(std::move(current));
  return lines;
}

// Subdivisions of a 1-2-5 scale bar: 100 mm -> 5 x 20 mm, 20 mm -> 4 x 5 mm, 50 mm -> 5 x 10 mm.
int bar_parts(double model_mm) {
  const double mantissa = model_mm / std::pow(10.0, std::floor(std::log10(model_mm) + 1e-9));
  return std::lround(mantissa) == 2 ? 4 : 5;
}

/// Draws the scale bar at the top of the right block; returns the height used (pt).
Result<double> draw_scale_bar(const Canvas& c, const ScaleBar& bar, double x, double top, double width) {
  const std::string caption = to_winansi(bar.label + " on the model, " + bar.scale);
  const auto size = fit_size(c.regular, caption, kCaptionPt, kMinSmallPt, width);
  if (!size) return fail(fmt::format("the scale caption \"{}\" does not fit in {:.0f} mm", caption, width / kPtPerMm));
  set_black_fill(c);
  draw_text(c, c.regular, *size, x, top - *size * 0.8, caption);
  const double line_y = top - *size * 1.25 - mm(0.3);
  const double length = mm(bar.page_mm);
  const int parts = bar_parts(bar.model_mm);
  set_black_stroke(c, kBarPt);
  line(c, x, line_y, x + length, line_y);
  for (int k = 0; k <= parts; ++k) {
    const double tx = x + length * k / parts;
    const double tick = (k == 0 || k == parts) ? mm(1.6) : mm(0.9);
    line(c, tx, line_y, tx, line_y - tick);
  }
  HPDF_Page_Stroke(c.page);
  return top - (line_y - mm(1.6) - mm(1.2));
}

Status draw_entries(const Canvas& c, const std::vector<LegendEntry>& entries, double x0, double top, double bottom,
                    double width) {
  const double swatch = mm(kSwatchMm);
  const double pitch = mm(kRowMm);
  const double room = top - bottom;
  const int rows = room >= swatch ? static_cast<int>(std::floor((room - swatch) / pitch + 1e-9)) + 1 : 0;
  if (rows <= 0)
    return fail(fmt::format("{} entries need at least {:.1f} mm of strip below the title, there is {:.1f} mm",
                            entries.size(), kSwatchMm, room / kPtPerMm));
  const int n = static_cast<int>(entries.size());
  const int columns = (n + rows - 1) / rows;
  const double column_w = width / columns;
  for (int i = 0; i < n; ++i) {
    const LegendEntry& e = entries[static_cast<std::size_t>(i)];
    const int column = i / rows;
    const double sx = x0 + column * column_w;
    const double sy_top = top - (i % rows) * pitch;
    // The swatch is pure process ink, K = 0, so it reveals exactly like the structure does.
    HPDF_Page_SetCMYKFill(c.page, static_cast<HPDF_REAL>(clamp01(e.swatch_cmy[0])),
                          static_cast<HPDF_REAL>(clamp01(e.swatch_cmy[1])),
                          static_cast<HPDF_REAL>(clamp01(e.swatch_cmy[2])), 0);
    rect(c, sx, sy_top - swatch, swatch, swatch);
    HPDF_Page_Fill(c.page);
    // A K outline keeps the swatch findable under the light that makes its ink vanish.
    set_black_stroke(c, kHairlinePt);
    rect(c, sx, sy_top - swatch, swatch, swatch);
    HPDF_Page_Stroke(c.page);

    const std::string label = to_winansi(entry_label(e));
    const double tx = sx + swatch + mm(kSwatchTextGapMm);
    const double room_w = column_w - swatch - mm(kSwatchTextGapMm) - mm(kColumnGapMm) / 2;
    const auto size = fit_size(c.regular, label, kEntryPt, kMinEntryPt, room_w);
    if (!size)
      return fail(fmt::format("entry \"{}\" does not fit in {:.0f} mm ({} column(s)); shorten it or raise "
                              "legend_height_mm",
                              entry_label(e), room_w / kPtPerMm, columns));
    set_black_fill(c);
    draw_text(c, c.regular, *size, tx, sy_top - swatch / 2 - *size * 0.35, label);
  }
  return ok();
}

Status draw_small_type(const Canvas& c, const Legend& legend, double x, double top, double bottom, double width) {
  std::vector<std::string> paragraphs;
  for (const std::string& note : legend.notes) paragraphs.push_back(to_winansi("\u2022 " + note));
  if (!legend.attribution.empty()) paragraphs.push_back(to_winansi(legend.attribution));
  std::size_t needed = 0;
  for (double size = kSmallPt; size >= kMinSmallPt - 1e-9; size -= 0.5) {
    std::vector<std::string> lines;
    for (const std::string& p : paragraphs) {
      auto wrapped = wrap(c.regular, size, width, p);
      lines.insert(lines.end(), wrapped.begin(), wrapped.end());
    }
    needed = lines.size();
    if (static_cast<double>(lines.size()) * size * kLeading > top - bottom) continue;
    set_black_fill(c);
    for (std::size_t i = 0; i < lines.size(); ++i)
      draw_text(c, c.regular, size, x, top - size * 0.8 - static_cast<double>(i) * size * kLeading, lines[i]);
    return ok();
  }
  return fail(fmt::format("the notes and attribution need {} lines at {} pt, the strip has room for {:.1f} mm; "
                          "shorten them or raise legend_height_mm",
                          needed, kMinSmallPt, (top - bottom) / kPtPerMm));
}

Status draw_legend(const Canvas& c, const cv::Rect& area, const Legend& legend) {
  const double scale = legend.mm_per_pixel_of_model;
  const bool has_bar = std::isfinite(scale) && scale > 0;
  const bool has_small = !legend.attribution.empty() || !legend.notes.empty();
  if (legend.entries.empty() && legend.title.empty() && !has_bar && !has_small) return ok();
  if (area.width <= 0 || area.height <= 0) return fail("the page has no legend strip (legend_height_mm is 0)");

  const double x0 = c.x(area.x);
  const double top = c.y(area.y);
  const double w = area.width * c.pt_per_px;
  const double h = area.height * c.pt_per_px;

  // Knock out the strip (no ink) so the legend reads on white even if the artwork spills into it.
  HPDF_Page_SetCMYKFill(c.page, 0, 0, 0, 0);
  rect(c, x0, top - h, w, h);
  HPDF_Page_Fill(c.page);
  set_black_stroke(c, kRulePt);
  line(c, x0, top, x0 + w, top);
  HPDF_Page_Stroke(c.page);

  double cursor = top - mm(kPadMm);
  const double bottom = top - h + mm(kPadMm);
  if (!legend.title.empty()) {
    const std::string title = to_winansi(legend.title);
    const auto size = fit_size(c.bold, title, kTitlePt, kMinTitlePt, w);
    if (!size) return fail(fmt::format("the title \"{}\" does not fit in {:.0f} mm", legend.title, w / kPtPerMm));
    set_black_fill(c);
    draw_text(c, c.bold, *size, x0, cursor - *size * 0.8, title);
    cursor -= *size * 1.3;
  }

  const bool has_right = has_bar || has_small;
  const double entries_w = legend.entries.empty() ? 0.0 : (has_right ? w * kEntryShare : w);
  const double right_x = legend.entries.empty() ? x0 : x0 + entries_w + mm(kColumnGapMm);
  const double right_w = x0 + w - right_x;
  if (!legend.entries.empty()) AE_TRY(draw_entries(c, legend.entries, x0, cursor, bottom, entries_w), "failed to place the entries");

  double right_top = cursor;
  if (has_bar) {
    if (auto bar = choose_scale_bar(scale, std::min(right_w / kPtPerMm, kMaxBarMm))) {
      auto used = draw_scale_bar(c, *bar, right_x, right_top, right_w);
      if (!used.ok()) return used.error();
      right_top -= *used;
    }
  }
  if (has_small) AE_TRY(draw_small_type(c, legend, right_x, right_top, bottom, right_w), "failed to place the notes");
  return ok();
}

// K hairlines in the bleed band, on the trim lines extended, clear of the trim corner.
void draw_crop_marks(const Canvas& c) {
  const double offset = mm(kCropOffsetMm);
  const double length = std::min(mm(kCropLengthMm), c.bleed_pt - offset - mm(0.5));
  if (length <= 0) return;
  set_black_stroke(c, kHairlinePt);
  for (const double x : {c.bleed_pt, c.bleed_pt + c.trim_w_pt}) {
    const double dx = x == c.bleed_pt ? -1.0 : 1.0;
    for (const double y : {c.bleed_pt, c.bleed_pt + c.trim_h_pt}) {
      const double dy = y == c.bleed_pt ? -1.0 : 1.0;
      line(c, x + dx * offset, y, x + dx * (offset + length), y);
      line(c, x, y + dy * offset, x, y + dy * (offset + length));
    }
  }
  HPDF_Page_Stroke(c.page);
}

// TrimBox/BleedBox: libharu 2.3.0 has no setter (2.4 adds HPDF_Page_SetBoxes), so add the
// entries to the page dictionary through its object API.
void set_box(HPDF_Page page, const char* key, double left, double bottom, double right, double top) {
  const HPDF_Box box{static_cast<HPDF_REAL>(left), static_cast<HPDF_REAL>(bottom), static_cast<HPDF_REAL>(right),
                     static_cast<HPDF_REAL>(top)};
  HPDF_Array array = HPDF_Box_Array_New(page->mmgr, box);
  if (array != nullptr) HPDF_Dict_Add(page, key, array);
}

Status check_inputs(const cv::Mat& cmy, const PageLayout& layout, const PageSpec& spec) {
  if (cmy.type() != CV_32FC3)
    return fail(fmt::format("the image must be CV_32FC3 (C, M, Y), got type {}", cmy.type()));
  if (cmy.cols != layout.width_px || cmy.rows != layout.height_px)
    return fail(fmt::format("the image is {} x {} px, the page is {} x {} px", cmy.cols, cmy.rows, layout.width_px,
                            layout.height_px));
  auto expected = layout_page(spec);
  if (!expected.ok()) return expected.error();
  if (expected->width_px != layout.width_px || expected->height_px != layout.height_px ||
      expected->bleed_mm != layout.bleed_mm)
    return fail(fmt::format("the layout ({} x {} px, bleed {} mm) does not come from this page spec ({} x {} px, "
                            "bleed {} mm at {} dpi)",
                            layout.width_px, layout.height_px, layout.bleed_mm, expected->width_px,
                            expected->height_px, expected->bleed_mm, spec.dpi));
  return ok();
}

// zlib level of the page image. libharu deflates at the default level (6): 0.27 s for an A4 page at
// 300 dpi. Level 3 takes 0.12 s for a stream about a third larger (1.6 MB instead of 1.2 MB).
constexpr int kImageDeflateLevel = 3;

/// The page as DeviceCMYK bytes (K = 0 everywhere: black would show under every light, color.md
/// §4), deflated as a zlib stream. Rows are converted as they are compressed, so the 35 MB of raw
/// bytes of an A4 page never exist at once.
Result<std::string> deflated_cmyk(const cv::Mat& cmy) {
  z_stream z{};
  if (deflateInit(&z, kImageDeflateLevel) != Z_OK) return fail("failed to start deflating the image: out of memory");
  std::vector<Bytef> row(static_cast<std::size_t>(cmy.cols) * 4);
  std::string out;
  out.reserve(static_cast<std::size_t>(cmy.cols) * static_cast<std::size_t>(cmy.rows) / 16 + 4096);
  std::vector<Bytef> chunk(std::size_t{1} << 16);
  int status = Z_OK;
  for (int r = 0; r <= cmy.rows && status == Z_OK; ++r) {
    const bool last = r == cmy.rows;
    if (!last) {
      const auto* in = cmy.ptr<cv::Vec3f>(r);
      for (int col = 0; col < cmy.cols; ++col) {
        Bytef* p = row.data() + 4 * static_cast<std::size_t>(col);
        p[0] = to_byte(in[col][0]), p[1] = to_byte(in[col][1]), p[2] = to_byte(in[col][2]), p[3] = 0;
      }
      z.next_in = row.data();
      z.avail_in = static_cast<uInt>(row.size());
    }
    do {
      z.next_out = chunk.data();
      z.avail_out = static_cast<uInt>(chunk.size());
      status = deflate(&z, last ? Z_FINISH : Z_NO_FLUSH);
      out.append(reinterpret_cast<const char*>(chunk.data()), chunk.size() - z.avail_out);
    } while (status == Z_OK && (z.avail_out == 0 || (last && status != Z_STREAM_END)));
  }
  deflateEnd(&z);
  if (status != Z_STREAM_END) return fail(fmt::format("failed to deflate the image: zlib error {}", status));
  return out;
}

// Writes the /Filter entry of a stream that holds deflated bytes libharu must not deflate again.
HPDF_STATUS write_flate_filter(HPDF_Dict, HPDF_Stream stream) {
  return HPDF_Stream_WriteStr(stream, "/Filter [ /FlateDecode ]\012");
}

}  // namespace

/// The page's image as an XObject of `doc`, its stream deflated here. libharu 2.3.0 offers no
/// level and no way to hand it compressed data: an image made from raw bytes is deflated at
/// write time, and a stream marked unfiltered loses any /Filter entry. So a 1 x 1 raw image is
/// made, its size and stream replaced, its stream marked unfiltered, and the /Filter entry written
/// by the dictionary's write hook (libharu's own, called just before the dictionary closes).
Result<HPDF_Image> add_cmyk_image(const HpdfDoc& doc, const cv::Mat& cmy) {
  auto deflated = deflated_cmyk(cmy);
  if (!deflated) return deflated.error();
  const HPDF_BYTE placeholder[4] = {0, 0, 0, 0};
  HPDF_Image image = HPDF_LoadRawImageFromMem(doc.get(), placeholder, 1, 1, HPDF_CS_DEVICE_CMYK, 8);
  if (Status made = doc.check("make the image object"); !made.ok()) return made.error();
  if (image == nullptr || image->stream == nullptr)
    return fail("failed to make the image object: libharu made no stream");
  HPDF_MemStream_FreeData(image->stream);
  HPDF_Stream_Write(image->stream, reinterpret_cast<const HPDF_BYTE*>(deflated->data()),
                    static_cast<HPDF_UINT>(deflated->size()));
  HPDF_Dict_AddNumber(image, "Width", static_cast<HPDF_INT32>(cmy.cols));
  HPDF_Dict_AddNumber(image, "Height", static_cast<HPDF_INT32>(cmy.rows));
  if (Status stored = doc.check("store the deflated image"); !stored.ok()) return stored.error();
  if (image->stream->size != deflated->size())
    return fail(fmt::format("failed to store the deflated image: libharu holds {} of its {} bytes", image->stream->size,
                            deflated->size()));
  image->filter = HPDF_STREAM_FILTER_NONE;
  image->write_fn = write_flate_filter;
  return image;
}

namespace {

// A new page of `doc` with the layout's geometry (fonts not loaded yet).
Canvas page_canvas(const HpdfDoc& doc, const PageLayout& layout, const PageSpec& spec) {
  Canvas c;
  c.bleed_pt = mm(layout.bleed_mm);
  c.trim_w_pt = mm(layout.width_mm);
  c.trim_h_pt = mm(layout.height_mm);
  c.pt_per_px = 72.0 / spec.dpi;
  c.page = HPDF_AddPage(doc.get());
  return c;
}

}  // namespace

Result<std::string> read_document(const HpdfDoc& doc) {
  HPDF_SaveToStream(doc.get());
  AE_TRY(doc.check("serialise the document"), "failed to render pdf");
  const HPDF_UINT32 size = HPDF_GetStreamSize(doc.get());
  HPDF_ResetStream(doc.get());
  std::string bytes(size, '\0');
  std::size_t done = 0;
  while (done < bytes.size()) {
    HPDF_UINT32 n = static_cast<HPDF_UINT32>(bytes.size() - done);
    const HPDF_STATUS st = HPDF_ReadFromStream(doc.get(), reinterpret_cast<HPDF_BYTE*>(bytes.data() + done), &n);
    done += n;
    if (st != HPDF_OK || n == 0) break;
  }
  if (done != bytes.size())
    return fail(fmt::format("failed to render pdf: read {} of {} bytes from libharu", done, bytes.size()));
  return bytes;
}

Result<std::string> render_cmyk_pdf(const cv::Mat& cmy, const PageLayout& layout, const PageSpec& spec,
                                    const Legend& legend) {
  AE_TRY(check_inputs(cmy, layout, spec), "failed to render pdf");

  HpdfDoc doc;
  AE_TRY(doc.check("create the document"), "failed to render pdf");
  HPDF_SetCompressionMode(doc.get(), HPDF_COMP_ALL);
  // Fixed metadata and no dates or IDs (libharu writes an /ID only when encrypting): the same
  // input gives the same bytes.
  HPDF_SetInfoAttr(doc.get(), HPDF_INFO_PRODUCER, kPdfProducer);
  HPDF_SetInfoAttr(doc.get(), HPDF_INFO_CREATOR, kPdfProducer);
  if (!legend.title.empty()) HPDF_SetInfoAttr(doc.get(), HPDF_INFO_TITLE, to_winansi(legend.title).c_str());

  Canvas c = page_canvas(doc, layout, spec);
  AE_TRY(doc.check("add a page"), "failed to render pdf");
  HPDF_Page_SetWidth(c.page, static_cast<HPDF_REAL>(c.trim_w_pt + 2 * c.bleed_pt));
  HPDF_Page_SetHeight(c.page, static_cast<HPDF_REAL>(c.trim_h_pt + 2 * c.bleed_pt));
  const double trim_right = c.bleed_pt + c.trim_w_pt;
  const double trim_top = c.bleed_pt + c.trim_h_pt;
  set_box(c.page, "TrimBox", c.bleed_pt, c.bleed_pt, trim_right, trim_top);
  set_box(c.page, "BleedBox", c.bleed_pt, c.bleed_pt, trim_right, trim_top);
  AE_TRY(doc.check(fmt::format("set the page size {:.1f} x {:.1f} mm", layout.width_mm, layout.height_mm)),
         "failed to render pdf");

  {
    auto image = add_cmyk_image(doc, cmy);
    if (!image)
      return image.error().context(
          fmt::format("failed to render pdf: failed to add the {} x {} px cmyk image", cmy.cols, cmy.rows));
    // Exactly dpi: the image may end a fraction of a point short of the paper's right and
    // bottom edges (pixel rounding), which is bare paper either way.
    const double w = cmy.cols * c.pt_per_px;
    const double h = cmy.rows * c.pt_per_px;
    HPDF_Page_DrawImage(c.page, *image, static_cast<HPDF_REAL>(c.bleed_pt), static_cast<HPDF_REAL>(trim_top - h),
                        static_cast<HPDF_REAL>(w), static_cast<HPDF_REAL>(h));
    AE_TRY(doc.check("draw the image"), "failed to render pdf");
  }

  c.regular = HPDF_GetFont(doc.get(), "Helvetica", "WinAnsiEncoding");
  c.bold = HPDF_GetFont(doc.get(), "Helvetica-Bold", "WinAnsiEncoding");
  AE_TRY(doc.check("load the legend fonts"), "failed to render pdf");
  AE_TRY(draw_legend(c, layout.legend_area_px, legend), "failed to render pdf: failed to draw the legend");
  AE_TRY(doc.check("draw the legend"), "failed to render pdf");
  if (spec.crop_marks) {
    draw_crop_marks(c);
    AE_TRY(doc.check("draw the crop marks"), "failed to render pdf");
  }
  return read_document(doc);
}

Status check_legend_fits(const PageLayout& layout, const PageSpec& spec, const Legend& legend) {
  HpdfDoc doc;
  AE_TRY(doc.check("create the document"), "failed to check the legend");
  Canvas c = page_canvas(doc, layout, spec);
  c.regular = HPDF_GetFont(doc.get(), "Helvetica", "WinAnsiEncoding");
  c.bold = HPDF_GetFont(doc.get(), "Helvetica-Bold", "WinAnsiEncoding");
  AE_TRY(doc.check("load the legend fonts"), "failed to check the legend");
  if (Status drawn = draw_legend(c, layout.legend_area_px, legend); !drawn.ok())
    return fail(ErrorKind::invalid_input, drawn.error().context("the legend does not fit").message());
  return ok();
}

Status write_cmyk_pdf(const std::filesystem::path& file, const cv::Mat& cmy, const PageLayout& layout,
                      const PageSpec& spec, const Legend& legend) {
  auto bytes = render_cmyk_pdf(cmy, layout, spec, legend);
  if (!bytes.ok()) return bytes.error().context("failed to write " + file.string());
  return write_file_atomically(file, *bytes);
}

}  // namespace ae::print
