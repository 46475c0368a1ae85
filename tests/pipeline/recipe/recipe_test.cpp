// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/recipe/recipe.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/paths.h"

#include <cstdlib>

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

}  // namespace
}  // namespace ae::recipe
