// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer papercraft` end to end as a function (run_papercraft), then verify_papercraft on its
// folder and on copies broken every way: two spheres at 72 dpi (fast), and the pelvis (slow).
#include "pipeline/app/papercraft.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <optional>

#include <nlohmann/json.hpp>

#include "common/files/read_file.h"
#include "pipeline/app/verify_papercraft.h"
#include "pipeline/recipe/recipe.h"
#include "tests/support/icosphere.h"
#include "tests/support/mesh_obj.h"
#include "tests/support/shared_data.h"

namespace ae::app {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using test::write_obj;

nlohmann::json read_json(const fs::path& file) {
  auto text = files::read_file(file);
  EXPECT_TRUE(text.ok());
  return text ? nlohmann::json::parse(*text) : nlohmann::json();
}

const std::vector<std::string> kExpected = {"paper.obj",           "net.obj",
                                            "net-1.svg",           "net.pdf",
                                            "assembled.png",       "assembled-red.png",
                                            "assembled-green.png", "assembled-blue.png",
                                            "internal-red.png",    "internal-green.png",
                                            "internal-blue.png",   "silhouette.png",
                                            "mask-bones.png",      "mask-muscles.png",
                                            "wrapped-bones.png",   "wrapped-muscles.png",
                                            "report.json"};

// Printed direct (no compensation) and judged by the ideal model, so that
// each ink shows under its light alone.
class PapercraftSpheres : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("ae-papercraft-spheres-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    // Bones: four small spheres at the corners of a square seen from the front; muscles: one in the
    // middle. (One blob per layer would be seen through every wrapped triangle: its ink everywhere.)
    for (int i = 0; i < 4; ++i)
      write_obj(root_ / ("bone" + std::to_string(i) + ".obj"),
                test::icosphere(3, 10.0, {(i & 1) ? 25.f : -25.f, 0, (i & 2) ? 25.f : -25.f}));
    write_obj(root_ / "muscles.obj", test::icosphere(3, 12.0, {0, 0, 0}));
    std::ofstream(root_ / "spheres.toml") << "title = \"spheres\"\nseparation = \"direct\"\n"
                                          << "[[layers]]\nname = \"bones\"\nink = \"cyan\"\nfiles = [\"bone*.obj\"]\n"
                                          << "[[layers]]\nname = \"muscles\"\nink = \"magenta\"\nfiles = "
                                             "[\"muscles.obj\"]\n"
                                          << "[verify]\nmodel = \"ideal\"\n"
                                          << "[papercraft]\ntriangles = 48\ndpi = 72\nrender_height = 300\n";
    auto recipe = recipe::read_recipe(root_ / "spheres.toml");
    ASSERT_TRUE(recipe.ok()) << recipe.error().message();
    NullProgress progress;
    auto run = run_papercraft(*recipe, root_ / "out", progress);
    ASSERT_TRUE(run.ok()) << run.error().message();
    result_ = *run;
  }
  static void TearDownTestSuite() {
    if (!std::getenv("AE_KEEP")) fs::remove_all(root_);
  }

  // A copy of the output folder to break.
  static fs::path copy_out(const std::string& name) {
    const fs::path dir = root_ / name;
    fs::remove_all(dir);
    fs::copy(root_ / "out", dir);
    return dir;
  }

  static fs::path root_;
  static std::optional<PapercraftResult> result_;
};
fs::path PapercraftSpheres::root_;
std::optional<PapercraftResult> PapercraftSpheres::result_;

TEST_F(PapercraftSpheres, WritesEveryFileAndRevealsTheBonesOutsideAndInside) {
  ASSERT_TRUE(result_);
  for (const std::string& f : kExpected) EXPECT_TRUE(fs::is_regular_file(root_ / "out" / f)) << f;
  ASSERT_EQ(result_->external.rows.size(), 2u);
  ASSERT_EQ(result_->internal.rows.size(), 2u);
  for (const auto* figures : {&result_->external, &result_->internal}) {
    const papercraft::RevealRow& bones = figures->rows[0];
    EXPECT_TRUE(bones.revealed) << bones.lighting << " IoU " << bones.iou;
    EXPECT_GE(bones.iou, 0.9);
    EXPECT_GT(bones.area_fraction, 0.05);
    EXPECT_LT(bones.area_fraction, 0.6);
    EXPECT_GE(bones.iou_wrapped, 0.0);
    // The middle sphere is seen through every wrapped triangle: its ink is everywhere, and a
    // structure with no background around it is not counted as revealed.
    const papercraft::RevealRow& muscles = figures->rows[1];
    EXPECT_GE(muscles.area_fraction, papercraft::kWholeModel);
    EXPECT_FALSE(muscles.revealed);
  }
  EXPECT_FALSE(result_->revealed);
  EXPECT_THAT(result_->external.failures, ::testing::Contains(HasSubstr("muscles's ink covers")));
  const nlohmann::json report = read_json(root_ / "out" / "report.json");
  EXPECT_EQ(report["faces"], 48);
  EXPECT_EQ(report["tab_collisions"], 0);
  EXPECT_LT(report["overlap_area_mm2"].get<double>(), 1e-6);
  EXPECT_TRUE(report["seconds"].is_number());
  EXPECT_EQ(report["lit_renders"]["pass"], false);
  EXPECT_EQ(report["lit_renders"]["model"], "ideal");
  EXPECT_EQ(report["lit_renders"]["external"]["rows"].size(), 2u);
  EXPECT_EQ(report["net_check"]["topology_restored"], true);
}

