// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/recipe/recipe.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/paths.h"

#include <cstdlib>
#include <functional>
#include <limits>

namespace ae::recipe {
namespace {

using ::testing::HasSubstr;

Result<Recipe> parse(const std::string& text) { return parse_recipe(text, "r.toml", "/base"); }

TEST(Recipe, MinimalRecipeGetsDefaults) {
  auto r = parse("[[layers]]\nname = \"bones\"\nink = \"cyan\"\nfiles = [\"a.vtk\"]\n");
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->layers.size(), 1u);
  EXPECT_EQ(r->layers[0].name, "bones");
  EXPECT_EQ(r->layers[0].ink, optics::Ink::cyan);
  EXPECT_EQ(r->layers[0].files, std::vector<std::string>{"a.vtk"});
  EXPECT_EQ(r->view.named, camera::NamedView::anterior);
  EXPECT_EQ(r->view.projection, camera::Projection::orthographic);
  EXPECT_EQ(r->page.size, print::PaperSize::a4);
  EXPECT_EQ(r->page.dpi, 300);
  EXPECT_EQ(r->verify.min_iou, 0.9);
  EXPECT_TRUE(r->warnings.empty());
}

TEST(Recipe, ReadsEverySection) {
  auto r = parse(R"(
title = "Pelvis"
attribution = "SPL"
[[layers]]
name = "bones"
ink = "cyan"
files = "a.vtk"
decimate_ratio = 0.5
[[layers]]
name = "skin"
ink = "magenta"
source = { inv3 = "head.inv3", surface = 1 }
[camera]
view = "left"
azimuth = 10
elevation = -5
roll = 2
projection = "perspective"
fit_margin = 0.1
fov = 25
[page]
size = "Letter"
orientation = "landscape"
margin_mm = 5
dpi = 600
crop_marks = true
[rendering]
backend = "cpu"
supersample = 3
opacity = 0.4
brighten_floor = 0.6
decimate_triangles = 5000
[verify]
model = "measured"
min_iou = 0.85
max_leak = 0.2
)");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->title, "Pelvis");
  EXPECT_EQ(r->layers[0].decimate->ratio, 0.5);
  ASSERT_TRUE(r->layers[1].inv3.has_value());
  EXPECT_EQ(r->layers[1].inv3->file, std::filesystem::path("/base/head.inv3"));
  EXPECT_EQ(r->layers[1].inv3->surface, 1);
  EXPECT_EQ(r->view.named, camera::NamedView::left);
  EXPECT_EQ(r->view.azimuth_deg, 10);
  EXPECT_EQ(r->view.projection, camera::Projection::perspective);
  EXPECT_EQ(r->view.fov_deg, 25);
  EXPECT_EQ(r->page.size, print::PaperSize::letter);
  EXPECT_EQ(r->page.orientation, print::Orientation::landscape);
  EXPECT_EQ(r->page.dpi, 600);
  EXPECT_TRUE(r->page.crop_marks);
  EXPECT_EQ(r->render.backend, render::RenderOptions::Backend::cpu);
  EXPECT_EQ(r->render.supersample, 3);
  EXPECT_EQ(r->brighten.floor, 0.6);
  EXPECT_EQ(r->decimate->triangles, 5000u);
  EXPECT_EQ(r->verify.model, optics::InkModelKind::measured);
}

TEST(Recipe, LightsAreTheLedsUnlessTheRecipeNamesOthers) {
  const std::string layer = "[[layers]]\nname = \"bones\"\nink = \"cyan\"\nfiles = [\"a.vtk\"]\n";
  auto plain = parse(layer);
  ASSERT_TRUE(plain.ok()) << plain.error().message();
  EXPECT_EQ(plain->lights, "led");
  EXPECT_EQ(plain->verify.model, optics::InkModelKind::measured);  // judged by what people will see
  auto family = parse("lights = \"blink1\"\n" + layer);
  ASSERT_TRUE(family.ok()) << family.error().message();
  EXPECT_EQ(family->lights, "blink1");  // resolved (and refused if unknown) by app::resolve_light_set
  auto file = parse("lights = \"calib/inks.toml\"\n" + layer);
  ASSERT_TRUE(file.ok());
  EXPECT_EQ(file->lights, "calib/inks.toml");  // relative to base_dir when resolved
  auto empty = parse("lights = \"\"\n" + layer);
  ASSERT_FALSE(empty.ok());
  EXPECT_THAT(empty.error().message(), HasSubstr("r.toml:1:"));
  EXPECT_THAT(empty.error().message(), HasSubstr("lights"));
  auto number = parse("lights = 3\n" + layer);
  ASSERT_FALSE(number.ok());
  EXPECT_THAT(number.error().message(), HasSubstr("lights"));
}

TEST(Recipe, TypoInKeyIsAnErrorWithLineAndSuggestion) {
  auto r = parse("[[layers]]\nname = \"bones\"\nink = \"cyan\"\nfiles = [\"a.vtk\"]\n[camera]\nveiw = \"left\"\n");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("r.toml:6:1"));
  EXPECT_THAT(r.error().message(), HasSubstr("unknown key \"camera.veiw\""));
  EXPECT_THAT(r.error().message(), HasSubstr("did you mean \"view\""));
}

