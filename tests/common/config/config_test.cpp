// SPDX-License-Identifier: GPL-2.0-or-later
// The one config reader: typed getters, refusals (wrong type, unknown key, NaN/inf, range), one
// error form "FILE:LINE:COL: PATH.KEY: what", and file reading with hostile paths.
#include "common/config/config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>
#include <functional>

#include "tests/support/shared_data.h"

namespace ae::config {
namespace {

using ::testing::HasSubstr;

Document doc_of(const std::string& text) {
  auto doc = parse(text, "t.toml");
  EXPECT_TRUE(doc.ok()) << doc.error().message();
  return doc.ok() ? *doc : Document{std::make_shared<toml::table>(), "t.toml"};
}

TEST(ConfigReader, ReadsTypedValues) {
  const Document d = doc_of(
      "a = 1_000\nb = 0xFF00\nc = \"x \\\"y\\\"\"\nd = [\"p\", \"q\"]\nf = 2.5\ng = true\nv = [1, 2.5, -3]\n"
      "e = { k = true, l = \"v\" }\n[t]\nx = 3\n[[arr]]\nn = 1\n[[arr]]\nn = 2\n");
  Table r = Table::root(d);
  EXPECT_EQ(*r.integer("a", 0, 10000), 1000);
  EXPECT_EQ(*r.integer("b", 0, 0xFFFF), 0xFF00);
  EXPECT_EQ(*r.string("c"), "x \"y\"");
  EXPECT_EQ(**r.optional_strings("d"), (std::vector<std::string>{"p", "q"}));
  EXPECT_DOUBLE_EQ(*r.number("f", {0, 10}), 2.5);
  EXPECT_DOUBLE_EQ(*r.number("a", {0, 1e6}), 1000.0);  // an integer is a number
  EXPECT_TRUE(*r.boolean("g", false));
  EXPECT_FALSE(*r.boolean("absent", false));
  EXPECT_EQ(**r.optional_vec3("v", {-10, 10}), (std::array<double, 3>{1, 2.5, -3}));
  auto e = r.table("e");
  ASSERT_TRUE(e.ok());
  EXPECT_TRUE(*e->boolean("k", false));
  EXPECT_EQ(*e->string("l"), "v");
  EXPECT_TRUE(e->finish().ok());
  auto t = r.table("t");
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(*t->integer("x", 0, 9), 3);
  auto arr = r.tables("arr");
  ASSERT_TRUE(arr.ok());
  ASSERT_EQ(arr->size(), 2U);
  EXPECT_EQ(*(*arr)[1].integer("n", 0, 9), 2);
  EXPECT_FALSE(r.optional_string("none")->has_value());
  EXPECT_TRUE(r.finish().ok()) << r.finish().error().message();
}

TEST(ConfigReader, KeysComeInFileOrder) {
  const Document d = doc_of("t = { g = 0, r = 1, b = 2, w = 3 }\n");
  Table r = Table::root(d);
  auto t = r.table("t");
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->keys(), (std::vector<std::string>{"g", "r", "b", "w"}));
}

// Every refusal: message form, position, kind.
TEST(ConfigReader, RefusesWithFileLineAndColumn) {
  struct Case {
    std::string text;
    std::function<Status(Table&)> read;
    std::string want;
  };
  const auto num = [](const char* key, Range range) {
    return [key, range](Table& t) -> Status {
      auto v = t.optional_number(key, range);
      if (!v) return v.error();
      return ok();
    };
  };
  const auto integer = [](const char* key) {
    return [key](Table& t) -> Status {
      auto v = t.optional_integer(key, 0, 10);
      if (!v) return v.error();
      return ok();
    };
  };
  const std::vector<Case> cases = {
      {"x = nan\n", num("x", {0, 1}), "t.toml:1:5: x: nan is not a number"},
      {"x = inf\n", num("x", {-1e9, 1e9}), "t.toml:1:5: x: inf is not finite"},
      {"x = -inf\n", num("x", {-1e300, 1e300}), "t.toml:1:5: x: -inf is not finite"},
      {"\n  x = 1e300\n", num("x", {0, 1}), "t.toml:2:7: x: 1e+300 is out of range: must be between 0 and 1"},
      {"x = -10\n", num("x", {0, 1}), "t.toml:1:5: x: -10 is out of range"},
      {"x = \"1\"\n", num("x", {0, 1}), "t.toml:1:5: x: expected a number"},
      {"x = 1.5\n", integer("x"), "t.toml:1:5: x: expected a whole number between 0 and 10"},
      {"x = 11\n", integer("x"), "t.toml:1:5: x: 11 is out of range: must be between 0 and 10"},
      {"x = -9223372036854775808\n", integer("x"), "x: -9223372036854775808 is out of range"},
      {"[s]\nx = 1\n", [](Table& t) -> Status { return t.optional_string("s").error(); }, "t.toml:1:1: s: expected a string"},
      {"v = [1, nan, 2]\n",
       [](Table& t) -> Status { return t.optional_vec3("v", {-1, 1}).error(); }, "t.toml:1:9: v[1]: nan is not a number"},
      {"v = [1, 2]\n",
       [](Table& t) -> Status { return t.optional_vec3("v", {-1, 1}).error(); }, "t.toml:1:5: v: expected an array of three"},
      {"s = [\"a\", 1]\n",
       [](Table& t) -> Status { return t.optional_strings("s").error(); }, "t.toml:1:11: s: every entry must be a string"},
      {"x = 1\n", [](Table& t) -> Status { return t.string("y").error(); }, "t.toml:1:1: y: missing (a string)"},
      {"x = 1\n", [](Table& t) -> Status { return t.table("x").error(); }, "t.toml:1:5: x: expected a table"},
      {"x = 1\n", [](Table& t) -> Status { return t.tables("x").error(); }, "t.toml:1:5: x: expected an array of tables"},
      {"x = 1\nopactiy = 2\n",
       [](Table& t) -> Status {
         (void)t.optional_integer("x", 0, 9);
         (void)t.optional_number("opacity", {0, 1});
         return t.finish();
       },
       "t.toml:2:1: unknown key \"opactiy\" (did you mean \"opacity\"?)"},
      {"[[l]]\nname = 1\n",
       [](Table& t) -> Status {
         auto l = t.tables("l");
         return (*l)[0].string("name").error();
       },
       "t.toml:2:8: l[1].name: expected a string"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const Document d = doc_of(c.text);
    Table t = Table::root(d);
    const Status st = c.read(t);
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.error().kind(), ErrorKind::invalid_input);
    EXPECT_THAT(st.error().message(), HasSubstr(c.want));
  }
}

TEST(ConfigReader, SyntaxErrorsHaveTheSameForm) {
  for (const auto& [text, want] : std::vector<std::pair<std::string, std::string>>{
           {"a = 1\na = 2\n", "t.toml:2:"},
           {"a = \"open\n", "t.toml:1:"},
           {"\n\na = [1, 2\n", "t.toml:"},
           {"a = 99999999999999999999\n", "t.toml:1:"},
           {"a = -0x10\n", "t.toml:1:"},
           {std::string(1, '\0'), "t.toml:1:"},
           {std::string("a = \"\xff\"\n"), "t.toml:1:"},
       }) {
    auto d = parse(text, "t.toml");
    ASSERT_FALSE(d.ok()) << text;
    EXPECT_EQ(d.error().kind(), ErrorKind::invalid_input);
    EXPECT_THAT(d.error().message(), HasSubstr(want)) << text;
  }
}

TEST(ConfigReader, DeepNestingIsAClearError) {
  std::string text = "a = " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  auto d = parse(text, "t.toml");
  ASSERT_FALSE(d.ok());
  EXPECT_THAT(d.error().message(), HasSubstr("t.toml:1:"));
  std::string tables = "a = ";
  for (int i = 0; i < 100000; ++i) tables += "{b = ";
  auto t = parse(tables, "t.toml");
  ASSERT_FALSE(t.ok());
  EXPECT_THAT(t.error().message(), HasSubstr("t.toml:1:"));
}

TEST(ConfigReadFile, HostilePathsNameTheFile) {
  ae::test::TempDir dir;
  auto missing = read_file(dir / "nope.toml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind(), ErrorKind::not_found);
  EXPECT_THAT(missing.error().message(),
              HasSubstr("failed to read \"" + (dir / "nope.toml").string() + "\": no such file"));

  auto folder = read_file(dir.path());
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error().kind(), ErrorKind::invalid_input);
  EXPECT_THAT(folder.error().message(), HasSubstr("is a folder, not a regular file"));

  const auto fifo = dir / "fifo.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto f = read_file(fifo);  // must not block
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().kind(), ErrorKind::invalid_input);
  EXPECT_THAT(f.error().message(), HasSubstr(fifo.string() + "\": is a FIFO, not a regular file"));