TEST_F(PapercraftSpheres, VerifyRecomputesTheSameFiguresFromTheFiles) {
  auto v = verify_papercraft_dir(root_ / "out", {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_FALSE(v->pass);  // the muscles, as the run said: the files agree with the report
  for (const std::string& f : v->failures) EXPECT_THAT(f, ::testing::Not(HasSubstr("report.json"))) << f;
  ASSERT_EQ(v->external.rows.size(), result_->external.rows.size());
  for (std::size_t i = 0; i < v->external.rows.size(); ++i)
    EXPECT_NEAR(v->external.rows[i].iou, result_->external.rows[i].iou, 0.02);
  EXPECT_TRUE(is_papercraft_dir(root_ / "out"));
  const Status s = check_papercraft_dir(root_ / "out", {});
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.error().message(), HasSubstr("muscles's ink covers"));
}

TEST_F(PapercraftSpheres, VerifyFailsWhenTheReportClaimsOtherFigures) {
  const fs::path dir = copy_out("claims");
  nlohmann::json report = read_json(dir / "report.json");
  report["lit_renders"]["internal"]["rows"][0]["iou"] = 0.5;
  std::ofstream(dir / "report.json") << report.dump(2);
  auto v = verify_papercraft_dir(dir, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_FALSE(v->pass);
  ASSERT_FALSE(v->failures.empty());
  EXPECT_THAT(v->failures, ::testing::Contains(HasSubstr("report.json claims bones IoU 0.5")));
  const Status s = check_papercraft_dir(dir, {});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind(), ErrorKind::failed);
}

TEST_F(PapercraftSpheres, VerifyFailsWhenAMaskIsTheWrongStructure) {
  const fs::path dir = copy_out("swapped");
  fs::copy_file(dir / "mask-muscles.png", dir / "mask-bones.png", fs::copy_options::overwrite_existing);
  auto v = verify_papercraft_dir(dir, {});
  ASSERT_TRUE(v.ok()) << v.error().message();

  EXPECT_FALSE(v->pass);
  EXPECT_FALSE(v->external.rows[0].revealed);
}

TEST_F(PapercraftSpheres, VerifyFailsWhenARenderShowsNothing) {
  // The red render replaced by the green one: the bones are not dark there.
  const fs::path dir = copy_out("blank");
  fs::copy_file(dir / "internal-blue.png", dir / "internal-red.png", fs::copy_options::overwrite_existing);
  auto v = verify_papercraft_dir(dir, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_FALSE(v->pass);
  EXPECT_FALSE(v->internal.rows[0].revealed);
  EXPECT_TRUE(v->external.rows[0].revealed);
}

TEST_F(PapercraftSpheres, VerifyTakesItsBarsFromTheCaller) {
  auto v = verify_papercraft_dir(root_ / "out", {1.0, 0.0});  // IoU exactly 1 cannot hold at ±1 px everywhere
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(v->external.thresholds.min_iou, 1.0);
  EXPECT_FALSE(verify_papercraft_dir(root_ / "out", {std::nan(""), 0.15}).ok());
}

TEST_F(PapercraftSpheres, BrokenFoldersAreClearErrors) {
  const fs::path missing = copy_out("missing");
  fs::remove(missing / "internal-green.png");
  auto r = verify_papercraft_dir(missing, {});
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("internal-green.png"));

  const fs::path json = copy_out("json");
  std::ofstream(json / "report.json") << "{ not json";
  r = verify_papercraft_dir(json, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
  EXPECT_FALSE(is_papercraft_dir(json));

  const fs::path traversal = copy_out("traversal");
  nlohmann::json report = read_json(traversal / "report.json");
  report["layers"][0]["name"] = "../../etc/passwd";
  std::ofstream(traversal / "report.json") << report.dump();
  r = verify_papercraft_dir(traversal, {});
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("not a file name"));

  const fs::path small = copy_out("small");
  fs::copy_file(small / "net-1.svg", small / "tmp.svg");
  fs::remove(small / "mask-bones.png");
  fs::create_directory(small / "mask-bones.png");  // a folder where a PNG should be
  EXPECT_FALSE(verify_papercraft_dir(small, {}).ok());
  EXPECT_FALSE(is_papercraft_dir(root_ / "no-such-folder"));
}

TEST(Papercraft, BadRecipesFailBeforeAnyWorkAndLeaveNothing) {
  test::TempDir tmp;
  write_obj(tmp.path() / "a.obj", test::icosphere(2, 20.0));
  const auto parsed =
      recipe::parse_recipe("[[layers]]\nname = \"a\"\nink = \"cyan\"\nfiles = [\"a.obj\"]\n", "r.toml", tmp.path());
  ASSERT_TRUE(parsed.ok());
  NullProgress progress;
  recipe::Recipe bad_tab = *parsed;
  bad_tab.papercraft.tab_mm = std::nan("");
  auto r = run_papercraft(bad_tab, tmp.path() / "out", progress);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("tab_mm"));
  recipe::Recipe automatic = *parsed;
  automatic.layers[0].ink_auto = true;
  r = run_papercraft(automatic, tmp.path() / "out", progress);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("auto"));
  recipe::Recipe missing = *parsed;
  missing.layers[0].files = {"nope.obj"};
  r = run_papercraft(missing, tmp.path() / "out", progress);
  ASSERT_FALSE(r.ok());
  EXPECT_FALSE(fs::exists(tmp.path() / "out" / "report.json"));
}

}  // namespace
}  // namespace ae::app
