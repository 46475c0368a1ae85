// SPDX-License-Identifier: GPL-2.0-or-later
// The ink chooser on hand-made scenes (discs of constant coverage, no rendering).
#include "pipeline/app/plan.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace ae::app {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr int kSize = 96;

PlanStructure disc(const std::string& name, cv::Point centre, int radius, float coverage = 0.8f) {
  PlanStructure s;
  s.name = name;
  s.mask = cv::Mat::zeros(kSize, kSize, CV_8UC1);
  cv::circle(s.mask, centre, radius, cv::Scalar(255), cv::FILLED);
  s.coverage = cv::Mat::zeros(kSize, kSize, CV_32FC1);
  s.coverage.setTo(coverage, s.mask);
  return s;
}

// The head example in miniature: skin covers everything, bones cover part of it, the airways
// lie wholly inside the skin and partly under the bones.
PlanScene head_like() {
  return {{disc("bones", {40, 48}, 20), disc("skin", {48, 48}, 40), disc("airways", {56, 48}, 10)}};
}

optics::LightSet leds() { return optics::builtin_light_set("led").value(); }

std::size_t index_of(const PlanScene& scene, const std::string& name) {
  for (std::size_t i = 0; i < scene.structures.size(); ++i)
    if (scene.structures[i].name == name) return i;
  return scene.structures.size();
}

TEST(PlanAssignments, ThreeStructuresGiveTheSixPermutations) {
  auto c = candidate_assignments(head_like());
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_EQ(c->found, 6u);
  ASSERT_EQ(c->assignments.size(), 6u);
  for (const Assignment& a : c->assignments) {
    const std::set<optics::Ink> inks(a.ink_of.begin(), a.ink_of.end());
    EXPECT_EQ(inks.size(), 3u);
  }
}

TEST(PlanAssignments, DisjointStructuresStillGetTheirOwnInkWhenThereAreThreeOrFewer) {
  const PlanScene scene{{disc("a", {15, 15}, 8), disc("b", {80, 15}, 8)}};
  auto c = candidate_assignments(scene);
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_EQ(c->found, 6u);  // 3 × 2 ordered pairs of distinct inks
  for (const Assignment& a : c->assignments) EXPECT_NE(a.ink_of[0], a.ink_of[1]);
}

TEST(PlanAssignments, FourStructuresShareAnInkOnlyWhereTheyNeverOverlap) {
  // a, b, c overlap each other; d is far from a and b but touches c.
  const PlanScene scene{
      {disc("a", {15, 15}, 12), disc("b", {39, 15}, 12), disc("c", {27, 30}, 12), disc("d", {27, 58}, 16)}};
  const auto overlaps = overlap_graph(scene);
  ASSERT_TRUE(overlaps[0][1] && overlaps[0][2] && overlaps[1][2]);
  ASSERT_FALSE(overlaps[0][3] || overlaps[1][3]);
  ASSERT_TRUE(overlaps[2][3]);
  auto c = candidate_assignments(scene);
  ASSERT_TRUE(c.ok()) << c.error().message();
  // d shares with a or b: 6 colourings of the triangle × 2 choices for d.
  EXPECT_EQ(c->found, 12u);
  for (const Assignment& a : c->assignments) {
    EXPECT_NE(a.ink_of[3], a.ink_of[2]);
    const std::string text = assignment_text(scene, a);
    EXPECT_TRUE(text.find("a+d=") != std::string::npos || text.find("b+d=") != std::string::npos) << text;
  }
}

TEST(PlanAssignments, FiveStructuresGroupIntoThreeInks) {
  // Two rows of discs: a, b, c overlap in a chain; d, e far below, apart from each other.
  const PlanScene scene{{disc("a", {15, 15}, 10), disc("b", {32, 15}, 10), disc("c", {49, 15}, 10),
                         disc("d", {15, 75}, 10), disc("e", {70, 75}, 10)}};
  auto c = candidate_assignments(scene, 1000);
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_GT(c->found, 6u);
  const auto overlaps = overlap_graph(scene);
  for (const Assignment& a : c->assignments) {
    const std::set<optics::Ink> inks(a.ink_of.begin(), a.ink_of.end());
    EXPECT_EQ(inks.size(), 3u);  // every light reveals something
    for (std::size_t i = 0; i < 5; ++i)
      for (std::size_t j = i + 1; j < 5; ++j)
        if (overlaps[i][j]) {
          EXPECT_NE(a.ink_of[i], a.ink_of[j]);
        }
  }
  EXPECT_LE(ink_groups(scene, c->assignments.front()).size(), 3u);
}