  std::filesystem::create_symlink(dir / "loop-b", dir / "loop-a");
  std::filesystem::create_symlink(dir / "loop-a", dir / "loop-b");
  auto loop = read_file(dir / "loop-a");
  ASSERT_FALSE(loop.ok());
  EXPECT_EQ(loop.error().kind(), ErrorKind::invalid_input);
  EXPECT_THAT(loop.error().message(), HasSubstr((dir / "loop-a").string()));

  {
    std::ofstream out(dir / "bad.toml");
    out << "x = 1\ny = [\n";
  }
  auto bad = read_file(dir / "bad.toml");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind(), ErrorKind::invalid_input);
  EXPECT_THAT(bad.error().message(), HasSubstr((dir / "bad.toml").string() + ":"));

  {
    std::ofstream out(dir / "good.toml");
    out << "x = 1\n";
  }
  auto good = read_file(dir / "good.toml");
  ASSERT_TRUE(good.ok()) << good.error().message();
  EXPECT_EQ(good->source, (dir / "good.toml").string());
}

TEST(ConfigReader, EditDistance) {
  EXPECT_EQ(edit_distance("opacity", "opactiy"), 2U);
  EXPECT_EQ(edit_distance("", "abc"), 3U);
  EXPECT_EQ(edit_distance("same", "same"), 0U);
}

}  // namespace
}  // namespace ae::config