TEST(Recipe, TypoInTopLevelSectionIsAnError) {
  auto r = parse("[[layers]]\nname = \"b\"\nink = \"cyan\"\nfiles = [\"a.vtk\"]\n[camra]\nview = \"left\"\n");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("did you mean \"camera\""));
}

TEST(Recipe, UnknownInkNamesTheLayerLine) {
  auto r = parse("[[layers]]\nname = \"b\"\nink = \"black\"\nfiles = [\"a.vtk\"]\n");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("r.toml:3"));
  EXPECT_THAT(r.error().message(), HasSubstr("unknown ink \"black\""));
}

TEST(Recipe, EmptyLayerIsAnError) {
  auto r = parse("[[layers]]\nname = \"b\"\nink = \"cyan\"\nfiles = []\n");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("layer \"b\" is empty"));
}

TEST(Recipe, NoLayersIsAnError) {
  auto r = parse("title = \"x\"\n");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("no layers"));
}

TEST(Recipe, SyntaxErrorNamesLine) {
  auto r = parse("[[layers]]\nname = \"b\nink = \"cyan\"\n");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("r.toml:2:"));
}

TEST(Recipe, MixedInkWarns) {
  auto r = parse("[[layers]]\nname = \"b\"\nink = \"blue\"\nfiles = [\"a.vtk\"]\n");
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_THAT(r->warnings[0], HasSubstr("two filters"));
}

TEST(Recipe, AutoInkIsLeftToTheChooserWithoutWarnings) {
  auto r = parse("[[layers]]\nname = \"a\"\nink = \"auto\"\nfiles = [\"a.vtk\"]\n"
                 "[[layers]]\nname = \"b\"\nink = \"auto\"\nfiles = [\"b.vtk\"]\n"
                 "[[layers]]\nname = \"c\"\nink = \"yellow\"\nfiles = [\"c.vtk\"]\n");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_TRUE(r->layers[0].ink_auto);
  EXPECT_TRUE(r->layers[1].ink_auto);
  EXPECT_FALSE(r->layers[2].ink_auto);
  EXPECT_EQ(r->layers[2].ink, optics::Ink::yellow);
  EXPECT_TRUE(r->warnings.empty());  // two auto layers do not "share" their placeholder ink
  for (const char* bad : {"\"Auto\"", "\"auto \"", "\"\"", "3"}) {
    SCOPED_TRACE(bad);
    auto refused = parse(std::string("[[layers]]\nname = \"a\"\nink = ") + bad + "\nfiles = [\"a.vtk\"]\n");
    ASSERT_FALSE(refused.ok());
    EXPECT_THAT(refused.error().message(), HasSubstr("r.toml:3:"));
  }
}

TEST(Recipe, DuplicateLayerNameIsAnError) {
  auto r = parse("[[layers]]\nname = \"b\"\nink = \"cyan\"\nfiles = [\"a\"]\n[[layers]]\nname = \"b\"\nink = \"yellow\"\nfiles = [\"c\"]\n");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("used twice"));
}

TEST(Recipe, OutOfRangeValuesAreErrors) {
  const std::string layer = "[[layers]]\nname = \"b\"\nink = \"cyan\"\nfiles = [\"a\"]\n";
  EXPECT_FALSE(parse(layer + "[page]\ndpi = 20\n").ok());
  EXPECT_FALSE(parse(layer + "[page]\nsize = \"A5\"\n").ok());
  EXPECT_FALSE(parse(layer + "[camera]\nview = \"sideways\"\n").ok());
  EXPECT_FALSE(parse(layer + "[camera]\nup = [0, 1]\n").ok());
  EXPECT_FALSE(parse(layer + "[rendering]\nopacity = 2\n").ok());
}