TEST(PlanAssignments, TheLimitKeepsTheFirstAndCountsAll) {
  const PlanScene scene{{disc("a", {15, 15}, 10), disc("b", {32, 15}, 10), disc("c", {49, 15}, 10),
                         disc("d", {15, 75}, 10), disc("e", {70, 75}, 10)}};
  auto c = candidate_assignments(scene, 4);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->assignments.size(), 4u);
  EXPECT_GT(c->found, 4u);
}

TEST(PlanAssignments, FourMutuallyOverlappingStructuresAreNamed) {
  PlanScene scene{{disc("skin", {48, 48}, 40), disc("bones", {40, 48}, 20), disc("vessels", {56, 48}, 15),
                   disc("nerves", {48, 40}, 15), disc("tooth", {90, 90}, 3)}};
  auto c = candidate_assignments(scene);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().kind(), ErrorKind::invalid_input);
  const std::string m = c.error().message();
  EXPECT_THAT(m, HasSubstr("skin, bones, vessels and nerves all overlap each other"));
  EXPECT_THAT(m, Not(HasSubstr("tooth")));
}

TEST(PlanAssignments, AnOddWheelHasNoGroupingAndSaysWhichPairsOverlap) {
  // A centre disc touching a ring of five discs that touch their neighbours: no 4-clique, yet
  // not three-colourable.
  PlanScene scene{{disc("hub", {48, 48}, 14)}};
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * M_PI * k / 5;
    scene.structures.push_back(disc("r" + std::to_string(k),
                                    {48 + int(std::lround(26 * std::cos(a))), 48 + int(std::lround(26 * std::sin(a)))},
                                    14));
  }
  const auto overlaps = overlap_graph(scene);
  for (int k = 1; k <= 5; ++k) ASSERT_TRUE(overlaps[0][std::size_t(k)]);
  for (int k = 1; k <= 5; ++k) ASSERT_TRUE(overlaps[std::size_t(k)][std::size_t(k % 5 + 1)]);
  ASSERT_FALSE(overlaps[1][3]);
  auto c = candidate_assignments(scene);
  ASSERT_FALSE(c.ok());
  EXPECT_THAT(c.error().message(), HasSubstr("no grouping of the 6 structures into three inks"));
  EXPECT_THAT(c.error().message(), HasSubstr("hub/r0"));
}

TEST(PlanAssignments, FixedInksAreKept) {
  PlanScene scene = head_like();
  scene.structures[index_of(scene, "skin")].fixed_ink = optics::Ink::yellow;
  auto c = candidate_assignments(scene);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->found, 2u);
  for (const Assignment& a : c->assignments) EXPECT_EQ(a.ink_of[1], optics::Ink::yellow);
}

TEST(PlanAssignments, RefusesBadScenes) {
  EXPECT_FALSE(candidate_assignments(PlanScene{}).ok());
  PlanScene nan_scene = head_like();
  nan_scene.structures[0].coverage.at<float>(3, 3) = std::numeric_limits<float>::quiet_NaN();
  auto nan = candidate_assignments(nan_scene);
  ASSERT_FALSE(nan.ok());
  EXPECT_THAT(nan.error().message(), HasSubstr("\"bones\""));
  PlanScene small = head_like();
  small.structures[2].mask = cv::Mat::zeros(10, 10, CV_8UC1);
  EXPECT_THAT(candidate_assignments(small).error().message(), HasSubstr("differs in size"));
  PlanScene many;
  for (int k = 0; k < 13; ++k) many.structures.push_back(disc("s" + std::to_string(k), {5 + 7 * k, 5}, 1));
  EXPECT_THAT(candidate_assignments(many).error().message(), HasSubstr("at most 12"));
}

double best_score_with(const Plan& plan, const PlanScene& scene, std::size_t structure, optics::Ink ink,
                       const std::string& lights) {
  for (const PlanFigures& row : plan.rows)
    if (row.lights == lights && row.assignment.ink_of[structure] == ink) return row.score;
  ADD_FAILURE() << "no row with " << scene.structures[structure].name << " on " << optics::name(ink);
  return 0;
}

