// SPDX-License-Identifier: GPL-2.0-or-later
// Page layout numbers, legend wording and the WinAnsi text conversion (all pure functions).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pipeline/print/legend.h"
#include "pipeline/print/page.h"
#include "pipeline/print/winansi.h"

namespace ae::print {
namespace {

PageLayout layout_of(PageSpec spec) {
  auto layout = layout_page(spec);
  EXPECT_TRUE(layout.ok()) << (layout.ok() ? "" : layout.error().message());
  return layout.ok() ? *layout : PageLayout{};
}

TEST(PrintPage, ParsesPaperSizesCaseInsensitively) {
  EXPECT_EQ(parse_paper_size("A4"), PaperSize::a4);
  EXPECT_EQ(parse_paper_size("a4"), PaperSize::a4);
  EXPECT_EQ(parse_paper_size("A3"), PaperSize::a3);
  EXPECT_EQ(parse_paper_size("Letter"), PaperSize::letter);
  EXPECT_EQ(parse_paper_size("LETTER"), PaperSize::letter);
  EXPECT_EQ(parse_paper_size("a5"), std::nullopt);
  EXPECT_EQ(parse_paper_size(""), std::nullopt);
  EXPECT_EQ(parse_paper_size("a4 "), std::nullopt);
  EXPECT_EQ(paper_size_name(PaperSize::letter), "letter");
}

TEST(PrintPage, A4At300DpiIs2480By3508) {
  const PageLayout l = layout_of({});
  EXPECT_DOUBLE_EQ(l.width_mm, 210.0);
  EXPECT_DOUBLE_EQ(l.height_mm, 297.0);
  EXPECT_EQ(l.width_px, 2480);   // 210 / 25.4 * 300 = 2480.3
  EXPECT_EQ(l.height_px, 3508);  // 297 / 25.4 * 300 = 3507.9
  EXPECT_DOUBLE_EQ(l.bleed_mm, 0.0);
  // 10 mm margin = 118.1 px; legend 22 mm = 259.8 px above the bottom margin.
  EXPECT_EQ(l.image_area_px, cv::Rect(118, 118, 2480 - 2 * 118, 3130 - 118));
  EXPECT_EQ(l.legend_area_px, cv::Rect(118, 3130, 2480 - 2 * 118, 3508 - 118 - 3130));
}

TEST(PrintPage, A3At300DpiIs3508By4961) {
  const PageLayout l = layout_of({.size = PaperSize::a3});
  EXPECT_EQ(l.width_px, 3508);   // 297 mm
  EXPECT_EQ(l.height_px, 4961);  // 420 / 25.4 * 300 = 4960.6
}

TEST(PrintPage, LetterAt300DpiIs2550By3300) {
  const PageLayout l = layout_of({.size = PaperSize::letter});
  EXPECT_DOUBLE_EQ(l.width_mm, 215.9);
  EXPECT_EQ(l.width_px, 2550);   // 8.5 in
  EXPECT_EQ(l.height_px, 3300);  // 11 in
}

TEST(PrintPage, LandscapeSwapsWidthAndHeight) {
  const PageLayout l = layout_of({.orientation = Orientation::landscape});
  EXPECT_DOUBLE_EQ(l.width_mm, 297.0);
  EXPECT_EQ(l.width_px, 3508);
  EXPECT_EQ(l.height_px, 2480);
  EXPECT_EQ(l.legend_area_px.width, 3508 - 2 * 118);
  const PageLayout letter = layout_of({.size = PaperSize::letter, .orientation = Orientation::landscape});
  EXPECT_EQ(letter.width_px, 3300);
  EXPECT_EQ(letter.height_px, 2550);
}

TEST(PrintPage, A4At72DpiIs595By842) {
  const PageLayout l = layout_of({.dpi = 72});
  EXPECT_EQ(l.width_px, 595);
  EXPECT_EQ(l.height_px, 842);
}

TEST(PrintPage, AreasTileThePageInsideTheMargins) {
  for (const int dpi : {72, 150, 300, 600, 1200}) {
    for (const PaperSize size : {PaperSize::a4, PaperSize::a3, PaperSize::letter}) {
      SCOPED_TRACE(::testing::Message() << paper_size_name(size) << " at " << dpi << " dpi");
      const PageLayout l = layout_of({.size = size, .margin_mm = 7.5, .dpi = dpi, .legend_height_mm = 18});
      EXPECT_EQ(l.image_area_px.y + l.image_area_px.height, l.legend_area_px.y);
      EXPECT_EQ(l.image_area_px.x, l.legend_area_px.x);
      EXPECT_EQ(l.image_area_px.width, l.legend_area_px.width);
      EXPECT_EQ(l.image_area_px.x, l.width_px - l.image_area_px.br().x);  // symmetric margins
      EXPECT_EQ(l.legend_area_px.br().y, l.height_px - mm_to_px(7.5, dpi));
      EXPECT_NEAR(l.legend_area_px.height, 18 / 25.4 * dpi, 1.0);
    }
  }
}

TEST(PrintPage, NoLegendGivesAnEmptyStrip) {
  const PageLayout l = layout_of({.legend_height_mm = 0});
  EXPECT_EQ(l.legend_area_px.height, 0);
  EXPECT_EQ(l.image_area_px.br().y, l.height_px - 118);
}

TEST(PrintPage, CropMarksAddBleedButKeepTheRaster) {
  const PageLayout l = layout_of({.crop_marks = true});
  EXPECT_DOUBLE_EQ(l.bleed_mm, kCropMarkBleedMm);
  EXPECT_EQ(l.width_px, 2480);
  EXPECT_EQ(l.height_px, 3508);
}

TEST(PrintPage, RejectsDpiOutside72To1200) {
  EXPECT_TRUE(layout_page({.dpi = 72}).ok());
  EXPECT_TRUE(layout_page({.dpi = 1200}).ok());
  auto low = layout_page({.dpi = 71});
  ASSERT_FALSE(low.ok());
  EXPECT_EQ(low.error().message(), "failed to lay out page: dpi 71 is outside 72..1200");
  EXPECT_FALSE(layout_page({.dpi = 1201}).ok());
  EXPECT_FALSE(layout_page({.dpi = 0}).ok());
}

TEST(PrintPage, RejectsMarginsThatLeaveNoRoom) {
  EXPECT_TRUE(layout_page({.margin_mm = 100, .legend_height_mm = 0}).ok());  // 10 mm wide: the minimum
  auto wide = layout_page({.margin_mm = 101});
  ASSERT_FALSE(wide.ok());
  EXPECT_NE(wide.error().message().find("leaves 8.0 x"), std::string::npos) << wide.error().message();
  EXPECT_FALSE(layout_page({.legend_height_mm = 270}).ok());
  EXPECT_FALSE(layout_page({.margin_mm = -1}).ok());
  EXPECT_FALSE(layout_page({.margin_mm = std::numeric_limits<double>::quiet_NaN()}).ok());
  EXPECT_FALSE(layout_page({.legend_height_mm = std::numeric_limits<double>::infinity()}).ok());
}

TEST(PrintLegend, NamesTheInksOfASwatch) {
  EXPECT_EQ(ink_name({1, 0, 0}), "cyan");
  EXPECT_EQ(ink_name({0, 1, 0}), "magenta");
  EXPECT_EQ(ink_name({0, 0, 0.8F}), "yellow");
  EXPECT_EQ(ink_name({0, 1, 1}), "magenta + yellow");
  EXPECT_EQ(ink_name({1, 1, 1}), "cyan + magenta + yellow");
  EXPECT_EQ(ink_name({0.3F, 0, 0.1F}), "light cyan + yellow");
  EXPECT_EQ(ink_name({0, 0, 0}), "no ink");
  EXPECT_EQ(ink_name({std::numeric_limits<float>::quiet_NaN(), 0, 0}), "no ink");
}

TEST(PrintLegend, EntryLabelReadsLightStructureInk) {
  EXPECT_EQ(entry_label({"red light / red filter", "bones", {1, 0, 0}}), "red light / red filter: bones (cyan)");
}

TEST(PrintLegend, MadeForNoteNamesTheLights) {
  EXPECT_EQ(made_for_note("LEDs (630, 525, 460 nm)"), "made for: LEDs (630, 525, 460 nm)");
  EXPECT_EQ(made_for_note(""), "made for: the lights it was computed for");
}

TEST(PrintLegend, ScaleBarIsTheLongest125ValueThatFits) {
  auto half = choose_scale_bar(2.0, 60);  // half size: 120 model mm fit, 100 is the 1-2-5 value
  ASSERT_TRUE(half);
  EXPECT_DOUBLE_EQ(half->model_mm, 100);
  EXPECT_DOUBLE_EQ(half->page_mm, 50);
  EXPECT_EQ(half->label, "100 mm");
  EXPECT_EQ(half->scale, "scale 1:2");

  auto full = choose_scale_bar(1.0, 50);  // an exact fit counts
  ASSERT_TRUE(full);
  EXPECT_DOUBLE_EQ(full->model_mm, 50);
  EXPECT_EQ(full->scale, "scale 1:1");

  auto enlarged = choose_scale_bar(0.25, 60);  // 4:1, 15 model mm fit
  ASSERT_TRUE(enlarged);
  EXPECT_DOUBLE_EQ(enlarged->model_mm, 10);
  EXPECT_DOUBLE_EQ(enlarged->page_mm, 40);
  EXPECT_EQ(enlarged->scale, "scale 4:1");

  auto building = choose_scale_bar(1250, 60);
  ASSERT_TRUE(building);
  EXPECT_DOUBLE_EQ(building->model_mm, 50000);
  EXPECT_EQ(building->label, "50000 mm");
  EXPECT_EQ(building->scale, "scale 1:1250");

  auto fine = choose_scale_bar(0.4, 60);  // 2.5:1, 24 model mm fit
  ASSERT_TRUE(fine);
  EXPECT_DOUBLE_EQ(fine->model_mm, 20);
  EXPECT_EQ(fine->scale, "scale 2.5:1");
}

TEST(PrintLegend, UnknownScaleHasNoBar) {
  EXPECT_FALSE(choose_scale_bar(0, 60));
  EXPECT_FALSE(choose_scale_bar(-1, 60));
  EXPECT_FALSE(choose_scale_bar(std::numeric_limits<double>::quiet_NaN(), 60));
  EXPECT_FALSE(choose_scale_bar(1, 0));
}

TEST(PrintWinAnsi, KeepsAsciiAndLatin1) {
  EXPECT_EQ(to_winansi("bones (cyan) 50 mm"), "bones (cyan) 50 mm");
  EXPECT_EQ(to_winansi("f\xC3\xA9mur \xC2\xB1 1 \xC2\xB5m"), "f\xE9mur \xB1 1 \xB5m");  // fémur ± 1 µm
}

TEST(PrintWinAnsi, MapsWindows1252Extras) {
  EXPECT_EQ(to_winansi("\xE2\x80\x93"), "\x96");  // en dash
  EXPECT_EQ(to_winansi("\xE2\x80\xA2"), "\x95");  // bullet
  EXPECT_EQ(to_winansi("\xE2\x82\xAC"), "\x80");  // euro
}

TEST(PrintWinAnsi, ReplacesWhatItCannotShow) {
  EXPECT_EQ(to_winansi("\xE6\x97\xA5"), "?");      // CJK
  EXPECT_EQ(to_winansi("\xF0\x9F\x98\x80"), "?");  // emoji
  EXPECT_EQ(to_winansi("a\xFF" "b"), "a?b");       // invalid byte
  EXPECT_EQ(to_winansi("a\xC3"), "a?");            // truncated sequence
  EXPECT_EQ(to_winansi("a\nb"), "a?b");            // control character
}

}  // namespace
}  // namespace ae::print