TEST(Recipe, EnvironmentVariablesExpandInPaths) {
  ::setenv("AE_RECIPE_TEST_DIR", "/data", 1);
  auto r = parse("[[layers]]\nname = \"b\"\nink = \"cyan\"\nfiles = [\"${AE_RECIPE_TEST_DIR}/x.vtk\"]\n");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->layers[0].files[0], "/data/x.vtk");
  auto unset = parse("[[layers]]\nname = \"b\"\nink = \"cyan\"\nfiles = [\"${AE_NOT_SET_ANYWHERE}/x.vtk\"]\n");
  ASSERT_FALSE(unset.ok());
  EXPECT_THAT(unset.error().message(), HasSubstr("AE_NOT_SET_ANYWHERE"));
}

TEST(Recipe, MissingFileIsAnError) {
  auto r = read_recipe("/nonexistent/recipe.toml");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("/nonexistent/recipe.toml"));
}

TEST(Recipe, ExampleRecipesParse) {
  const std::filesystem::path src = ae::test::source_dir();
  ::setenv("AE_SHARED_DATA", "/shared", 0);
  for (const char* name : {"head.toml", "pelvis.toml"}) {
    SCOPED_TRACE(name);
    auto r = read_recipe(src / "configs/examples" / name);
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_EQ(r->layers.size(), 3u);
  }
}

// Every numeric key of the recipe has a range: NaN, inf, absurd and out-of-range values are refused
// when the recipe is read, as invalid input naming FILE:LINE:COL and the key (exit 2 in the CLI),
// never at render time (`[camera] azimuth = inf` once gave a NaN camera and a blank page).
struct NumericKey {
  std::string section;  // "" for a layer key
  std::string key;
  std::string good;     // an accepted value
  std::vector<std::string> bad;
};

const std::vector<NumericKey>& numeric_keys() {
  static const std::vector<std::string> non_finite = {"nan", "inf", "-inf", "+nan", "1e300", "-1e300"};
  const auto with = [](std::vector<std::string> extra) {
    std::vector<std::string> out = non_finite;
    out.insert(out.end(), extra.begin(), extra.end());
    return out;
  };
  static const std::vector<NumericKey> keys = {
      {"camera", "azimuth", "-45", with({"361", "-720"})},
      {"camera", "elevation", "30.5", with({"400"})},
      {"camera", "roll", "0", with({"-361"})},
      {"camera", "fit_margin", "0.1", with({"-0.1", "0.5", "2"})},
      {"camera", "fov", "40", with({"0", "-5", "180"})},
      {"page", "margin_mm", "5", with({"-10", "-0.001", "1000"})},
      {"page", "dpi", "150", with({"0", "-300", "20", "100000", "300.5"})},
      {"page", "legend_height_mm", "0", with({"-1", "5000"})},
      {"rendering", "supersample", "2", with({"0", "-1", "5", "2.0"})},
      {"rendering", "opacity", "0.3", with({"-0.1", "1.5"})},
      {"rendering", "edge_weight_min", "0.2", with({"-1", "2"})},
      {"rendering", "edge_exponent", "2", with({"-1", "17"})},
      {"rendering", "brighten_floor", "0.1", with({"-0.5", "1.1"})},
      {"rendering", "brighten_gamma", "0.8", with({"0", "-1", "11"})},
      {"rendering", "normalise_percentile", "0.99", with({"0.4", "1.01"})},
      {"rendering", "decimate_ratio", "0.5", with({"0", "-0.5", "1.5"})},
      {"rendering", "decimate_triangles", "1000", with({"0", "3", "-10", "1e12", "1000000000000"})},
      {"verify", "min_iou", "0.8", with({"-0.1", "1.1"})},
      {"verify", "max_leak", "0.2", with({"-0.1", "1.1"})},
      {"", "decimate_ratio", "0.25", with({"0", "2"})},
      {"", "decimate_triangles", "500", with({"2", "-1"})},
  };
  return keys;
}

std::string recipe_with(const NumericKey& k, const std::string& value) {
  // The key is always on line 6 (sections) or line 5 (layer keys), column 1.
  const std::string layer = "[[layers]]\nname = \"b\"\nink = \"cyan\"\nfiles = [\"a\"]\n";
  if (k.section.empty()) return layer + k.key + " = " + value + "\n";
  return layer + "[" + k.section + "]\n" + k.key + " = " + value + "\n";
}

