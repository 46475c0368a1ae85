// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer plan` and `ink = "auto"` called as functions, on three spheres written as OBJ files:
// the skin covers everything, the bones part of it, the airways lie inside both.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/app/progress.h"
#include "pipeline/cli/commands.h"
#include "pipeline/cli/plan_command.h"
#include "tests/support/icosphere.h"
#include "tests/support/mesh_obj.h"
#include "tests/support/shared_data.h"

namespace ae::cli {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using test::write_obj;

// A recipe of the three spheres at 72 dpi on the CPU renderer, on a small image area (wide margins); `inks` for bones,
// skin, airways.
fs::path write_scene(const fs::path& dir, const std::array<std::string, 3>& inks) {
  write_obj(dir / "skin.obj", test::icosphere(3, 40.0));
  write_obj(dir / "bones.obj", test::icosphere(3, 20.0, {-12, 0, 5}));
  write_obj(dir / "airways.obj", test::icosphere(2, 8.0, {10, 0, -5}));
  const fs::path recipe = dir / "spheres.toml";
  std::ofstream(recipe) << "title = \"spheres\"\n"
                        << "[[layers]]\nname = \"bones\"\nink = \"" << inks[0] << "\"\nfiles = [\"bones.obj\"]\n"
                        << "[[layers]]\nname = \"skin\"\nink = \"" << inks[1] << "\"\nfiles = [\"skin.obj\"]\n"
                        << "[[layers]]\nname = \"airways\"\nink = \"" << inks[2] << "\"\nfiles = [\"airways.obj\"]\n"
                        << "[page]\ndpi = 72\nmargin_mm = 60\n[rendering]\nbackend = \"cpu\"\nsupersample = 1\n";
  return recipe;
}

struct PlanRun {
  int code = -1;
  std::string out, err;
};

PlanRun plan(const PlanFlags& flags) {
  app::NullProgress progress;
  std::ostringstream out, err;
  PlanRun r;
  r.code = run_plan_command(flags, progress, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

TEST(PlanCommand, RanksCompensatedFirstAndTheSkinOnYellowBestOfTheDirectRows) {
  test::TempDir tmp;
  PlanFlags flags;
  flags.recipe = write_scene(tmp.path(), {"cyan", "magenta", "yellow"}).string();
  flags.lights = {"led"};
  const PlanRun r = plan(flags);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("assignment"));
  EXPECT_THAT(r.out, HasSubstr("which lamp should I buy"));
  EXPECT_THAT(r.out, HasSubstr("bones=cyan skin=magenta airways=yellow *"));  // the recipe's own, marked
  // Compensated rows lose the ghosts, so they come first; among the direct ones the skin on
  // yellow beats the skin on magenta, whose ghost stays under the blue LED.
  std::istringstream lines(r.out);
  std::string header, first, line, first_direct;
  std::getline(lines, header);
  std::getline(lines, first);
  while (first_direct.empty() && std::getline(lines, line))
    if (line.find(" direct ") != std::string::npos) first_direct = line;
  EXPECT_THAT(first_direct, HasSubstr("skin=yellow"));
  EXPECT_THAT(first, HasSubstr("compensated"));
}

TEST(PlanCommand, JsonHasEveryRowAndABestRowPerLightSet) {
  test::TempDir tmp;
  PlanFlags flags;
  flags.recipe = write_scene(tmp.path(), {"cyan", "magenta", "yellow"}).string();
  flags.lights = {"led", "led"};  // the repeat is ranked once
  flags.json = true;
  const PlanRun r = plan(flags);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rows"].size(), 12u);  // 6 assignments × 2 separations
  ASSERT_EQ(j["best_per_light_set"].size(), 1u);
  EXPECT_EQ(j["best_per_light_set"][0]["lights"], "led");
  EXPECT_EQ(j["recipe_assignment"], "bones=cyan skin=magenta airways=yellow");
}

TEST(PlanCommand, HostileInputIsAUsageError) {
  test::TempDir tmp;
  const std::string recipe = write_scene(tmp.path(), {"cyan", "magenta", "yellow"}).string();
  ASSERT_EQ(::mkfifo((tmp.path() / "fifo.toml").c_str(), 0600), 0);
  struct Case {
    std::string recipe;
    std::vector<std::string> lights;
    std::string want;
  };
  const std::vector<Case> cases = {
      {recipe, {"sun"}, "\"sun\": not a light set (known: led, gel, ideal"},
      {recipe, {"nowhere.csv"}, "nowhere.csv"},
      {recipe, {""}, "--lights: an empty light set name"},
      {recipe, {"led", ""}, "--lights: an empty light set name"},
      {"", {}, "give a recipe file"},
      {(tmp.path() / "missing.toml").string(), {}, "missing.toml"},
      {tmp.path().string(), {}, "failed to read recipe"},
      {(tmp.path() / "fifo.toml").string(), {}, "failed to read recipe"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.recipe + " / " + c.want);
    PlanFlags flags;
    flags.recipe = c.recipe;
    flags.lights = c.lights;
    const PlanRun r = plan(flags);
    EXPECT_EQ(r.code, 2);
    EXPECT_THAT(r.err, HasSubstr(c.want));
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(PlanCommand, AnUnknownInkInTheRecipeNamesAutoAmongTheChoices) {
  test::TempDir tmp;
  PlanFlags flags;
  flags.recipe = write_scene(tmp.path(), {"cyan", "purple", "yellow"}).string();
  const PlanRun r = plan(flags);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown ink \"purple\" (known: cyan, magenta, yellow, auto"));
}

TEST(PlanCommand, Print2dWithAutoInksTakesTheBestAndRecordsWhy) {
  test::TempDir tmp;
  Print2dFlags flags;
  flags.recipe = write_scene(tmp.path(), {"auto", "auto", "yellow"}).string();
  flags.out = (tmp.path() / "out").string();
  flags.quiet = true;
  app::NullProgress progress;
  std::ostringstream out, err;
  ASSERT_EQ(run_print2d_command(flags, progress, out, err), 0) << err.str();
  std::ifstream in(tmp.path() / "out" / "report.json");
  const auto report = nlohmann::json::parse(in);
  ASSERT_TRUE(report.contains("ink_choice")) << report.dump(2);
  EXPECT_EQ(report["ink_choice"]["lights"], "led");
  EXPECT_THAT(report["ink_choice"]["why"].get<std::string>(), HasSubstr("best of 2 rows"));
  ASSERT_EQ(report["layers"].size(), 3u);
  EXPECT_EQ(report["layers"][2]["ink"], "yellow");  // fixed in the recipe
  const std::string bones = report["layers"][0]["ink"], skin = report["layers"][1]["ink"];
  EXPECT_NE(bones, "yellow");
  EXPECT_NE(skin, "yellow");
  EXPECT_NE(bones, skin);
  EXPECT_THAT(report["ink_choice"]["assignment"].get<std::string>(), HasSubstr("bones=" + bones));
}

}  // namespace
}  // namespace ae::cli
