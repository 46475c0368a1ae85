// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer print2d` refuses non-finite and out-of-range recipe numbers and flags before any
// work: exit 2, the file, line and column of the key, nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace ae::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string edutainer() { return quote((bin_dir() / "edutainer").string()); }

TEST(RecipeCli, NonFiniteAndAbsurdNumbersExitTwoWithFileAndLine) {
  TempDir tmp;
  const std::string layer = "[[layers]]\nname = \"bones\"\nink = \"cyan\"\nfiles = [\"inner.obj\"]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[camera]\nazimuth = inf\n", "bad.toml:6:11: camera.azimuth: inf is not finite"},
      {"[rendering]\nopacity = nan\n", "bad.toml:6:11: rendering.opacity: nan is not a number"},
      {"[verify]\nmin_iou = nan\n", "bad.toml:6:11: verify.min_iou: nan is not a number"},
      {"[page]\nmargin_mm = -10\n", "bad.toml:6:13: page.margin_mm: -10 is out of range"},
      {"[page]\ndpi = 1000000\n", "bad.toml:6:7: page.dpi: 1000000 is out of range"},
  };
  for (const auto& [text, want] : cases) {
    SCOPED_TRACE(text);
    const fs::path recipe = tmp / "bad.toml";
    std::ofstream(recipe) << layer << text;
    const auto run = run_command(edutainer() + " print2d -q " + quote(recipe.string()) + " --out " +
                                 quote((tmp / "out").string()));
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_THAT(run.output, HasSubstr(want));
    EXPECT_FALSE(fs::exists(tmp / "out"));
  }
}

TEST(RecipeCli, FlagsThatBuildARecipeAreCheckedToo) {
  TempDir tmp;
  const fs::path recipe = tmp / "ok.toml";
  std::ofstream(recipe) << "[[layers]]\nname = \"bones\"\nink = \"cyan\"\nfiles = [\"inner.obj\"]\n";
  for (const auto& [flags, want] : std::vector<std::pair<std::string, std::string>>{
           {"--margin-mm -10", "page.margin_mm (--margin-mm): -10 is out of range"},
           {"--margin-mm nan", "page.margin_mm (--margin-mm): nan is not a number"},
           {"--margin-mm 1e300", "page.margin_mm (--margin-mm): 1e+300 is out of range"},
       }) {
    SCOPED_TRACE(flags);
    const auto run = run_command(edutainer() + " print2d -q " + quote(recipe.string()) + " " + flags + " --out " +
                                 quote((tmp / "out").string()));
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_THAT(run.output, HasSubstr(want));
    EXPECT_FALSE(fs::exists(tmp / "out"));
  }
}

}  // namespace
}  // namespace ae::test