TEST(RecipeRanges, EveryNumericKeyRefusesNonFiniteAndOutOfRange) {
  for (const NumericKey& k : numeric_keys()) {
    const std::string path = k.section.empty() ? "layers[1]." + k.key : k.section + "." + k.key;
    {
      SCOPED_TRACE(path + " = " + k.good);
      auto r = parse(recipe_with(k, k.good));
      EXPECT_TRUE(r.ok()) << r.error().message();
    }
    for (const std::string& bad : k.bad) {
      SCOPED_TRACE(path + " = " + bad);
      auto r = parse(recipe_with(k, bad));
      ASSERT_FALSE(r.ok());
      EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
      const std::string line = k.section.empty() ? "r.toml:5:" : "r.toml:6:";
      EXPECT_THAT(r.error().message(), HasSubstr(line));
      EXPECT_THAT(r.error().message(), HasSubstr(path + ":"));
    }
  }
}

TEST(RecipeRanges, TheHostileTestersCases) {
  const std::string layer = "[[layers]]\nname = \"b\"\nink = \"cyan\"\nfiles = [\"a\"]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[camera]\nazimuth = inf\n", "r.toml:6:11: camera.azimuth: inf is not finite"},
      {"[rendering]\nopacity = nan\n", "r.toml:6:11: rendering.opacity: nan is not a number"},
      {"[verify]\nmin_iou = nan\n", "r.toml:6:11: verify.min_iou: nan is not a number"},
      {"[page]\nmargin_mm = -10\n", "r.toml:6:13: page.margin_mm: -10 is out of range: must be between 0 and 100"},
      {"[page]\ndpi = 99999999\n", "r.toml:6:7: page.dpi: 99999999 is out of range: must be between 72 and 1200"},
      {"[camera]\nview_direction = [0, 0, 0]\n", "camera.view_direction: must not be the zero vector"},
      {"[camera]\nup = [0, nan, 1]\n", "r.toml:6:10: camera.up[1]: nan is not a number"},
      {"[camera]\nview_direction = [1e300, 0, 0]\n", "camera.view_direction[0]: 1e+300 is out of range"},
      {"[[layers]]\nname = \"c\"\nink = \"magenta\"\nsource = { inv3 = \"x.inv3\", surface = -1 }\n",
       "layers[2].source.surface: -1 is out of range"},
  };
  for (const auto& [text, want] : cases) {
    SCOPED_TRACE(text);
    auto r = parse(layer + text);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
    EXPECT_THAT(r.error().message(), HasSubstr(want));
  }
}

// Values that come from flags (--margin-mm, --dpi, --decimate) skip the TOML reader: the same
// ranges are checked by validate_settings.
TEST(RecipeRanges, SettingsFromFlagsAreCheckedToo) {
  auto base = parse("[[layers]]\nname = \"b\"\nink = \"cyan\"\nfiles = [\"a\"]\n");
  ASSERT_TRUE(base.ok()) << base.error().message();
  EXPECT_TRUE(validate_settings(*base).ok());
  const std::vector<std::pair<std::function<void(Recipe&)>, std::string>> cases = {
      {[](Recipe& r) { r.page.margin_mm = -10; }, "page.margin_mm (--margin-mm): -10 is out of range"},
      {[](Recipe& r) { r.page.margin_mm = std::numeric_limits<double>::quiet_NaN(); }, "page.margin_mm (--margin-mm): nan"},
      {[](Recipe& r) { r.page.dpi = 0; }, "page.dpi (--dpi): 0 is out of range"},
      {[](Recipe& r) { r.view.azimuth_deg = std::numeric_limits<double>::infinity(); }, "camera.azimuth: inf is not finite"},
      {[](Recipe& r) { r.view.fit_margin = 0.5; }, "camera.fit_margin: must be in [0, 0.5)"},
      {[](Recipe& r) { r.view.up = std::array<double, 3>{0, 0, 0}; }, "camera.up: must not be the zero vector"},
      {[](Recipe& r) { r.render.shading.opacity = -1; }, "rendering.opacity: -1 is out of range"},
      {[](Recipe& r) { r.verify.min_iou = std::numeric_limits<double>::quiet_NaN(); }, "verify.min_iou: nan"},
      {[](Recipe& r) { r.decimate = mesh::DecimateTarget{std::nullopt, 0.0}; }, "decimate_ratio: must be in (0, 1]"},
      {[](Recipe& r) { r.decimate = mesh::DecimateTarget{std::nullopt, std::numeric_limits<double>::quiet_NaN()}; },
       "decimate_ratio: nan"},
      {[](Recipe& r) { r.layers[0].decimate = mesh::DecimateTarget{std::size_t{2}, std::nullopt}; },
       "layer b.decimate_triangles: 2 is out of range"},
  };
  for (const auto& [change, want] : cases) {
    SCOPED_TRACE(want);
    Recipe r = *base;
    change(r);
    const Status st = validate_settings(r);
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.error().kind(), ErrorKind::invalid_input);
    EXPECT_THAT(st.error().message(), HasSubstr(want));
    Recipe again = r;
    EXPECT_FALSE(validate_recipe(again).ok());
  }
}

