// SPDX-License-Identifier: GPL-2.0-or-later
// parse_reveal and parse_json_body as a hostile client would feed them.
#include <gtest/gtest.h>

#include "daemon/api/reveal_json.h"

namespace ae::daemon {
namespace {

Result<show::RevealRequest> reveal_of(std::string_view text) {
  auto json = parse_json_body(text);
  if (!json) return json.error();
  return parse_reveal(*json);
}

void expect_refused(std::string_view text, const std::string& needle) {
  auto r = reveal_of(text);
  ASSERT_FALSE(r.ok()) << text;
  EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input) << text;
  EXPECT_NE(r.error().message().find(needle), std::string::npos) << text << " -> " << r.error().message();
}

TEST(RevealJson, TakesEachFormOfTheContract) {
  auto light = reveal_of(R"({"light": "blue", "hold_ms": 3000})");
  ASSERT_TRUE(light.ok()) << light.error().message();
  EXPECT_EQ(light->light, "blue");
  EXPECT_EQ(light->hold, std::chrono::milliseconds{3000});
  EXPECT_FALSE(light->rgb);
  EXPECT_FALSE(light->structure);

  auto rgb = reveal_of(R"({"rgb": [0, 128, 255]})");
  ASSERT_TRUE(rgb.ok()) << rgb.error().message();
  EXPECT_EQ(*rgb->rgb, (std::array<int, 3>{0, 128, 255}));
  EXPECT_FALSE(rgb->hold);

  auto structure = reveal_of(R"({"structure": "vessels"})");
  ASSERT_TRUE(structure.ok()) << structure.error().message();
  EXPECT_EQ(structure->structure, "vessels");
  for (const char* l : {"red", "green", "blue", "white", "off"})
    EXPECT_TRUE(reveal_of(std::string(R"({"light": ")") + l + "\"}").ok()) << l;
}

TEST(RevealJson, IntegralFloatsAreIntegers) {
  auto r = reveal_of(R"({"rgb": [255.0, 0, 1e2], "hold_ms": 1.5e3})");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(*r->rgb, (std::array<int, 3>{255, 0, 100}));
  EXPECT_EQ(r->hold, std::chrono::milliseconds{1500});
}

TEST(RevealJson, RefusesBadJson) {
  expect_refused("", "empty");
  expect_refused("{", "bad JSON");
  expect_refused(R"({"light": "blue",})", "bad JSON");
  expect_refused("NaN", "bad JSON");
  expect_refused(R"({"rgb": [NaN, 0, 0]})", "bad JSON");
  expect_refused("{\"light\": \"\xff\xfe\"}", "bad JSON");  // not UTF-8
  expect_refused(std::string(10000, '[') + std::string(10000, ']'), "must be a JSON object");
}

TEST(RevealJson, RefusesWhatIsNotOneRequest) {
  expect_refused("[]", "must be a JSON object");
  expect_refused("\"blue\"", "must be a JSON object");
  expect_refused("null", "must be a JSON object");
  expect_refused("{}", "needs one of");
  expect_refused(R"({"hold_ms": 100})", "needs one of");
  expect_refused(R"({"light": "red", "structure": "bones"})", "only one of");
  expect_refused(R"({"light": "red", "rgb": [1, 2, 3]})", "only one of");
  expect_refused(R"({"lihgt": "red"})", "unknown key \"lihgt\"");
}

TEST(RevealJson, RefusesBadLights) {
  expect_refused(R"({"light": "rbg"})", "unknown light \"rbg\"");
  expect_refused(R"({"light": "RED"})", "unknown light");
  expect_refused(R"({"light": ""})", "unknown light");
  expect_refused(R"({"light": 1})", "the number 1");
  expect_refused(R"({"light": null})", "null");
  expect_refused(R"({"light": ["red"]})", "an array");
}

TEST(RevealJson, RefusesRgbOutOfRangeOrShape) {
  expect_refused(R"({"rgb": [256, 0, 0]})", "rgb[0] must be an integer 0-255, got 256");
  expect_refused(R"({"rgb": [0, -1, 0]})", "rgb[1]");
  expect_refused(R"({"rgb": [0, 0, 12.5]})", "rgb[2]");
  expect_refused(R"({"rgb": [0, 0, 1e999]})", "1e999");  // JSON, but past double: the parser refuses it
  expect_refused(R"({"rgb": [0, 0, -1e999]})", "-1e999");
  expect_refused(R"({"rgb": [0, 0, 18446744073709551615]})", "rgb[2]");
  expect_refused(R"({"rgb": [0, 0, 99999999999999999999999]})", "rgb[2]");
  expect_refused(R"({"rgb": ["1", 0, 0]})", "the string");
  expect_refused(R"({"rgb": [true, 0, 0]})", "rgb[0]");
  expect_refused(R"({"rgb": [0, 0]})", "three integers");
  expect_refused(R"({"rgb": [0, 0, 0, 0]})", "three integers");
  expect_refused(R"({"rgb": {"r": 1}})", "three integers");
  expect_refused(R"({"rgb": "255,0,0"})", "three integers");
}

TEST(RevealJson, RefusesHoldsOutOfRange) {
  expect_refused(R"({"light": "red", "hold_ms": 0})", "\"hold_ms\" must be an integer 1-86400000");
  expect_refused(R"({"light": "red", "hold_ms": -5})", "hold_ms");
  expect_refused(R"({"light": "red", "hold_ms": 86400001})", "hold_ms");
  expect_refused(R"({"light": "red", "hold_ms": 1e999})", "1e999");
  expect_refused(R"({"light": "red", "hold_ms": 1e300})", "hold_ms");
  expect_refused(R"({"light": "red", "hold_ms": -9223372036854775808})", "hold_ms");
  expect_refused(R"({"light": "red", "hold_ms": 18446744073709551615})", "hold_ms");
  expect_refused(R"({"light": "red", "hold_ms": 0.5})", "hold_ms");
  expect_refused(R"({"light": "red", "hold_ms": "3000"})", "hold_ms");
  expect_refused(R"({"light": "red", "hold_ms": null})", "hold_ms");
  EXPECT_TRUE(reveal_of(R"({"light": "red", "hold_ms": 86400000})").ok());
  EXPECT_TRUE(reveal_of(R"({"light": "red", "hold_ms": 1})").ok());
}

TEST(RevealJson, RefusesBadStructures) {
  expect_refused(R"({"structure": ""})", "structure name");
  expect_refused(R"({"structure": 7})", "structure name");
  expect_refused("{\"structure\": \"" + std::string(kMaxStructureName + 1, 'a') + "\"}", "structure name");
  EXPECT_TRUE(reveal_of("{\"structure\": \"" + std::string(kMaxStructureName, 'a') + "\"}").ok());
}

}  // namespace
}  // namespace ae::daemon