TEST(PlanRanking, TheLayerCoveringEverythingOnYellowBeatsItOnMagentaUnderLeds) {
  const PlanScene scene = head_like();
  PlanOptions options;
  options.light_sets = {leds()};
  options.separations = {Separation::direct};
  auto plan = make_plan(scene, options);
  ASSERT_TRUE(plan.ok()) << plan.error().message();
  ASSERT_EQ(plan->rows.size(), 6u);
  const std::size_t skin = index_of(scene, "skin");
  const double yellow = best_score_with(*plan, scene, skin, optics::Ink::yellow, "led");
  const double magenta = best_score_with(*plan, scene, skin, optics::Ink::magenta, "led");
  EXPECT_GT(yellow, magenta + 0.1);
  EXPECT_EQ(plan->rows.front().assignment.ink_of[skin], optics::Ink::yellow) << plan->rows.front().assignment_label;
  // Best first.
  for (std::size_t k = 1; k < plan->rows.size(); ++k)
    if (plan->rows[k].meets_target == plan->rows[k - 1].meets_target &&
        plan->rows[k].usable == plan->rows[k - 1].usable) {
      EXPECT_GE(plan->rows[k - 1].score, plan->rows[k].score);
    }
  ASSERT_EQ(plan->best_per_light_set.size(), 1u);
  EXPECT_EQ(plan->best_per_light_set[0], 0u);
  EXPECT_THAT(plan->notes, ::testing::IsEmpty());
}

TEST(PlanRanking, SkinOnMagentaLeaksUnderTheBlueLed) {
  const PlanScene scene = head_like();
  // bones cyan, skin magenta, airways yellow: the recipe's assignment in the issue.
  auto f = evaluate(scene, {{optics::Ink::cyan, optics::Ink::magenta, optics::Ink::yellow}}, leds(), Separation::direct,
                    direct_separation);
  ASSERT_TRUE(f.ok()) << f.error().message();
  EXPECT_EQ(f->assignment_label, "bones=cyan skin=magenta airways=yellow");
  EXPECT_GT(f->worst_leak, 0.3);  // magenta under blue: 1 − L_M at 80 % is far from 0
  EXPECT_THAT(f->worst_leak_where, HasSubstr("blue-led"));
  EXPECT_FALSE(f->meets_target);
  EXPECT_THAT(f->verdict, HasSubstr("fails"));
  EXPECT_GT(f->worst_contrast, 1.0);
  EXPECT_LT(f->score, 0.5);
}

TEST(PlanRanking, SeveralLightSetsGetABestRowEach) {
  PlanOptions options;
  options.light_sets = {leds(), optics::builtin_light_set("gel").value()};
  options.separations = {Separation::compensated, Separation::direct};
  options.compensated = {};  // a build without one
  auto plan = make_plan(head_like(), options);
  ASSERT_TRUE(plan.ok()) << plan.error().message();
  EXPECT_EQ(plan->rows.size(), 12u);
  ASSERT_EQ(plan->best_per_light_set.size(), 2u);
  EXPECT_EQ(plan->rows[plan->best_per_light_set[0]].lights, "led");
  EXPECT_EQ(plan->rows[plan->best_per_light_set[1]].lights, "gel");
  EXPECT_THAT(plan->notes.front(), HasSubstr("compensated separation is not available"));
  const nlohmann::json j = to_json(*plan);
  EXPECT_EQ(j["rows"].size(), 12u);
  EXPECT_EQ(j["best_per_light_set"].size(), 2u);
}

TEST(PlanRanking, CompensationTakesTheLeakAwayUnderTheLeds) {
  const PlanScene scene = head_like();
  const Assignment recipe_own{{optics::Ink::cyan, optics::Ink::magenta, optics::Ink::yellow}};
  auto direct = evaluate(scene, recipe_own, leds(), Separation::direct, direct_separation);
  auto compensated = evaluate(scene, recipe_own, leds(), Separation::compensated,
                              compensated_separator(optics::printed_sheet_model()));
  ASSERT_TRUE(direct.ok() && compensated.ok()) << (compensated.ok() ? direct.error() : compensated.error()).message();
  EXPECT_GT(direct->worst_leak, 0.3);
  EXPECT_LT(compensated->worst_leak, 0.1) << compensated->worst_leak_where;
  EXPECT_GT(compensated->score, direct->score);
  EXPECT_LT(compensated->darkest_background, 1.0);  // the pedestal
}