// issue 7 §2: compensated is the default; the keys are top-level and checked when read.
TEST(RecipeSeparation, DefaultsAndKeys) {
  const std::string layer = "[[layers]]\nname = \"b\"\nink = \"cyan\"\nfiles = [\"a\"]\n";
  auto d = parse(layer);
  ASSERT_TRUE(d.ok()) << d.error().message();
  EXPECT_EQ(d->separation.mode, SeparationMode::compensated);
  EXPECT_EQ(d->separation.min_contrast, 2.0);
  EXPECT_EQ(d->separation.max_pedestal, 0.6);
  auto r = parse("separation = \"direct\"\nmin_contrast = 2.5\nmax_pedestal = 0.4\n" + layer);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->separation.mode, SeparationMode::direct);
  EXPECT_EQ(name(r->separation.mode), "direct");
  EXPECT_EQ(r->separation.min_contrast, 2.5);
  EXPECT_EQ(r->separation.max_pedestal, 0.4);
  EXPECT_TRUE(parse("separation = \"compensated\"\n" + layer).ok());
}

TEST(RecipeSeparation, HostileValuesAreRefusedWithTheLine) {
  const std::string layer = "[[layers]]\nname = \"b\"\nink = \"cyan\"\nfiles = [\"a\"]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"separation = \"cmyk\"", "r.toml:1:14: separation: unknown mode \"cmyk\" (known: compensated, direct)"},
      {"separation = \"\"", "unknown mode \"\""},
      {"separation = 1", "r.toml:1:"},
      {"min_contrast = nan", "r.toml:1:16: min_contrast: nan is not a number"},
      {"min_contrast = inf", "min_contrast: inf is not finite"},
      {"min_contrast = 1", "min_contrast: 1 is out of range"},
      {"min_contrast = -2", "min_contrast: -2 is out of range"},
      {"min_contrast = 1e9", "min_contrast: 1000000000 is out of range: must be between 1.05 and 100"},
      {"min_contrast = \"2\"", "r.toml:1:"},
      {"max_pedestal = -0.1", "max_pedestal: -0.1 is out of range"},
      {"max_pedestal = 1.5", "max_pedestal: 1.5 is out of range"},
      {"max_pedestal = nan", "max_pedestal: nan is not a number"},
      {"maxpedestal = 0.5", "unknown key"},
  };
  for (const auto& [text, want] : cases) {
    SCOPED_TRACE(text);
    auto r = parse(text + "\n" + layer);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
    EXPECT_THAT(r.error().message(), HasSubstr(want));
  }
  auto base = parse(layer);
  ASSERT_TRUE(base.ok());
  Recipe flags = *base;
  flags.separation.min_contrast = std::numeric_limits<double>::quiet_NaN();
  ASSERT_FALSE(validate_settings(flags).ok());
  EXPECT_THAT(validate_settings(flags).error().message(), HasSubstr("min_contrast: nan"));
  flags = *base;
  flags.separation.max_pedestal = 2;
  EXPECT_THAT(validate_settings(flags).error().message(), HasSubstr("max_pedestal: 2 is out of range"));
}

TEST(Recipe, HostileFilesNameTheFile) {
  auto folder = read_recipe("/");
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error().kind(), ErrorKind::invalid_input);
  auto missing = read_recipe("/nonexistent/recipe.toml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind(), ErrorKind::not_found);
  auto garbage = parse(std::string("\x00\xff\xfe[[[", 6));
  ASSERT_FALSE(garbage.ok());
  EXPECT_EQ(garbage.error().kind(), ErrorKind::invalid_input);
  EXPECT_THAT(garbage.error().message(), HasSubstr("r.toml:1:"));
}

