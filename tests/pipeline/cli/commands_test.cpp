// SPDX-License-Identifier: GPL-2.0-or-later
// The edutainer subcommands called as functions: exit codes and messages without a process.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "pipeline/app/progress.h"
#include "pipeline/cli/commands.h"
#include "tests/support/shared_data.h"

namespace ae::cli {
namespace {

using ::testing::HasSubstr;

TEST(EdutainerCommands, VerifyOfAFolderWithoutReportIsAnInputError) {
  ae::test::TempDir dir;
  std::ostringstream out, err;
  VerifyFlags flags;
  flags.dir = dir.path().string();
  EXPECT_EQ(run_verify_command(flags, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("not a print folder"));
  EXPECT_TRUE(out.str().empty());
}

TEST(EdutainerCommands, AnUnknownModelIsAUsageError) {
  ae::test::TempDir dir;
  std::ostringstream out, err;
  VerifyFlags flags;
  flags.dir = dir.path().string();
  flags.model = "magic";
  EXPECT_EQ(run_verify_command(flags, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("--model \"magic\": not one of ideal | measured"));
}

TEST(EdutainerCommands, Print2dWithoutLayersIsAUsageError) {
  app::NullProgress progress;
  std::ostringstream out, err;
  Print2dFlags flags;
  flags.out = "unused";
  EXPECT_EQ(run_print2d_command(flags, progress, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("give a recipe file or at least one --layer"));
}

TEST(EdutainerCommands, BadChoicesListTheAcceptedValues) {
  Print2dFlags flags;
  flags.layers = {"bones:cyan:nowhere.obj"};
  flags.view = "sideways";
  auto recipe = recipe_from_flags(flags);
  ASSERT_FALSE(recipe.ok());
  EXPECT_EQ(recipe.error().message(),
            "--view \"sideways\": not one of anterior | posterior | left | right | superior | inferior");
  EXPECT_EQ(recipe.error().kind(), ErrorKind::invalid_input);
  EXPECT_EQ(choices_text(page_choices()), "A4 | A3 | Letter");
  EXPECT_EQ(choices_text(ink_choices()), "cyan | magenta | yellow | blue | red | green");
}

}  // namespace
}  // namespace ae::cli