TEST(PlanRanking, APluggedSeparatorIsUsedForCompensatedRows) {
  int calls = 0;
  PlanOptions options;
  options.light_sets = {leds()};
  options.separations = {Separation::compensated};
  options.compensated = [&calls](const std::vector<InkGroup>& groups, const optics::LightSet& lights) {
    ++calls;  // make_plan runs rows on two threads, but only reads calls afterwards
    return direct_separation(groups, lights);
  };
  options.workers = 1;
  auto plan = make_plan(head_like(), options);
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(calls, 6);
  for (const PlanFigures& row : plan->rows) EXPECT_EQ(row.separation, Separation::compensated);
}

TEST(PlanRanking, ASeparatorErrorIsReportedWithTheRow) {
  PlanOptions options;
  options.light_sets = {leds()};
  options.separations = {Separation::compensated};
  options.compensated = [](const std::vector<InkGroup>&, const optics::LightSet&) -> Result<cv::Mat> {
    return fail(ErrorKind::invalid_input, "no table for these lights");
  };
  auto plan = make_plan(head_like(), options);
  ASSERT_FALSE(plan.ok());
  EXPECT_THAT(plan.error().message(), HasSubstr("no table for these lights"));
  EXPECT_THAT(plan.error().message(), HasSubstr("under led (compensated)"));
}

TEST(PlanRanking, RefusesBadInput) {
  const PlanScene scene = head_like();
  PlanOptions none;
  EXPECT_THAT(make_plan(scene, none).error().message(), HasSubstr("no light set"));
  // An assignment of the wrong length, and a light set without the light an ink needs.
  EXPECT_FALSE(evaluate(scene, {{optics::Ink::cyan}}, leds(), Separation::direct, direct_separation).ok());
  optics::LightSet red_only = leds();
  red_only.by_primary.erase("blue");
  EXPECT_FALSE(evaluate(scene, {{optics::Ink::cyan, optics::Ink::magenta, optics::Ink::yellow}}, red_only,
                        Separation::direct, direct_separation)
                   .ok());
  EXPECT_FALSE(evaluate(scene, {{optics::Ink::cyan, optics::Ink::magenta, optics::Ink::yellow}}, leds(),
                        Separation::direct, Separator{})
                   .ok());
}

TEST(PlanRanking, AStructureThatCoversNothingFails) {
  PlanScene scene = head_like();
  scene.structures[2].mask.setTo(0);
  scene.structures[2].coverage.setTo(0);
  auto f = evaluate(scene, {{optics::Ink::cyan, optics::Ink::yellow, optics::Ink::magenta}}, leds(), Separation::direct,
                    direct_separation);
  ASSERT_TRUE(f.ok()) << f.error().message();
  EXPECT_FALSE(f->usable);
  EXPECT_THAT(f->verdict, HasSubstr("airways covers nothing"));
}

TEST(PlanChoice, BestChoiceTakesTheFirstRowAndSaysWhy) {
  PlanOptions options;
  options.light_sets = {leds()};
  options.separations = {Separation::direct};
  auto plan = make_plan(head_like(), options);
  ASSERT_TRUE(plan.ok());
  auto choice = best_choice(*plan);
  ASSERT_TRUE(choice.ok());
  EXPECT_EQ(choice->best.assignment_label, plan->rows.front().assignment_label);
  EXPECT_THAT(choice->why, HasSubstr("best of 6 rows under led (direct)"));
  const nlohmann::json j = to_json(*choice);
  EXPECT_EQ(j["assignment"], plan->rows.front().assignment_label);
  EXPECT_EQ(j["candidates"], 6);
  EXPECT_FALSE(best_choice(Plan{}).ok());
}

TEST(PlanChoice, JsonWritesNonFiniteFiguresAsNull) {
  PlanFigures f;
  f.worst_contrast = std::numeric_limits<double>::infinity();
  f.score = std::numeric_limits<double>::quiet_NaN();
  const nlohmann::json j = to_json(f);
  EXPECT_TRUE(j["worst_contrast"].is_null());
  EXPECT_TRUE(j["score"].is_null());
  EXPECT_EQ(j["separation"], "direct");
}

TEST(PlanChoice, PlanSizeScalesThePageDownToThePlanDpi) {
  EXPECT_EQ(plan_size_for({2400, 3000}, 300), cv::Size(400, 500));
  EXPECT_EQ(plan_size_for({200, 300}, 50), cv::Size(200, 300));
  EXPECT_EQ(plan_size_for({20, 30}, 1200), cv::Size(16, 16));
}

}  // namespace
}  // namespace ae::app