TEST(LayerFlag, ParsesNameInkAndFiles) {
  auto l = parse_layer_flag("bones:cyan:a.vtk,b.vtk");
  ASSERT_TRUE(l.ok()) << l.error().message();
  EXPECT_EQ(l->name, "bones");
  EXPECT_EQ(l->ink, optics::Ink::cyan);
  EXPECT_EQ(l->files, (std::vector<std::string>{"a.vtk", "b.vtk"}));
  EXPECT_FALSE(parse_layer_flag("bones:cyan").ok());
  EXPECT_FALSE(parse_layer_flag("bones:purple:a.vtk").ok());
  EXPECT_FALSE(parse_layer_flag("bones:cyan:").ok());
}

// The volume source (docs/recipes.md, "Layers from a CT volume").
Result<Recipe> with_source(const std::string& source) {
  return parse("[[layers]]\nname = \"bone\"\nink = \"cyan\"\nsource = { inv3 = \"head.inv3\", " + source + " }\n");
}

TEST(RecipeVolumeSource, ReadsThresholdAndPieceFilters) {
  auto r = with_source("threshold_hu = 226, keep = \"largest\", drop_border = true, min_volume_mm3 = 500, body_hu = -400");
  ASSERT_TRUE(r.ok()) << r.error().message();
  const Inv3Source& s = *r->layers[0].inv3;
  EXPECT_EQ(s.file, std::filesystem::path("/base/head.inv3"));
  EXPECT_EQ(s.threshold_hu, 226.0);
  EXPECT_FALSE(s.surface.has_value());
  EXPECT_TRUE(s.keep_largest);
  EXPECT_TRUE(s.drop_border);
  EXPECT_EQ(s.min_volume_mm3, 500.0);
  EXPECT_EQ(s.body_hu, -400.0);
  auto plain = with_source("surface = 1");
  ASSERT_TRUE(plain.ok()) << plain.error().message();
  EXPECT_FALSE(plain->layers[0].inv3->keep_largest);
  EXPECT_FALSE(plain->layers[0].inv3->drop_border);
  EXPECT_EQ(plain->layers[0].inv3->min_volume_mm3, 0.0);
  EXPECT_FALSE(plain->layers[0].inv3->body_hu.has_value());
}

TEST(RecipeVolumeSource, HostileValuesAreRefusedWithTheLine) {
  for (const char* bad : {"threshold_hu = nan", "threshold_hu = inf", "threshold_hu = -inf", "threshold_hu = 1e300",
                          "surface = 0, body_hu = nan", "surface = 0, min_volume_mm3 = -1", "surface = 0, min_volume_mm3 = inf",
                          "surface = -1", "surface = 0, keep = \"biggest\"", "surface = 0, drop_border = 1",
                          "threshold_hu = \"bone\"", "surface = 0, threshold_hu = 226", "surface = 0, extract = \"airways\"",
                          "body_hu = -400", "extract = \"lungs\""}) {
    SCOPED_TRACE(bad);
    auto r = with_source(bad);
    ASSERT_FALSE(r.ok());
    EXPECT_THAT(r.error().message(), HasSubstr("r.toml:4:"));
  }
}

}  // namespace
}  // namespace ae::recipe

// [papercraft]: the 3D foldable model's settings.
namespace ae::recipe {
namespace {

const std::string kLayer = "[[layers]]\nname = \"bones\"\nink = \"cyan\"\nfiles = [\"a.vtk\"]\n";

TEST(RecipePapercraft, DefaultsWithoutTheTable) {
  auto r = parse(kLayer);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->papercraft.triangles, 48);
  EXPECT_EQ(r->papercraft.offset_mm, 5);
  EXPECT_EQ(r->papercraft.page, print::PaperSize::a4);
  EXPECT_EQ(r->papercraft.margin_mm, 10);
  EXPECT_EQ(r->papercraft.tab_mm, 5);
  EXPECT_FALSE(r->papercraft.single_piece);
  EXPECT_EQ(r->papercraft.dpi, 300);
  EXPECT_EQ(r->papercraft.render_height, 800);
}

TEST(RecipePapercraft, ReadsEveryKey) {
  auto r = parse(kLayer + R"(
[papercraft]
triangles = 192
offset_mm = 7.5
page = "A3"
margin_mm = 8
tab_mm = 6
single_piece = true
time_budget_s = 4
seed = 42
dpi = 150
bleed_mm = 2
render_height = 400
)");
  ASSERT_TRUE(r.ok()) << r.error().message();
  const PapercraftRecipe& p = r->papercraft;
  EXPECT_EQ(p.triangles, 192);
  EXPECT_EQ(p.offset_mm, 7.5);
  EXPECT_EQ(p.page, print::PaperSize::a3);
  EXPECT_EQ(p.margin_mm, 8);
  EXPECT_EQ(p.tab_mm, 6);
  EXPECT_TRUE(p.single_piece);
  EXPECT_EQ(p.time_budget_s, 4);
  EXPECT_EQ(p.seed, 42);
  EXPECT_EQ(p.dpi, 150);
  EXPECT_EQ(p.bleed_mm, 2);
  EXPECT_EQ(p.render_height, 400);
  EXPECT_TRUE(validate_settings(*r).ok());
}

// Every number a user types: NaN, infinity, negative, huge, the wrong type; each error names the
// file, the line of the key and the key.
TEST(RecipePapercraft, HostileNumbersAreRefusedWithTheirLine) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"triangles", "0"},
      {"triangles", "-48"},
      {"triangles", "1e9"},
      {"triangles", "48.5"},
      {"triangles", "\"48\""},
      {"offset_mm", "nan"},
      {"offset_mm", "-1"},
      {"offset_mm", "inf"},
      {"offset_mm", "1e6"},
      {"margin_mm", "-3"},
      {"margin_mm", "nan"},
      {"margin_mm", "1000"},
      {"tab_mm", "0"},
      {"tab_mm", "-5"},
      {"tab_mm", "nan"},
      {"tab_mm", "500"},
      {"time_budget_s", "0"},
      {"time_budget_s", "-inf"},
      {"time_budget_s", "1e9"},
      {"seed", "-1"},
      {"seed", "1.5"},
      {"dpi", "0"},
      {"dpi", "1e6"},
      {"dpi", "300.5"},
      {"bleed_mm", "-0.1"},
      {"bleed_mm", "nan"},
      {"bleed_mm", "5.5"},
      {"render_height", "10"},
      {"render_height", "100000"},
      {"single_piece", "1"},
      {"page", "\"A5\""},
      {"page", "4"},
  };
  for (const auto& [key, value] : bad) {
    auto r = parse(kLayer + "[papercraft]\n\n" + key + " = " + value + "\n");
    ASSERT_FALSE(r.ok()) << key << " = " << value;
    EXPECT_THAT(r.error().message(), HasSubstr("r.toml:7:")) << key << " = " << value;
    EXPECT_THAT(r.error().message(), HasSubstr(key)) << key << " = " << value;
  }
}

TEST(RecipePapercraft, UnknownKeyIsATypo) {
  auto r = parse(kLayer + "[papercraft]\ntriangle = 48\n");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("triangle"));
  EXPECT_THAT(r.error().message(), HasSubstr("r.toml:6:"));
}

TEST(RecipePapercraft, ValuesFromFlagsAreCheckedToo) {
  auto r = parse(kLayer);
  ASSERT_TRUE(r.ok());
  const std::vector<std::pair<std::function<void(PapercraftRecipe&)>, std::string>> bad = {
      {[](PapercraftRecipe& p) { p.triangles = 5; }, "papercraft.triangles (--triangles)"},
      {[](PapercraftRecipe& p) { p.offset_mm = std::numeric_limits<double>::quiet_NaN(); }, "--offset"},
      {[](PapercraftRecipe& p) { p.tab_mm = 0; }, "--tab"},
      {[](PapercraftRecipe& p) { p.tab_mm = std::numeric_limits<double>::infinity(); }, "--tab"},
      {[](PapercraftRecipe& p) { p.margin_mm = -1; }, "--margin"},
      {[](PapercraftRecipe& p) { p.time_budget_s = -1; }, "--time-budget"},
      {[](PapercraftRecipe& p) { p.seed = -2; }, "--seed"},
  };
  for (const auto& [change, key] : bad) {
    Recipe copy = *r;
    change(copy.papercraft);
    const Status s = validate_settings(copy);
    ASSERT_FALSE(s.ok()) << key;
    EXPECT_THAT(s.error().message(), HasSubstr(key));
  }
}

}  // namespace
}  // namespace ae::recipe
